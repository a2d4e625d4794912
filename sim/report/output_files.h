#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace uavsim::sim {

struct Scenario;

// Writes a set of files into a folder so that a reader never sees half of one:
// each file goes to a temporary name and is renamed into place when all are written.
// The folder is created if needed; if anything fails, the temporaries are removed,
// and so is the folder when this call created it. Throws std::runtime_error.
void writeFilesAtomically(const std::filesystem::path& dir,
                          const std::vector<std::pair<std::string, std::string>>& name_contents);

// What a command is about to write, checked before it does any work, so that a wrong output
// path costs nothing and destroys nothing: LoadError naming `flag` and the path otherwise.
// `dir` is a folder, or one that can be made (it is made and taken away again); a file can be
// created in it; and none of `names` in it is a folder, a FIFO, a device or anything else that
// is not a regular file (a rename would replace it), nor one of `inputs` (the same file, hard
// links and symbolic links included).
void checkOutputFolder(const std::filesystem::path& dir, const std::string& flag,
                       const std::vector<std::string>& names,
                       const std::vector<std::filesystem::path>& inputs = {});

// The same for one output file named on its own (--save-map PATH): it names no folder, and it
// is none of `taken`, the other files the command writes.
void checkOutputFile(const std::filesystem::path& file, const std::string& flag,
                     const std::vector<std::filesystem::path>& inputs,
                     const std::vector<std::filesystem::path>& taken);

// The files a flight of `scenario` reads: the scenario file, its world file, and the world's
// mesh and voxel files.
std::vector<std::filesystem::path> inputFiles(const Scenario& scenario);

}  // namespace uavsim::sim
