#include "sim/base/step_timer.h"

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif

namespace uavsim::sim {
namespace {

bool invariantTsc() {
#if defined(__x86_64__) || defined(__i386__)
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  // CPUID leaf 0x80000007, EDX bit 8: the counter runs at one rate in every power state.
  if (__get_cpuid(0x80000007, &eax, &ebx, &ecx, &edx)) return (edx >> 8) & 1u;
#endif
  return false;
}

bool useTsc() {
  static const bool invariant = invariantTsc();
  return invariant;
}

}  // namespace

StepTimer::StepTimer()
    : tsc_(useTsc()), wall_start_(std::chrono::steady_clock::now()), ticks_start_(ticks()) {}

double StepTimer::usPerTick() const {
  if (!tsc_) return 1e-3;  // ticks are steady_clock's nanoseconds
  const double wall_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - wall_start_)
          .count();
  const std::uint64_t ticks_now = ticks();
  if (ticks_now <= ticks_start_ || !(wall_us > 0.0)) return 0.0;
  return wall_us / static_cast<double>(ticks_now - ticks_start_);
}

double StepTimer::mean_us() const {
  if (count_ == 0) return 0.0;
  return static_cast<double>(sum_) / static_cast<double>(count_) * usPerTick();
}

double StepTimer::max_us() const { return static_cast<double>(max_) * usPerTick(); }

}  // namespace uavsim::sim
