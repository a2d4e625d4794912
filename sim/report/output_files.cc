#include "sim/report/output_files.h"

#include <unistd.h>
#include <fstream>
#include <stdexcept>

namespace uavsim::sim {

void writeFilesAtomically(const std::filesystem::path& dir,
                          const std::vector<std::pair<std::string, std::string>>& name_contents) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool existed = fs::exists(dir, ec);
  if (existed && !fs::is_directory(dir, ec)) {
    throw std::runtime_error("output path '" + dir.string() + "' exists and is not a folder");
  }
  if (!existed && !fs::create_directories(dir, ec)) {
    throw std::runtime_error("cannot create output folder '" + dir.string() + "': " + ec.message());
  }
  const std::string suffix = ".tmp." + std::to_string(::getpid());
  std::vector<fs::path> temporaries;
  const auto cleanUp = [&] {
    for (const fs::path& t : temporaries) fs::remove(t, ec);
    if (!existed) fs::remove(dir, ec);
  };
  for (const auto& [name, contents] : name_contents) {
    const fs::path tmp = dir / ("." + name + suffix);
    temporaries.push_back(tmp);
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << contents;
    out.flush();
    if (!out) {
      cleanUp();
      throw std::runtime_error("cannot write '" + tmp.string() + "'");
    }
  }
  // A destination that is a folder would stop the renames half way: checked for all first.
  for (const auto& [name, contents] : name_contents) {
    if (fs::is_directory(fs::symlink_status(dir / name, ec))) {
      cleanUp();
      throw std::runtime_error("cannot write '" + (dir / name).string() +
                               "': a folder of that name is in the way");
    }
  }
  for (std::size_t i = 0; i < name_contents.size(); ++i) {
    fs::rename(temporaries[i], dir / name_contents[i].first, ec);
    if (ec) {
      const std::string why = ec.message();  // before the clean-up reuses ec
      // Nothing half written: the outputs already moved in go too.
      for (std::size_t j = 0; j < i; ++j) fs::remove(dir / name_contents[j].first, ec);
      cleanUp();
      throw std::runtime_error("cannot rename into '" + (dir / name_contents[i].first).string() +
                               "': " + why);
    }
  }
}

}  // namespace uavsim::sim
