#include "sim/physics/dryden_turbulence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

namespace uavsim::sim {
namespace {

// In-place radix-2 FFT (n a power of two).
void fft(std::vector<std::complex<double>>& a) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::complex<double> w = std::polar(1.0, -2.0 * std::numbers::pi / len);
    for (std::size_t i = 0; i < n; i += len) {
      std::complex<double> wk = 1.0;
      for (std::size_t k = 0; k < len / 2; ++k, wk *= w) {
        const auto u = a[i + k], v = a[i + k + len / 2] * wk;
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
      }
    }
  }
}

// Welch estimate (Hann window, 50% overlap) of the one-sided PSD per rad/s.
std::vector<double> welch(const std::vector<double>& x, std::size_t segment, double dt) {
  std::vector<double> window(segment), psd(segment / 2 + 1, 0.0);
  double window_power = 0.0;
  for (std::size_t i = 0; i < segment; ++i) {
    window[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * i / segment);
    window_power += window[i] * window[i];
  }
  int count = 0;
  for (std::size_t start = 0; start + segment <= x.size(); start += segment / 2, ++count) {
    std::vector<std::complex<double>> a(segment);
    for (std::size_t i = 0; i < segment; ++i) a[i] = x[start + i] * window[i];
    fft(a);
    for (std::size_t k = 0; k < psd.size(); ++k) psd[k] += std::norm(a[k]);
  }
  // |X_k|^2 dt / (sum w^2) is the two-sided PSD per Hz; one-sided per rad/s is
  // 2 / (2 pi) of that.
  for (double& p : psd) p *= dt / window_power / count / std::numbers::pi;
  return psd;
}

TEST(DrydenTurbulence, LowAltitudeIntensitiesFollowTheHandbook) {
  // At 20 ft (6.096 m): sigma_w = 0.1 W20 and base = 0.177 + 0.000823 * 20 = 0.19346.
  const auto light = DrydenTurbulence::lowAltitude(DrydenTurbulence::kW20Light_mps, 6.096);
  EXPECT_NEAR(light.sigma_mps.z(), 0.1 * 15 * 0.514444, 1e-9);
  EXPECT_NEAR(light.sigma_mps.x(), light.sigma_mps.z() / std::pow(0.19346, 0.4), 1e-9);
  EXPECT_NEAR(light.length_m.z(), 6.096, 1e-9);
  EXPECT_NEAR(light.length_m.x(), 20.0 / std::pow(0.19346, 1.2) * 0.3048, 1e-9);
  // Below 10 ft the model is clamped.
  const auto low = DrydenTurbulence::lowAltitude(DrydenTurbulence::kW20Severe_mps, 0.5);
  EXPECT_NEAR(low.length_m.z(), 10 * 0.3048, 1e-9);
}

TEST(DrydenTurbulence, VarianceAndSpectrumMatchTheModel) {
  const DrydenTurbulence::Intensity intensity{{1.2, 1.0, 0.8}, {60.0, 40.0, 10.0}};
  const double V = 5.0, dt = 0.02;
  DrydenTurbulence turbulence(intensity, V, dt, 12345);
  const std::size_t n = 1 << 20;  // 5.8 hours: some 300 correlation times of u
  std::vector<std::vector<double>> series(3, std::vector<double>(n));
  for (std::size_t i = 0; i < 500; ++i) turbulence.step();  // past the v, w start-up
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& v = turbulence.step();
    for (int a = 0; a < 3; ++a) series[a][i] = v[a];
  }
  for (int a = 0; a < 3; ++a) {
    double mean = 0, var = 0;
    for (double x : series[a]) mean += x;
    mean /= n;
    for (double x : series[a]) var += (x - mean) * (x - mean);
    var /= n;
    // Tolerance: the sample variance of a process with correlation time T over a record
    // of length D has a relative standard error of about sqrt(2 T / D) (under 8% here).
    EXPECT_NEAR(var, intensity.sigma_mps[a] * intensity.sigma_mps[a],
                0.15 * intensity.sigma_mps[a] * intensity.sigma_mps[a])
        << "axis " << a;
    // Spectrum: Welch with 16384-sample segments (0.019 rad/s resolution, 127 averages)
    // against the model averaged over the same five bins, at frequencies at least 15 bins
    // from zero so that window leakage from the steep low-frequency part stays small;
    // within 15% (the five-bin average's own scatter is about 4%).
    const std::size_t segment = 16384;
    const std::vector<double> psd = welch(series[a], segment, dt);
    const double d_omega = 2.0 * std::numbers::pi / (segment * dt);
    for (double omega : {0.3, 1.0, 3.0, 10.0}) {
      const std::size_t k = static_cast<std::size_t>(std::lround(omega / d_omega));
      double estimate = 0, model = 0;
      for (std::size_t j = k - 2; j <= k + 2; ++j) {
        estimate += psd[j];
        model += turbulence.psd(a, j * d_omega);
      }
      EXPECT_NEAR(estimate / model, 1.0, 0.15) << "axis " << a << " omega " << omega;
    }
  }
}

TEST(DrydenTurbulence, SameSeedSameTurbulence) {
  const DrydenTurbulence::Intensity intensity{{1, 1, 1}, {50, 50, 20}};
  DrydenTurbulence a(intensity, 3.0, 0.001, 7), b(intensity, 3.0, 0.001, 7),
      c(intensity, 3.0, 0.001, 8);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d va = a.step();
    ASSERT_EQ(va, b.step());
    const Eigen::Vector3d vc = c.step();
    if (i == 999) {
      EXPECT_NE(va, vc);
    }
  }
}

}  // namespace
}  // namespace uavsim::sim
