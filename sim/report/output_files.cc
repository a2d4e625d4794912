#include "sim/report/output_files.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <variant>

#include "sim/scenario/load_error.h"
#include "sim/scenario/scenario.h"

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

namespace {

namespace fs = std::filesystem;

// What `path` is when it exists and a rename onto it would replace something that is not a
// regular file (a symbolic link to a regular file is replaced, its target untouched); empty
// otherwise.
std::string notRegular(const fs::path& path) {
  std::error_code ec;
  const fs::file_status link = fs::symlink_status(path, ec);
  if (!fs::exists(link) || fs::is_regular_file(link)) return "";
  const fs::file_status target = fs::is_symlink(link) ? fs::status(path, ec) : link;
  if (!fs::exists(target) || fs::is_regular_file(target)) return "";
  const std::string what = fs::is_directory(target)        ? "a folder"
                           : fs::is_fifo(target)           ? "a FIFO"
                           : fs::is_block_file(target)     ? "a block device"
                           : fs::is_character_file(target) ? "a character device"
                           : fs::is_socket(target)         ? "a socket"
                                                           : "not a regular file";
  return fs::is_symlink(link) ? "a symbolic link to " + what : what;
}

// The input `path` is (the same file), or empty.
std::string inputAt(const fs::path& path, const std::vector<fs::path>& inputs) {
  std::error_code ec;
  for (const fs::path& input : inputs) {
    if (fs::equivalent(path, input, ec) && !ec) return input.string();
  }
  return "";
}

// `subject`: how the message names `path` ("" when `where` names it already).
void checkTarget(const fs::path& path, const std::string& subject, const std::string& where,
                 const std::string& flag, const std::vector<fs::path>& inputs) {
  const std::string it = subject.empty() ? "is " : subject + " is ";
  if (const std::string what = notRegular(path); !what.empty()) {
    throw LoadError(where, 0, 0,
                    it + what + ", which writing the file would replace; move it away or give " +
                        "another " + flag);
  }
  if (const std::string input = inputAt(path, inputs); !input.empty()) {
    throw LoadError(where, 0, 0,
                    it + "the input file " + input +
                        " of this command, which writing the file would overwrite; give another " +
                        flag);
  }
}

}  // namespace

void checkOutputFolder(const fs::path& dir, const std::string& flag,
                       const std::vector<std::string>& names, const std::vector<fs::path>& inputs) {
  if (dir.empty()) throw LoadError(flag, 0, 0, "expected a folder, got an empty string");
  const std::string where = flag + " " + dir.string();
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (fs::exists(status) && !fs::is_directory(status)) {
    throw LoadError(where, 0, 0, "names an existing file that is not a folder; name a folder");
  }
  // A folder that cannot be made (no permission, a name too long, a symlink loop, a file on the
  // way) is refused before anything is flown: it is made, then taken away again, from its first
  // parent known to be missing (read without error), so that only folders made here go.
  fs::path first_missing;
  if (!fs::exists(status)) {
    first_missing = dir;
    while (first_missing.has_parent_path() && first_missing.parent_path() != first_missing) {
      const bool missing = !fs::exists(first_missing.parent_path(), ec) && !ec;
      if (!missing) break;
      first_missing = first_missing.parent_path();
    }
    fs::create_directories(dir, ec);
    if (ec) throw LoadError(where, 0, 0, "cannot create this folder: " + ec.message());
  }
  // Permissions do not tell (root, read-only mounts, /proc): a file is made and removed, under
  // the name of a temporary a killed writer leaves (a batch removes those).
  const fs::path probe = dir / (".write-check.tmp." + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  const int error = errno;
  if (fd >= 0) {
    ::close(fd);
    ::unlink(probe.c_str());
  }
  if (!first_missing.empty()) fs::remove_all(first_missing, ec);
  if (fd < 0) {
    throw LoadError(where, 0, 0,
                    std::string("cannot write into this folder: ") + std::strerror(error));
  }
  for (const std::string& name : names) {
    const fs::path file = dir / name;
    // A file's place taken by a folder would only be found after the work, when renaming.
    if (fs::is_directory(fs::symlink_status(file, ec))) {
      throw LoadError(where, 0, 0,
                      "holds a folder named '" + name + "' where this command writes its file " +
                          name + ": move it away or give another " + flag);
    }
    checkTarget(file, file.string(), where, flag, inputs);
  }
}

void checkOutputFile(const fs::path& file, const std::string& flag,
                     const std::vector<fs::path>& inputs, const std::vector<fs::path>& taken) {
  const std::string where = flag + " " + file.string();
  if (file.empty()) throw LoadError(flag, 0, 0, "expected a file path, got an empty string");
  std::error_code ec;
  if (!file.has_filename() || fs::is_directory(fs::status(file, ec))) {
    throw LoadError(where, 0, 0, "names a folder; name a file");
  }
  checkTarget(file, "", where, flag, inputs);
  const fs::path canonical = fs::weakly_canonical(fs::absolute(file, ec), ec);
  for (const fs::path& other : taken) {
    const bool same = (fs::equivalent(file, other, ec) && !ec) ||
                      canonical == fs::weakly_canonical(fs::absolute(other, ec), ec);
    if (same) {
      throw LoadError(
          where, 0, 0,
          "is where this command also writes " + other.string() + "; give another " + flag);
    }
  }
  checkOutputFolder(file.has_parent_path() ? file.parent_path() : fs::path("."), flag,
                    {file.filename().string()}, inputs);
}

std::vector<fs::path> inputFiles(const Scenario& s) {
  std::vector<fs::path> files = {s.file, s.world.file};
  for (const WorldObject& o : s.world.objects) {
    if (const auto* mesh = std::get_if<MeshShape>(&o.shape)) files.emplace_back(mesh->file);
    if (const auto* voxels = std::get_if<VoxelShape>(&o.shape)) files.emplace_back(voxels->file);
  }
  return files;
}

}  // namespace uavsim::sim
