#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace uavsim::sim {

// Writes a set of files into a folder so that a reader never sees half of one:
// each file goes to a temporary name and is renamed into place when all are written.
// The folder is created if needed; if anything fails, the temporaries are removed,
// and so is the folder when this call created it. Throws std::runtime_error.
void writeFilesAtomically(const std::filesystem::path& dir,
                          const std::vector<std::pair<std::string, std::string>>& name_contents);

}  // namespace uavsim::sim
