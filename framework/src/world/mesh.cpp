// Mesh loading through assimp (loaded on first use), mesh checks, and object metadata (docs/objects.md).
#include <graspbench/config.hpp>
#include <graspbench/error.hpp>
#include <graspbench/mesh.hpp>
#include <graspbench/safe_io.hpp>

#include <assimp/cimport.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <dlfcn.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <unordered_map>

namespace fs = std::filesystem;

namespace graspbench {
namespace {

/// Whether an optional key is given; marks it as known, so a typo's "did you mean" can name it.
bool present(const ConfigMap& map, const std::string& key) { return map.optional_node(key).IsDefined(); }


/// A mesh with the name of the group (OBJ `o`/`g`, assimp node or mesh name) of each triangle.
struct NamedMesh {
  Mesh mesh;
  std::vector<std::string> group_names;  ///< distinct names, in order of first appearance
  std::vector<int> triangle_group;       ///< per triangle: index into group_names
};

void collect_node(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, double scale,
                  NamedMesh* out, std::map<std::string, int>* group_index) {
  const aiMatrix4x4 T = parent * node->mTransformation;
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* m = scene->mMeshes[node->mMeshes[k]];
    // The OBJ importer names nodes after `o`/`g` groups; other formats may only name the mesh.
    std::string group = node->mName.length > 0 ? node->mName.C_Str() : m->mName.C_Str();
    if (group.empty()) group = "body";
    auto found = group_index->find(group);
    int gi;
    if (found == group_index->end()) {
      gi = static_cast<int>(out->group_names.size());
      out->group_names.push_back(group);
      group_index->emplace(group, gi);
    } else {
      gi = found->second;
    }
    const int base = static_cast<int>(out->mesh.vertices_m.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      aiVector3D p = T * m->mVertices[v];
      out->mesh.vertices_m.emplace_back(scale * p.x, scale * p.y, scale * p.z);
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out->mesh.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                       base + static_cast<int>(face.mIndices[1]),
                                       base + static_cast<int>(face.mIndices[2]));
      out->triangle_group.push_back(gi);
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) {
    collect_node(scene, node->mChildren[c], T, scale, out, group_index);
  }
}

/// assimp's C API, loaded on the first mesh: linked, its 10 MB library (and draco's) were loaded
/// and relocated by every graspbench process, `grasp` on a cloud included (docs/benchmarks.md,
/// start-up). GRASPBENCH_ASSIMP_SONAME is the library CMake found.
struct Assimp {
  decltype(&aiCreatePropertyStore) create_store = nullptr;
  decltype(&aiSetImportPropertyInteger) set_integer = nullptr;
  decltype(&aiImportFileExWithProperties) import = nullptr;
  decltype(&aiReleaseImport) release = nullptr;
  decltype(&aiReleasePropertyStore) release_store = nullptr;
  decltype(&aiGetErrorString) error = nullptr;
  std::string load_error;  ///< why it could not be loaded; empty when it was
};

template <typename F>
void bind(void* lib, const char* name, F* f, std::string* error) {
  *f = reinterpret_cast<F>(::dlsym(lib, name));
  if (*f == nullptr && error->empty()) *error = std::string("no symbol ") + name;
}

const Assimp& assimp() {
  static const Assimp api = [] {
    Assimp a;
    void* lib = ::dlopen(GRASPBENCH_ASSIMP_SONAME, RTLD_NOW | RTLD_LOCAL);  // kept loaded: scenes live on
    if (lib == nullptr) {
      a.load_error = ::dlerror();
      return a;
    }
    bind(lib, "aiCreatePropertyStore", &a.create_store, &a.load_error);
    bind(lib, "aiSetImportPropertyInteger", &a.set_integer, &a.load_error);
    bind(lib, "aiImportFileExWithProperties", &a.import, &a.load_error);
    bind(lib, "aiReleaseImport", &a.release, &a.load_error);
    bind(lib, "aiReleasePropertyStore", &a.release_store, &a.load_error);
    bind(lib, "aiGetErrorString", &a.error, &a.load_error);
    return a;
  }();
  return api;
}

/// One import through the C API (in the child process of import_isolated).
struct Import {
  explicit Import(const fs::path& file) {
    const Assimp& a = assimp();
    if (!a.load_error.empty()) {
      throw Error("mesh '" + file.string() + "': cannot load the mesh library " GRASPBENCH_ASSIMP_SONAME ": " + a.load_error);
    }
    aiPropertyStore* store = a.create_store();
    // Robotics meshes are z-up (ROS, URDF): keep a COLLADA file's axes instead of letting assimp
    // rotate Z_UP files to y-up (RViz does the same). Its <unit meter="..."> is still applied.
    a.set_integer(store, AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, 1);
    // Triangulate polygons; join identical vertices so edge checks see shared vertices (STL stores
    // every triangle separately). No pre-transform: it merges meshes by material and loses groups.
    scene = a.import(file.c_str(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType,
                     nullptr, store);
    a.release_store(store);
    if (scene == nullptr || scene->mRootNode == nullptr) {
      const std::string why = a.error();
      if (scene != nullptr) a.release(scene);
      throw Error("mesh '" + file.string() + "': assimp cannot read it: " + why);
    }
  }
  ~Import() { assimp().release(scene); }
  Import(const Import&) = delete;
  Import& operator=(const Import&) = delete;
  const aiScene* scene = nullptr;
};

NamedMesh import_here(const fs::path& file, double scale_to_m) {
  const Import import(file);
  NamedMesh out;
  std::map<std::string, int> group_index;
  collect_node(import.scene, import.scene->mRootNode, aiMatrix4x4(), scale_to_m, &out, &group_index);
  return out;
}

// ---- The child process: assimp asserts (abort), faults and loops on malformed files (fuzz
// finding, tests/fuzz/regressions/mesh), so it reads each file in a forked child that sends the
// mesh back through a pipe. A crash or a hang is then an Error naming the file.

/// The longest a mesh import may take (scanned meshes of millions of triangles take seconds).
constexpr int kMeshImportTimeoutS = 120;

template <typename T>
void put(std::string* out, const T* data, std::size_t count) {
  const std::uint64_t n = count;
  out->append(reinterpret_cast<const char*>(&n), sizeof n);
  out->append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

std::string encode(const NamedMesh& m) {
  std::string out;
  put(&out, m.mesh.vertices_m.data(), m.mesh.vertices_m.size());
  put(&out, m.mesh.triangles.data(), m.mesh.triangles.size());
  put(&out, m.triangle_group.data(), m.triangle_group.size());
  for (const auto& name : m.group_names) put(&out, name.data(), name.size());
  return out;
}

/// Reads what encode wrote; false when `bytes` ends early (the child was cut off).
class Decoder {
 public:
  explicit Decoder(const std::string& bytes) : bytes_(bytes) {}
  template <typename T, typename V>
  bool get(V* out) {
    std::uint64_t n = 0;
    if (bytes_.size() - pos_ < sizeof n) return false;
    std::memcpy(&n, bytes_.data() + pos_, sizeof n);
    pos_ += sizeof n;
    if (n > (bytes_.size() - pos_) / sizeof(T)) return false;
    out->resize(n);
    if (n > 0) std::memcpy(static_cast<void*>(out->data()), bytes_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return true;
  }
  bool done() const { return pos_ == bytes_.size(); }

 private:
  const std::string& bytes_;
  std::size_t pos_ = 0;
};

bool decode(const std::string& bytes, NamedMesh* m) {
  Decoder d(bytes);
  if (!d.get<Eigen::Vector3d>(&m->mesh.vertices_m) || !d.get<Eigen::Vector3i>(&m->mesh.triangles) ||
      !d.get<int>(&m->triangle_group)) {
    return false;
  }
  while (!d.done()) {
    std::string name;
    if (!d.get<char>(&name)) return false;
    m->group_names.push_back(name);
  }
  const int groups = static_cast<int>(m->group_names.size());
  for (const auto& t : m->mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || std::size_t(t[k]) >= m->mesh.vertices_m.size()) return false;
  for (int g : m->triangle_group)
    if (g < 0 || g >= groups) return false;
  return m->triangle_group.size() == m->mesh.triangles.size();
}

[[noreturn]] void child_main(int fd, const fs::path& file, double scale_to_m) {
  // A fault in assimp must end this child by its signal, not run a handler inherited from the
  // parent (a sanitizer's or a fuzzer's, which would report the child's crash as its own).
  for (int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) ::signal(sig, SIG_DFL);
  std::string message;
  char status = 0;
  try {
    message = encode(import_here(file, scale_to_m));
  } catch (const std::exception& e) {
    status = 1;
    message = e.what();
  } catch (...) {
    status = 1;
    message = "mesh '" + file.string() + "': unknown error in the mesh reader";
  }
  message.insert(message.begin(), status);
  for (std::size_t done = 0; done < message.size();) {
    const ssize_t n = ::write(fd, message.data() + done, message.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ::_exit(3);
    done += std::size_t(n);
  }
  ::_exit(0);  // no atexit handlers, no flush of the parent's stdio buffers
}

/// All the child writes, or false after kMeshImportTimeoutS.
bool read_child(int fd, std::string* out) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kMeshImportTimeoutS);
  char buffer[1 << 16];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) return false;
    if (ready < 0) return true;  // the status and the bytes so far tell what happened
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;
    out->append(buffer, std::size_t(n));
  }
}

int wait_child(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

NamedMesh import_isolated(const fs::path& file, double scale_to_m) {
  (void)assimp();  // loaded here: a child must not start a one-time initialisation another thread may hold
  const std::string where = "mesh '" + file.string() + "': ";
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw Error(where + "cannot create a pipe for the mesh reader: " + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int e = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw Error(where + "cannot start the mesh reader: " + std::strerror(e));
  }
  if (pid == 0) {
    ::close(fds[0]);
    child_main(fds[1], file, scale_to_m);
  }
  ::close(fds[1]);
  std::string bytes;
  const bool finished = read_child(fds[0], &bytes);
  ::close(fds[0]);
  if (!finished) ::kill(pid, SIGKILL);
  const int status = wait_child(pid);
  if (!finished) throw Error(where + "assimp did not finish reading it in " + std::to_string(kMeshImportTimeoutS) + " s");
  if (WIFSIGNALED(status)) {
    throw Error(where + "assimp crashed reading it (signal " + std::to_string(WTERMSIG(status)) + ", " +
                ::strsignal(WTERMSIG(status)) + "): corrupt or unsupported file");
  }
  if (bytes.empty() || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw Error(where + "the mesh reader ended without a result (exit " + std::to_string(WEXITSTATUS(status)) + ")");
  }
  if (bytes[0] != 0) throw Error(bytes.substr(1));
  NamedMesh out;
  if (!decode(bytes.substr(1), &out)) throw Error(where + "the mesh reader's result is incomplete");
  return out;
}

/// The largest mesh file read (1 GiB; scanned objects are a few MB).
constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t(1) << 30;

NamedMesh load_named_mesh(const fs::path& file, double scale_to_m) {
  if (!(scale_to_m > 0.0) || !std::isfinite(scale_to_m)) {
    throw Error("mesh '" + file.string() + "': scale_to_m must be positive, got " + std::to_string(scale_to_m));
  }
  try {
    check_input_file(file, "mesh file", kMaxMeshFileBytes);
  } catch (const Error& e) {
    throw Error("mesh '" + file.string() + "': " + std::string(e.what()).substr(file.string().size() + 2));
  }
  NamedMesh out = import_isolated(file, scale_to_m);
  if (out.mesh.triangles.empty()) throw Error("mesh '" + file.string() + "': holds no triangles");
  for (const auto& v : out.mesh.vertices_m) {
    if (!v.allFinite()) throw Error("mesh '" + file.string() + "': has a non-finite vertex coordinate");
  }
  return out;
}

/// Vertex ids after merging vertices at the same position (to within 1e-9 of the extent), so
/// that meshes stored as triangle soups still count as closed.
std::vector<int> welded_ids(const Mesh& mesh, double cell) {
  struct Key {
    std::int64_t x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      return std::hash<std::int64_t>()(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
    }
  };
  std::unordered_map<Key, int, Hash> ids;
  ids.reserve(mesh.vertices_m.size() * 2);
  std::vector<int> out(mesh.vertices_m.size());
  for (std::size_t i = 0; i < mesh.vertices_m.size(); ++i) {
    const Eigen::Vector3d& p = mesh.vertices_m[i];
    Key k{std::llround(p.x() / cell), std::llround(p.y() / cell), std::llround(p.z() / cell)};
    auto it = ids.emplace(k, static_cast<int>(ids.size())).first;
    out[i] = it->second;
  }
  return out;
}

}  // namespace

Mesh load_mesh(const fs::path& file, double scale_to_m) { return load_named_mesh(file, scale_to_m).mesh; }

MeshCheck check_mesh(const Mesh& mesh) {
  MeshCheck check;
  if (mesh.vertices_m.empty()) return check;
  check.min_m = check.max_m = mesh.vertices_m.front();
  for (const auto& v : mesh.vertices_m) {
    check.min_m = check.min_m.cwiseMin(v);
    check.max_m = check.max_m.cwiseMax(v);
  }
  const double extent = std::max((check.max_m - check.min_m).maxCoeff(), 1e-12);
  const std::vector<int> id = welded_ids(mesh, extent * 1e-9);
  // Undirected edge -> number of triangles using it. Closed (watertight) means exactly two each.
  std::map<std::pair<int, int>, int> edge_uses;
  const int n = static_cast<int>(mesh.vertices_m.size());
  for (const auto& t : mesh.triangles) {
    if (t.minCoeff() < 0 || t.maxCoeff() >= n) {
      throw Error("check_mesh: triangle index out of range (" + std::to_string(t.minCoeff()) + ".." +
                  std::to_string(t.maxCoeff()) + ", " + std::to_string(n) + " vertices)");
    }
    const int a = id[t[0]], b = id[t[1]], c = id[t[2]];
    const Eigen::Vector3d cross =
        (mesh.vertices_m[t[1]] - mesh.vertices_m[t[0]]).cross(mesh.vertices_m[t[2]] - mesh.vertices_m[t[0]]);
    if (a == b || b == c || a == c || cross.norm() <= 1e-18 * extent * extent) {
      ++check.degenerate_triangles;
      continue;
    }
    for (auto e : {std::minmax(a, b), std::minmax(b, c), std::minmax(c, a)}) ++edge_uses[e];
  }
  for (const auto& [edge, uses] : edge_uses) {
    if (uses != 2) ++check.boundary_edges;
  }
  check.closed = check.boundary_edges == 0 && !edge_uses.empty();
  return check;
}

namespace {
/// Every listed part, the first included, must name a group of the mesh (a typo would silently
/// give the first part the whole mesh), and some triangles must stay visible to depth sensors.
void check_parts(const ConfigMap& map, const ObjectModel& model, const NamedMesh& named, const fs::path& mesh_file) {
  for (const auto& part : model.parts) {
    if (std::find(named.group_names.begin(), named.group_names.end(), part.name) == named.group_names.end()) {
      std::string groups;
      for (const auto& g : named.group_names) groups += (groups.empty() ? "" : ", ") + g;
      throw map.error("parts", "part '" + part.name + "' names no group of mesh '" + mesh_file.string() +
                                   "' (its groups: " + groups + ")");
    }
  }
  const bool visible = std::any_of(model.mesh_object.triangle_part.begin(), model.mesh_object.triangle_part.end(),
                                   [&](int p) { return !model.parts[static_cast<std::size_t>(p)].transparent_to_depth; });
  if (!visible) {
    throw map.error("parts", "every part is transparent_to_depth: a depth camera would see nothing of the object");
  }
}

ObjectModel load_object_uncached(const fs::path& file) {
  ObjectModel model;
  model.source_file = file.string();
  const std::string ext = file.extension().string();
  NamedMesh named;
  if (ext == ".yaml" || ext == ".yml") {
    const YAML::Node root = load_yaml_file(file);
    if (!root.IsMap()) throw ConfigError(file, yaml_line(root), "", "", "an object file must be a mapping");
    ConfigMap map(root, file);
    model.name = map.get_string("name");
    if (model.name.empty()) throw map.error("name", "must not be empty");
    map.get_string("description", "");  // free text for people (what it models, where sizes come from)
    const fs::path mesh_file = map.get_path("mesh");
    const double scale = map.get_real("mesh_scale_to_m", 1.0, 1e-9, 1e3);
    model.mass_kg = map.get_real("mass_kg", 1e-4, 1e3);
    model.friction = map.get_real("friction", 0.0, 10.0);
    try {
      named = load_named_mesh(mesh_file, scale);
    } catch (const ConfigError&) {
      throw;
    } catch (const Error& e) {
      throw map.error("mesh", e.what());
    }
    // Parts: triangles of the mesh group with a part's name belong to that part; triangles of
    // groups no part names belong to the first part.
    model.parts.clear();
    std::map<std::string, int> part_index;
    if (present(map, "parts")) {
      const YAML::Node parts = map.get_sequence("parts");
      for (std::size_t i = 0; i < parts.size(); ++i) {
        ConfigMap pm(parts[i], file, map.child_path("parts") + "[" + std::to_string(i) + "]");
        if (!parts[i].IsMap()) throw pm.error_here("each part must be a mapping {name, transparent_to_depth}");
        ObjectPart part;
        part.name = pm.get_string("name");
        part.transparent_to_depth = pm.get_bool("transparent_to_depth", false);
        pm.finish();
        if (!part_index.emplace(part.name, static_cast<int>(model.parts.size())).second) {
          throw pm.error("name", "duplicate part name");
        }
        model.parts.push_back(part);
      }
      if (model.parts.empty()) throw map.error("parts", "must list at least one part");
    } else {
      model.parts.push_back(ObjectPart{"body", false});
    }
    std::vector<int> group_to_part(named.group_names.size(), 0);
    for (std::size_t g = 0; g < named.group_names.size(); ++g) {
      auto it = part_index.find(named.group_names[g]);
      if (it != part_index.end()) group_to_part[g] = it->second;
    }
    model.mesh_object = named.mesh;
    model.mesh_object.triangle_part.resize(named.triangle_group.size());
    for (std::size_t t = 0; t < named.triangle_group.size(); ++t) {
      model.mesh_object.triangle_part[t] = group_to_part[named.triangle_group[t]];
    }
    if (present(map, "parts")) check_parts(map, model, named, mesh_file);
    // Optional convex decomposition for physics: each group of this mesh is one convex piece.
    if (present(map, "convex_pieces")) {
      const fs::path pieces_file = map.get_path("convex_pieces");
      NamedMesh pieces;
      try {
        pieces = load_named_mesh(pieces_file, scale);
      } catch (const Error& e) {
        throw map.error("convex_pieces", e.what());
      }
      model.convex_pieces_object.assign(pieces.group_names.size(), {});
      std::vector<std::set<int>> seen(pieces.group_names.size());
      for (std::size_t t = 0; t < pieces.mesh.triangles.size(); ++t) {
        const int g = pieces.triangle_group[t];
        for (int k = 0; k < 3; ++k) {
          const int v = pieces.mesh.triangles[t][k];
          if (seen[g].insert(v).second) model.convex_pieces_object[g].push_back(pieces.mesh.vertices_m[v]);
        }
      }
    }
    map.finish();
  } else {
    named = load_named_mesh(file, 1.0);
    model.name = file.stem().string();
    model.mesh_object = named.mesh;
    model.mesh_object.triangle_part.assign(named.mesh.triangles.size(), 0);
  }

  const MeshCheck check = check_mesh(model.mesh_object);
  if (!check.closed) {
    // Still usable for rendering; volume, centre of mass and stable poses are approximate.
    static std::mutex mutex;
    static std::set<std::string> warned;
    std::lock_guard<std::mutex> lock(mutex);
    if (warned.insert(file.string()).second) {
      std::cerr << "graspbench: warning: mesh of object '" << model.name << "' (" << file.string()
                << ") is not closed: " << check.boundary_edges << " boundary edge(s), "
                << check.degenerate_triangles << " degenerate triangle(s)\n";
    }
  }
  return model;
}
}  // namespace

ObjectModel load_object(const fs::path& file) {
  // Experiments name the same objects in many scene entries; parse each file (and its meshes)
  // once per process. The key includes the modification time, so an edited file is re-read.
  static std::mutex mutex;
  static std::map<std::pair<std::string, fs::file_time_type>, ObjectModel> cache;
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(file, ec);
  const auto stamp = fs::last_write_time(file, ec);
  if (ec) return load_object_uncached(file);
  const auto key = std::make_pair(canonical.string(), stamp);
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
  }
  ObjectModel model = load_object_uncached(file);
  std::lock_guard<std::mutex> lock(mutex);
  return cache.emplace(key, std::move(model)).first->second;
}

}  // namespace graspbench
