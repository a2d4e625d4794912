// libFuzzer: a batch folder read back as compare, merge and a resume read it (issue 41). The
// first byte chooses which file the rest is: runs.csv beside a valid manifest.json (odd), or
// manifest.json beside a valid runs.csv (even). Only the sanitizer build has it (it needs the
// batch room, which the loaders' own fuzzing build leaves out).
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/batch/batch_folder.h"
#include "sim/batch/monte_carlo.h"
#include "sim/scenario/load_error.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using namespace uavsim::sim;

void writeFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fs = std::filesystem;
  static const fs::path dir = uavsim::fuzz::workDir() / "batch";
  static const RunsCsvLayout layout = [] {
    MonteCarloParams mc;
    mc.runs = 4;
    return runsCsvLayout(mc);
  }();
  static const BatchManifest manifest = [] {
    BatchManifest m;
    m.scenario = "s";
    m.world = "w";
    m.scenario_file = "s.yaml";
    m.sets = {"sim.seed=3"};
    m.content_hash = "0";
    m.seed = 21;
    m.runs = 4;
    m.columns = layout.header();
    return m;
  }();
  fs::create_directories(dir);
  const std::string input(reinterpret_cast<const char*>(data) + (size > 0 ? 1 : 0),
                          size > 0 ? size - 1 : 0);
  const bool csv = size > 0 && data[0] % 2 == 1;
  writeFile(dir / "manifest.json", csv ? manifest.toJson() : input);
  writeFile(dir / "runs.csv", csv ? input : layout.header() + "\n");
  try {
    const BatchFolder f = readBatchFolder(dir, layout);
    (void)f;
  } catch (const LoadError&) {
  } catch (const std::exception& e) {
    uavsim::fuzz::unexpected(e.what());
  }
  return 0;
}
