#include "sim/scenario/mesh_loader.h"

#include "sim/scenario/child_process.h"
#include "sim/scenario/input_limits.h"
#include "sim/scenario/mesh_nesting.h"

#include <pthread.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <mutex>
#include <new>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <assimp/DefaultIOSystem.h>
#include <assimp/commonMetaData.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/IOStream.hpp>
#include <assimp/Importer.hpp>

namespace uavsim::sim {
namespace {

namespace fs = std::filesystem;

// The file's extension with its dot, in lower case (assimp compares extensions so).
std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Which frame convention the importer hands us, by the importer assimp actually used
// (its name is in the scene metadata), so a file is judged by its content, not its name.
enum class SourceFrame { kMetresZUp, kMetresYUp };

SourceFrame sourceFrame(const aiScene& scene, const std::string& path) {
  aiString format;
  if (scene.mMetaData != nullptr && scene.mMetaData->Get(AI_METADATA_SOURCE_FORMAT, format)) {
    const std::string_view name(format.C_Str());
    // Collada: assimp applies <unit> and turns X_UP and Z_UP scenes into Y_UP (we leave
    // AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION off: assimp 5.2 does not report the
    // file's up axis, so letting it normalise every Collada scene to Y_UP is the only
    // way to honour all three). glTF is Y-up metres by its specification.
    if (name.starts_with("Collada") || name.starts_with("glTF")) return SourceFrame::kMetresYUp;
    return SourceFrame::kMetresZUp;
  }
  // Importers that leave no name: fall back on the extension.
  const std::string ext = lowerExtension(path);
  if (ext == ".dae" || ext == ".zae" || ext == ".gltf" || ext == ".glb") {
    return SourceFrame::kMetresYUp;
  }
  return SourceFrame::kMetresZUp;
}

// Y-up to z-up, a proper rotation of +90 degrees about x: (x, y, z) -> (x, -z, y).
Eigen::Affine3d yUpToZUp() {
  Eigen::Affine3d X = Eigen::Affine3d::Identity();
  X.linear() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return X;
}

Eigen::Affine3d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d M;
  M << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return Eigen::Affine3d(M);
}

struct VertexKeyHash {
  std::size_t operator()(const std::array<double, 3>& p) const {
    std::uint64_t h = 1469598103934665603ull;
    for (double c : p) {
      h ^= std::bit_cast<std::uint64_t>(c);
      h *= 1099511628211ull;
      h ^= h >> 29;
    }
    return static_cast<std::size_t>(h);
  }
};

// A triangle whose height is below this fraction of its longest edge has no area worth
// keeping: nanometres on a 10 m face.
constexpr double kSliverRatio = 1e-10;

// Joins vertices with bit-identical coordinates across all meshes of the scene and keeps
// only triangles that span a non-zero area.
class MeshBuilder {
 public:
  MeshBuilder(const std::string& path, const LoadOptions& options)
      : path_(path), options_(options) {}

  void addInstance(const aiMesh& mesh, const Eigen::Affine3d& X) {
    if (mesh.mVertices == nullptr || mesh.mFaces == nullptr) return;
    // A mirroring transform turns the winding inside out; swap two corners to keep the
    // outward normals outward.
    const bool mirrored = X.linear().determinant() < 0.0;
    // Counted before anything is built: a node tree can instance one mesh many times.
    faces_ += mesh.mNumFaces;
    if (!options_.allow_large && faces_ > InputLimits::kMaxTrianglesPerMesh) {
      throw MeshLoadError(path_, "has " + formatCount(static_cast<double>(faces_)) +
                                     " or more faces (with its instances); at most " +
                                     formatCount(InputLimits::kMaxTrianglesPerMesh) +
                                     " triangles per mesh (--allow-large lifts this)");
    }
    std::vector<int> index_of(mesh.mNumVertices, -1);
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3 || face.mIndices == nullptr) continue;  // points, lines
      Eigen::Vector3i tri;
      for (int k = 0; k < 3; ++k) {
        const unsigned i = face.mIndices[k];
        if (i >= mesh.mNumVertices) {
          throw MeshLoadError(path_, "has a face that refers to vertex " + std::to_string(i) +
                                         " of a mesh with only " +
                                         std::to_string(mesh.mNumVertices) + " vertices");
        }
        if (index_of[i] < 0) index_of[i] = vertexIndex(X, mesh.mVertices[i]);
        tri[k] = index_of[i];
      }
      if (mirrored) std::swap(tri[1], tri[2]);
      addTriangle(tri);
    }
  }

  std::int64_t faces_ = 0;

  TriangleMesh finish() && {
    if (mesh_.triangles.empty()) {
      throw MeshLoadError(path_,
                          "contains no triangles (no surface geometry: only points, lines, "
                          "degenerate faces or nothing at all)");
    }
    return std::move(mesh_);
  }

 private:
  int vertexIndex(const Eigen::Affine3d& X, const aiVector3D& v) {
    Eigen::Vector3d p = X * Eigen::Vector3d(v.x, v.y, v.z);
    if (!p.allFinite()) throw MeshLoadError(path_, "has a vertex with a non-finite coordinate");
    p.array() += 0.0;  // -0 becomes +0, so the two join
    const auto [it, inserted] =
        index_.try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(mesh_.vertices_m.size()));
    if (inserted) {
      if (mesh_.vertices_m.size() >= static_cast<std::size_t>(INT_MAX)) {
        throw MeshLoadError(path_, "has more vertices than a TriangleMesh can index");
      }
      mesh_.vertices_m.push_back(p);
    }
    return it->second;
  }

  void addTriangle(const Eigen::Vector3i& t) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return;
    const Eigen::Vector3d& a = mesh_.vertices_m[t[0]];
    const Eigen::Vector3d& b = mesh_.vertices_m[t[1]];
    const Eigen::Vector3d& c = mesh_.vertices_m[t[2]];
    // Collinear corners, up to the rounding of the unit and node transforms (a file's
    // exactly collinear sliver comes out with a cross product of ~1e-16 of its size).
    const double longest_sq =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if ((b - a).cross(c - a).norm() <= kSliverRatio * longest_sq) return;
    mesh_.triangles.push_back(t);
  }

  const std::string& path_;
  const LoadOptions options_;
  TriangleMesh mesh_;
  std::unordered_map<std::array<double, 3>, int, VertexKeyHash> index_;
};

// assimp 5.2 has importers that never return on some malformed files: its PLY parser
// re-reads the end of a file whose header lacks `end_header`, forever. Every stream
// assimp opens for one import shares a budget of calls, far above what reading the files
// takes; a spent budget ends the import with an exception, which assimp turns into a
// failed read.
struct IoBudget {
  std::size_t calls_left = 0;
  bool spent = false;

  // False once spent. Throws then, unless an exception is already unwinding the stack
  // (a destructor that reads must not throw); the caller then reports a failed read.
  bool charge() {
    if (calls_left > 0) {
      --calls_left;
      return true;
    }
    spent = true;
    if (std::uncaught_exceptions() == 0) throw std::runtime_error("uavsim: read budget spent");
    return false;
  }
};

class BudgetedStream final : public Assimp::IOStream {
 public:
  BudgetedStream(Assimp::IOStream* inner, IoBudget& budget) : inner_(inner), budget_(budget) {}
  ~BudgetedStream() override { delete inner_; }  // what DefaultIOSystem::Close does

  size_t Read(void* buffer, size_t size, size_t count) override {
    return budget_.charge() ? inner_->Read(buffer, size, count) : 0;
  }
  size_t Write(const void* buffer, size_t size, size_t count) override {
    return inner_->Write(buffer, size, count);
  }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    return budget_.charge() ? inner_->Seek(offset, origin) : aiReturn_FAILURE;
  }
  size_t Tell() const override {
    budget_.charge();
    return inner_->Tell();
  }
  size_t FileSize() const override {
    budget_.charge();
    return inner_->FileSize();
  }
  void Flush() override { inner_->Flush(); }

 private:
  Assimp::IOStream* inner_;
  IoBudget& budget_;
};

class BudgetedIoSystem final : public Assimp::DefaultIOSystem {
 public:
  explicit BudgetedIoSystem(IoBudget& budget) : budget_(budget) {}

  Assimp::IOStream* Open(const char* file, const char* mode) override {
    Assimp::IOStream* inner = Assimp::DefaultIOSystem::Open(file, mode);
    return inner == nullptr ? nullptr : new BudgetedStream(inner, budget_);
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }

 private:
  IoBudget& budget_;
};

// assimp 5.2's PLY parser reads past its buffer when the header is malformed (no
// `end_header`, a mangled keyword): the header is checked here first, strictly, and a
// binary body must be at least as long as the header says.
std::size_t plyTypeSize(std::string_view type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
      type == "float32") {
    return 4;
  }
  if (type == "double" || type == "float64") return 8;
  return 0;
}

void checkPlyHeader(const std::string& path, std::ifstream& in, std::uintmax_t file_size) {
  auto fail = [&](const std::string& what) {
    throw MeshLoadError(path, "is not a valid PLY file: " + what);
  };
  std::string line;
  bool binary = false;
  bool has_format = false;
  // Lower bounds on the body: bytes in a binary file; values (each at least a digit and
  // a separator) in an ASCII one. Counts beyond the file size are capped, which keeps
  // the sums from overflowing and still exceeds the file.
  std::uintmax_t min_binary_bytes = 0;
  std::uintmax_t min_ascii_values = 0;
  std::uintmax_t element_count = 0;
  for (int n = 0;; ++n) {
    if (n > 10000 || !std::getline(in, line)) fail("its header has no 'end_header' line");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (n == 0) {
      if (keyword != "ply" && keyword != "PLY") fail("it does not begin with 'ply'");
      continue;
    }
    if (keyword == "end_header") break;
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      std::string format;
      words >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") {
        fail("unknown format '" + format + "'");
      }
      binary = format != "ascii";
      has_format = true;
    } else if (keyword == "element") {
      std::string name;
      long long count = -1;
      if (!(words >> name >> count) || count < 0) fail("bad line '" + line + "'");
      element_count = std::min<std::uintmax_t>(static_cast<std::uintmax_t>(count), file_size + 1);
    } else if (keyword == "property") {
      std::string type;
      words >> type;
      std::size_t bytes = plyTypeSize(type);
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type;
        bytes = plyTypeSize(item_type) == 0 ? 0 : plyTypeSize(count_type);
      }
      std::string name;
      if (bytes == 0 || !(words >> name)) fail("bad line '" + line + "'");
      min_binary_bytes += element_count * bytes;
      min_ascii_values += element_count;
    } else {
      fail("unknown header line '" + line + "'");
    }
  }
  if (!has_format) fail("its header has no 'format' line");
  const std::streamoff header_end = in.tellg();
  const std::uintmax_t body_bytes =
      header_end < 0 ? 0 : file_size - static_cast<std::uintmax_t>(header_end);
  const std::uintmax_t min_body =
      binary ? min_binary_bytes : (min_ascii_values == 0 ? 0 : 2 * min_ascii_values - 1);
  if (body_bytes < min_body) fail("it is shorter than its header says (truncated?)");
}

// The checks assimp would answer with a vague message or not at all (a directory reads
// as an empty OBJ scene).
void checkReadable(const std::string& path, const LoadOptions& options) {
  if (path.empty()) throw MeshLoadError(path, "is not a path; name a mesh file");
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) {
    throw MeshLoadError(path,
                        "does not exist (relative paths are resolved against the folder of the "
                        "file that names them)");
  }
  if (fs::is_directory(status)) throw MeshLoadError(path, "is a directory, not a mesh file");
  if (!fs::is_regular_file(status)) throw MeshLoadError(path, "is not a regular file");
  std::error_code size_ec;
  const std::uintmax_t bytes = fs::file_size(path, size_ec);
  if (!options.allow_large && !size_ec && bytes > InputLimits::kMaxMeshFileBytes) {
    throw MeshLoadError(path, "is " + formatBytes(static_cast<double>(bytes)) + "; at most " +
                                  formatBytes(InputLimits::kMaxMeshFileBytes) +
                                  " per mesh file (--allow-large lifts this)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw MeshLoadError(path, std::string("cannot be opened for reading: ") + std::strerror(errno));
  }
  if (in.peek() == std::ifstream::traits_type::eof()) {
    throw MeshLoadError(path, "is empty (0 bytes); a mesh file holds triangles");
  }
  // assimp reads a file as PLY when it is named so or begins with the PLY magic.
  const std::string ext = lowerExtension(path);
  char magic[3] = {};
  in.read(magic, 3);
  const std::string_view start(magic, static_cast<std::size_t>(in.gcount()));
  in.clear();
  in.seekg(0);
  if (ext == ".ply" || start == "ply" || start == "PLY") {
    std::error_code ec;
    checkPlyHeader(path, in, fs::file_size(path, ec));
  }
}

// The thread assimp runs on: its recursion depth is then the same whatever thread calls
// (a worker's stack may be smaller than main's), with room far beyond the nesting limit
// for the formats whose nesting is not checked. Reserved, not committed, until used.
constexpr std::size_t kImportStackBytes = std::size_t{256} << 20;

void runOnImportStack(const std::function<void()>& work) {
  struct Call {
    const std::function<void()>* work;
    std::exception_ptr error;
  } call{&work, nullptr};
  pthread_attr_t attr;
  if (pthread_attr_init(&attr) != 0) return work();
  pthread_t thread;
  const bool started = pthread_attr_setstacksize(&attr, kImportStackBytes) == 0 &&
                       pthread_create(
                           &thread, &attr,
                           [](void* p) -> void* {
                             Call& c = *static_cast<Call*>(p);
                             try {
                               (*c.work)();
                             } catch (...) {
                               c.error = std::current_exception();
                             }
                             return nullptr;
                           },
                           &call) == 0;
  pthread_attr_destroy(&attr);
  if (!started) return work();  // no address space for it: the caller's stack will do
  pthread_join(thread, nullptr);
  if (call.error) std::rethrow_exception(call.error);
}

struct MeshCache {
  std::mutex mutex;
  std::unordered_map<std::string, std::shared_future<std::shared_ptr<const TriangleMesh>>> meshes;
  std::atomic<std::size_t> reads{0};
};

MeshCache& meshCache() {
  static MeshCache cache;
  return cache;
}

}  // namespace

MeshLoadError::MeshLoadError(const std::string& file, const std::string& problem)
    : std::runtime_error("mesh file '" + file + "' " + problem), file_(file), problem_(problem) {}

namespace {

TriangleMesh importMesh(const std::string& path, const LoadOptions& options) {
  // Generous: assimp's importers read a file whole or in blocks of 4 KiB and more (under
  // ten calls for each file in tests/sim/mesh_loader_test.cc); a hang ends in well under
  // a second.
  std::error_code ec;
  IoBudget budget{.calls_left = 100000 + static_cast<std::size_t>(fs::file_size(path, ec)) / 64};
  Assimp::Importer importer;
  importer.SetIOHandler(new BudgetedIoSystem(budget));  // the importer owns and deletes it
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, false);
  const aiScene* scene = nullptr;
  try {
    // Read without post-processing first, so a file without meshes gets a plain
    // message instead of the validator's.
    scene = importer.ReadFile(path, 0);
    if (scene == nullptr && budget.spent) {
      throw MeshLoadError(path,
                          "cannot be read as a mesh: assimp kept reading without finishing "
                          "(a truncated or malformed file)");
    }
    if (scene == nullptr) {
      throw MeshLoadError(path, std::string("cannot be read as a mesh (assimp: ") +
                                    importer.GetErrorString() + ")");
    }
    if (scene->mRootNode == nullptr || scene->mMeshes == nullptr || scene->mNumMeshes == 0) {
      throw MeshLoadError(path, "contains no meshes (assimp read it but found no geometry)");
    }
    // Validation runs first, so triangulation never sees a malformed scene.
    scene = importer.ApplyPostProcessing(aiProcess_ValidateDataStructure | aiProcess_Triangulate);
    if (scene == nullptr) {
      throw MeshLoadError(
          path, std::string("is not a valid mesh (assimp: ") + importer.GetErrorString() + ")");
    }
  } catch (const MeshLoadError&) {
    throw;
  } catch (const std::exception& e) {
    throw MeshLoadError(path, std::string("cannot be read by assimp: ") + e.what());
  }

  Eigen::Affine3d X_root = Eigen::Affine3d::Identity();
  if (sourceFrame(*scene, path) == SourceFrame::kMetresYUp) X_root = yUpToZUp();

  // Walk the node tree (no recursion: a file decides how deep it is), composing each
  // node's transform in double onto its parent's.
  MeshBuilder builder(path, options);
  std::vector<std::pair<const aiNode*, Eigen::Affine3d>> stack;
  stack.emplace_back(scene->mRootNode, X_root * toEigen(scene->mRootNode->mTransformation));
  while (!stack.empty()) {
    const auto [node, X] = stack.back();
    stack.pop_back();
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      const unsigned mesh_index = node->mMeshes[m];
      if (mesh_index >= scene->mNumMeshes || scene->mMeshes[mesh_index] == nullptr) {
        throw MeshLoadError(path, "has a node that refers to a mesh that does not exist");
      }
      builder.addInstance(*scene->mMeshes[mesh_index], X);
    }
    // Children in reverse so they come off the stack in file order (stable vertex order).
    for (unsigned c = node->mNumChildren; c-- > 0;) {
      const aiNode* child = node->mChildren[c];
      if (child != nullptr) stack.emplace_back(child, X * toEigen(child->mTransformation));
    }
  }
  return std::move(builder).finish();
}

}  // namespace

namespace {

// A file checkReadable has passed, read here.
TriangleMesh readHere(const std::string& path, const LoadOptions& options) {
  TriangleMesh mesh;
  // The scan too: the memory it frees then serves the import (a thread has its own heap arena).
  runOnImportStack([&] {
    checkMeshNesting(path);
    mesh = importMesh(path, options);
  });
  return mesh;
}

// A mesh as the child hands it back: 'M', the vertex and triangle counts (8 bytes each), the
// vertices (3 doubles each), the triangles (3 ints each); or 'E' and a MeshLoadError's problem.
constexpr char kMeshTag = 'M';
constexpr char kErrorTag = 'E';

std::string encodeMesh(const TriangleMesh& mesh) {
  const std::uint64_t counts[2] = {mesh.vertices_m.size(), mesh.triangles.size()};
  const std::size_t vertex_bytes = mesh.vertices_m.size() * sizeof(Eigen::Vector3d);
  const std::size_t triangle_bytes = mesh.triangles.size() * sizeof(Eigen::Vector3i);
  std::string out(1 + sizeof counts + vertex_bytes + triangle_bytes, kMeshTag);
  std::memcpy(out.data() + 1, counts, sizeof counts);
  if (vertex_bytes > 0) {
    std::memcpy(out.data() + 1 + sizeof counts, mesh.vertices_m.data(), vertex_bytes);
  }
  if (triangle_bytes > 0) {
    std::memcpy(out.data() + 1 + sizeof counts + vertex_bytes, mesh.triangles.data(),
                triangle_bytes);
  }
  return out;
}

TriangleMesh decodeMesh(const std::string& path, const std::string& bytes) {
  static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double) &&
                sizeof(Eigen::Vector3i) == 3 * sizeof(int));
  std::uint64_t counts[2] = {0, 0};
  const bool sized = bytes.size() >= 1 + sizeof counts;
  if (sized) std::memcpy(counts, bytes.data() + 1, sizeof counts);
  const std::size_t body = sized ? bytes.size() - 1 - sizeof counts : 0;
  if (!sized || counts[0] > body / sizeof(Eigen::Vector3d) ||
      counts[1] > body / sizeof(Eigen::Vector3i) ||
      counts[0] * sizeof(Eigen::Vector3d) + counts[1] * sizeof(Eigen::Vector3i) != body) {
    throw MeshLoadError(path, "cannot be read: its import process sent back a malformed mesh");
  }
  TriangleMesh mesh;
  mesh.vertices_m.resize(counts[0]);
  mesh.triangles.resize(counts[1]);
  const char* p = bytes.data() + 1 + sizeof counts;
  if (counts[0] > 0) {
    std::memcpy(static_cast<void*>(mesh.vertices_m.data()), p, counts[0] * sizeof(Eigen::Vector3d));
  }
  p += counts[0] * sizeof(Eigen::Vector3d);
  if (counts[1] > 0) {
    std::memcpy(static_cast<void*>(mesh.triangles.data()), p, counts[1] * sizeof(Eigen::Vector3i));
  }
  return mesh;
}

// Whether assimp reads the file with one of the importers the contract names, whose nesting
// checkMeshNesting bounds: assimp 5.2 picks the importer by the extension when a single one
// claims it (dae, obj, stl, ply; gltf and glb go to glTF 1 or 2 by content), and by content
// only when none does.
bool readByANamedImporter(const std::string& path) {
  const std::string ext = lowerExtension(path);
  static const std::array<std::string_view, 6> kNamed = {".dae", ".obj",  ".stl",
                                                         ".ply", ".gltf", ".glb"};
  return std::find(kNamed.begin(), kNamed.end(), ext) != kNamed.end();
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// The memory an import in the child may add to what the child starts with (the caller's), so
// that a file claiming billions of elements fails there instead of exhausting the machine.
double importMemoryBudgetBytes(std::uintmax_t file_bytes) {
  return std::max(4.0 * (1 << 30), 16.0 * static_cast<double>(file_bytes));
}

bool budget_exhausted = false;  // in the child: an allocation failed at the budget

// In the child: caps the data segment at its size now plus the budget (RLIMIT_DATA counts
// private writable mappings, which is what malloc and thread stacks take).
void capChildMemory(double budget_bytes) {
  if (!meshImportMemoryIsBounded()) return;
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages[6] = {};
  for (std::uint64_t& v : pages) statm >> v;
  if (!statm) return;
  const double now = static_cast<double>(pages[5]) * static_cast<double>(::sysconf(_SC_PAGESIZE));
  const rlimit limit{static_cast<rlim_t>(now + budget_bytes),
                     static_cast<rlim_t>(now + budget_bytes)};
  if (::setrlimit(RLIMIT_DATA, &limit) != 0) return;
  std::set_new_handler([] {
    budget_exhausted = true;
    std::set_new_handler(nullptr);
    throw std::bad_alloc();
  });
}

}  // namespace

bool meshImportMemoryIsBounded() { return !kSanitized; }

TriangleMesh readMeshFileInProcess(const std::string& path, const LoadOptions& options) {
  checkReadable(path, options);
  return readHere(path, options);
}

TriangleMesh readMeshFile(const std::string& path, const LoadOptions& options) {
  checkReadable(path, options);  // the common mistakes, without a process
  // A child process costs a fork and a cold heap (about 9 ms a file on the 2-core machine):
  // spent only on the formats nothing here checks.
  if (readByANamedImporter(path)) return readHere(path, options);
  std::error_code ec;
  const std::uintmax_t bytes = fs::file_size(path, ec);
  const auto timeout =
      kMeshImportTimeout + std::chrono::seconds(ec ? 0 : static_cast<long long>(bytes / 1000000));
  std::string answer;
  try {
    answer = runInChildProcess(
        [&]() -> std::string {
          const double budget = importMemoryBudgetBytes(ec ? 0 : bytes);
          capChildMemory(budget);
          try {
            return encodeMesh(readHere(path, options));
          } catch (const MeshLoadError& e) {
            if (!budget_exhausted) return kErrorTag + e.problem();
          } catch (const std::bad_alloc&) {
          }
          return std::string(1, kErrorTag) +
                 "cannot be read as a mesh: its import ran out of memory (it may use " +
                 formatBytes(budget) + " for a file this size; a malformed file?)";
        },
        timeout);
  } catch (const ChildProcessError& e) {
    switch (e.kind()) {
      case ChildProcessError::Kind::kSystem:
        return readHere(path, options);  // no isolation to be had: read it here
      case ChildProcessError::Kind::kThrew:
        throw MeshLoadError(path, std::string("cannot be read by assimp: ") + e.what());
      case ChildProcessError::Kind::kTimeout:
        throw MeshLoadError(path, std::string("cannot be read as a mesh: assimp's import ") +
                                      e.what() + " (a malformed file?)");
      case ChildProcessError::Kind::kDied:
        break;
    }
    throw MeshLoadError(path, std::string("cannot be read as a mesh: assimp's import ") + e.what() +
                                  " (the file is malformed, or nested deeper than its importer "
                                  "can follow)");
  }
  if (!answer.empty() && answer[0] == kErrorTag) throw MeshLoadError(path, answer.substr(1));
  if (answer.empty() || answer[0] != kMeshTag) {
    throw MeshLoadError(path, "cannot be read: its import process sent back no mesh");
  }
  return decodeMesh(path, answer);
}

std::shared_ptr<const TriangleMesh> loadMesh(const std::string& path, const LoadOptions& options) {
  // A hit costs one path resolution and no file access.
  std::error_code ec;
  const fs::path canonical = fs::canonical(path, ec);
  if (ec) {
    checkReadable(path, options);  // throws the precise reason when there is one
    throw MeshLoadError(path, "cannot be resolved: " + ec.message());
  }

  // A mesh read with the limits lifted is not one a load within them may take.
  const std::string key = canonical.string() + (options.allow_large ? "\n(allow_large)" : "");
  MeshCache& cache = meshCache();
  std::promise<std::shared_ptr<const TriangleMesh>> promise;
  {
    std::unique_lock lock(cache.mutex);
    const auto it = cache.meshes.find(key);
    if (it != cache.meshes.end()) {
      const auto pending = it->second;
      lock.unlock();
      return pending.get();  // waits while another thread reads it; rethrows its error
    }
    cache.meshes.emplace(key, promise.get_future().share());
  }
  try {
    cache.reads.fetch_add(1);
    auto mesh = std::make_shared<const TriangleMesh>(readMeshFile(path, options));
    promise.set_value(mesh);
    return mesh;
  } catch (...) {
    promise.set_exception(std::current_exception());
    // Forget the failure: a later call (after the file is fixed) reads it again.
    std::lock_guard lock(cache.mutex);
    cache.meshes.erase(key);
    throw;
  }
}

std::size_t meshFileReadCount() { return meshCache().reads.load(); }

}  // namespace uavsim::sim
