#include <graspbench/config.hpp>

#include <boost/dll/runtime_symbol_info.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace graspbench {

namespace fs = std::filesystem;

namespace {
/// Every mapping key must be a scalar: readers take keys as names, and yaml-cpp throws its own
/// bad-conversion exception (naming no file) for a list or mapping used as a key (fuzz finding,
/// tests/fuzz/regressions/gripper). Checked once here, for every file read through this function.
/// `visits` bounds the walk: aliases of aliases can make a small file a tree of billions of nodes.
void check_keys(const fs::path& file, const YAML::Node& node, std::size_t* visits) {
  if (++*visits > 1000000) throw ConfigError(file, 0, "", "", "holds more than 10^6 values (aliases expanded)");
  if (node.IsMap()) {
    for (const auto& entry : node) {
      if (!entry.first.IsScalar() && !entry.first.IsNull()) {
        throw ConfigError(file, yaml_line(entry.first), "", "", "a key must be a plain name, not a list or mapping");
      }
      check_keys(file, entry.second, visits);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) check_keys(file, item, visits);
  }
}
}  // namespace

YAML::Node load_yaml_file(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw ConfigError(file, 0, "", "", "file not found");
  if (fs::is_directory(file, ec)) throw ConfigError(file, 0, "", "", "is a folder, not a YAML file");
  std::ifstream in(file);
  if (!in) throw ConfigError(file, 0, "", "", "cannot be opened");
  try {
    YAML::Node root = YAML::Load(in);
    if (!root.IsDefined() || root.IsNull()) throw ConfigError(file, 0, "", "", "is empty");
    std::size_t visits = 0;
    check_keys(file, root, &visits);
    return root;
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file, e.mark.line + 1, "", "", "malformed YAML: " + e.msg);
  }
}

int yaml_line(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

namespace {
std::string scalar_text(const YAML::Node& node) {
  if (!node.IsDefined()) return "";
  if (node.IsScalar()) return node.Scalar();
  if (node.IsNull()) return "null";
  YAML::Emitter out;
  out << YAML::Flow << node;
  std::string text = out.c_str();
  return text.size() > 60 ? text.substr(0, 57) + "..." : text;
}
}  // namespace

ConfigMap::ConfigMap(YAML::Node node, fs::path file, std::string key_path)
    : node_(std::move(node)), file_(std::move(file)), key_path_(std::move(key_path)) {
  if (!node_.IsMap()) {
    throw ConfigError(file_, yaml_line(node_), key_path_, scalar_text(node_), "must be a mapping (key: value)");
  }
}

std::string ConfigMap::child_path(const std::string& key) const {
  return key_path_.empty() ? key : key_path_ + "." + key;
}

bool ConfigMap::has(const std::string& key) const {
  const YAML::Node& n = node_;
  return n[key].IsDefined();
}

YAML::Node ConfigMap::optional_node(const std::string& key) const {
  known_.insert(key);
  const YAML::Node& n = node_;
  return n[key];
}

YAML::Node ConfigMap::required(const std::string& key) const {
  YAML::Node value = optional_node(key);
  if (!value.IsDefined()) throw error_here("missing required key '" + child_path(key) + "'");
  return value;
}

YAML::Node ConfigMap::node(const std::string& key) const { return required(key); }

ConfigError ConfigMap::error(const std::string& key, const std::string& problem) const {
  const YAML::Node& n = node_;
  YAML::Node value = n[key];
  return ConfigError(file_, value.IsDefined() ? yaml_line(value) : yaml_line(node_), child_path(key),
                     scalar_text(value), problem);
}

ConfigError ConfigMap::error_here(const std::string& problem) const {
  return ConfigError(file_, yaml_line(node_), key_path_, "", problem);
}

namespace {
template <class T>
T convert(const ConfigMap& map, const std::string& key, const YAML::Node& value, const char* what) {
  if (!value.IsScalar()) throw map.error(key, std::string("must be ") + what);
  try {
    return value.as<T>();
  } catch (const YAML::Exception&) {
    throw map.error(key, std::string("must be ") + what);
  }
}

template <class T>
void check_bounds(const ConfigMap& map, const std::string& key, T v, std::optional<T> min, std::optional<T> max) {
  std::ostringstream bound;
  bound.precision(12);
  if (min && v < *min) {
    bound << *min;
    throw map.error(key, "must be >= " + bound.str());
  }
  if (max && v > *max) {
    bound << *max;
    throw map.error(key, "must be <= " + bound.str());
  }
}
}  // namespace

std::string ConfigMap::get_string(const std::string& key) const {
  return convert<std::string>(*this, key, required(key), "a string");
}
std::string ConfigMap::get_string(const std::string& key, const std::string& fallback) const {
  return has(key) ? get_string(key) : (known_.insert(key), fallback);
}
bool ConfigMap::get_bool(const std::string& key) const {
  return convert<bool>(*this, key, required(key), "true or false");
}
bool ConfigMap::get_bool(const std::string& key, bool fallback) const {
  return has(key) ? get_bool(key) : (known_.insert(key), fallback);
}
long long ConfigMap::get_int(const std::string& key, std::optional<long long> min, std::optional<long long> max) const {
  const long long v = convert<long long>(*this, key, required(key), "an integer");
  check_bounds(*this, key, v, min, max);
  return v;
}
long long ConfigMap::get_int(const std::string& key, long long fallback, std::optional<long long> min,
                             std::optional<long long> max) const {
  return has(key) ? get_int(key, min, max) : (known_.insert(key), fallback);
}
double ConfigMap::get_real(const std::string& key, std::optional<double> min, std::optional<double> max) const {
  const double v = convert<double>(*this, key, required(key), "a number");
  if (!std::isfinite(v)) throw error(key, "must be finite");
  check_bounds(*this, key, v, min, max);
  return v;
}
double ConfigMap::get_real(const std::string& key, double fallback, std::optional<double> min,
                           std::optional<double> max) const {
  return has(key) ? get_real(key, min, max) : (known_.insert(key), fallback);
}

std::vector<double> ConfigMap::get_reals(const std::string& key, std::size_t count) const {
  YAML::Node value = required(key);
  if (!value.IsSequence() || value.size() != count) {
    throw error(key, "must be a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> out;
  for (const auto& element : value) {
    double v = 0;
    try {
      v = element.as<double>();
    } catch (const YAML::Exception&) {
      throw error(key, "must be a list of " + std::to_string(count) + " numbers");
    }
    if (!std::isfinite(v)) throw error(key, "must hold finite numbers");
    out.push_back(v);
  }
  return out;
}

Eigen::Vector3d ConfigMap::get_vector3(const std::string& key) const {
  const auto v = get_reals(key, 3);
  return {v[0], v[1], v[2]};
}
Eigen::Vector3d ConfigMap::get_vector3(const std::string& key, const Eigen::Vector3d& fallback) const {
  return has(key) ? get_vector3(key) : (known_.insert(key), fallback);
}

Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy_rad) {
  return (Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d parse_pose(const ConfigMap& map) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = map.get_vector3("xyz", Eigen::Vector3d::Zero());
  const bool has_rpy = map.has("rpy");
  const bool has_quaternion = map.has("quaternion");
  if (has_rpy && has_quaternion) throw map.error("quaternion", "give either rpy or quaternion, not both");
  if (has_rpy) {
    T.linear() = rotation_from_rpy(map.get_vector3("rpy"));
  } else if (has_quaternion) {
    const auto q = map.get_reals("quaternion", 4);
    Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
    if (quat.norm() < 1e-9) throw map.error("quaternion", "must not be zero");
    T.linear() = quat.normalized().toRotationMatrix();
  }
  map.finish();
  return T;
}

Eigen::Isometry3d ConfigMap::get_pose(const std::string& key) const { return parse_pose(get_map(key)); }
Eigen::Isometry3d ConfigMap::get_pose(const std::string& key, const Eigen::Isometry3d& fallback) const {
  return has(key) ? get_pose(key) : (known_.insert(key), fallback);
}

ConfigMap ConfigMap::get_map(const std::string& key) const {
  YAML::Node value = required(key);
  if (!value.IsMap()) throw error(key, "must be a mapping (key: value)");
  return ConfigMap(value, file_, child_path(key));
}

YAML::Node ConfigMap::get_sequence(const std::string& key) const {
  YAML::Node value = required(key);
  if (!value.IsSequence()) throw error(key, "must be a list");
  return value;
}

fs::path ConfigMap::get_path(const std::string& key) const {
  const std::string text = get_string(key);
  if (text.empty()) throw error(key, "must not be empty");
  fs::path resolved = resolve_data_path(text, file_.parent_path());
  std::error_code ec;
  if (!fs::exists(resolved, ec)) throw error(key, "file not found (looked beside the file and in the data roots)");
  return resolved;
}

void ConfigMap::finish() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (known_.count(key)) continue;
    std::vector<std::string> allowed(known_.begin(), known_.end());
    std::string problem = "unknown key";
    auto close = closest_matches(key, allowed, 1);
    if (!close.empty() && edit_distance(key, close.front()) <= std::max<std::size_t>(2, key.size() / 3)) {
      problem += " (did you mean '" + close.front() + "'?)";
    }
    std::string list;
    for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
    problem += "; allowed here: " + list;
    throw ConfigError(file_, yaml_line(entry.first), child_path(key), "", problem);
  }
}

std::vector<fs::path> data_roots() {
  std::vector<fs::path> roots;
  if (const char* env = std::getenv("GRASPBENCH_DATA_PATH")) {
    std::stringstream list(env);
    std::string item;
    while (std::getline(list, item, ':'))
      if (!item.empty()) roots.emplace_back(item);
  }
  // An installed tree keeps its data beside its library (<prefix>/lib/../share/graspbench) and
  // reads nothing from the source tree it was built from, so a copied prefix runs anywhere; a
  // build tree (no share/ beside its lib/) reads the source tree's data.
  const fs::path libdir = boost::dll::this_line_location().parent_path().string();
  const fs::path installed = libdir.parent_path() / "share" / "graspbench";
  std::error_code ec;
  if (fs::is_directory(installed, ec)) {
    roots.push_back(installed);
  } else {
#ifdef GRASPBENCH_SOURCE_DIR
    roots.emplace_back(GRASPBENCH_SOURCE_DIR);
#endif
  }
  return roots;
}

fs::path resolve_data_path(const fs::path& path, const fs::path& base_dir) {
  std::error_code ec;
  if (path.is_absolute()) return path;
  const fs::path beside = base_dir.empty() ? path : base_dir / path;
  if (fs::exists(beside, ec)) return beside;
  if (fs::exists(path, ec)) return path;  // relative to the working directory
  for (const auto& root : data_roots()) {
    if (fs::exists(root / path, ec)) return root / path;
  }
  return beside;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::vector<std::string> closest_matches(const std::string& name, const std::vector<std::string>& candidates,
                                         std::size_t count) {
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const auto& c : candidates) {
    // A shared prefix (e.g. "cshape" for "cshap") ranks first; else the edit distance.
    const bool prefix = c.rfind(name, 0) == 0 || name.rfind(c, 0) == 0;
    scored.emplace_back(prefix ? 0 : edit_distance(name, c), c);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (std::size_t i = 0; i < scored.size() && i < count; ++i) out.push_back(scored[i].second);
  return out;
}

ParamValue read_param_value(const ParamSpec& spec, const ConfigMap& map, const std::string& key) {
  YAML::Node node = map.node(key);
  const std::string type_name = to_string(spec.type);
  ParamValue value;
  try {
    switch (spec.type) {
      case ParamType::boolean:
        if (!node.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
        value = node.as<bool>();
        break;
      case ParamType::integer:
        if (!node.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
        value = static_cast<std::int64_t>(node.as<long long>());
        break;
      case ParamType::real:
        if (!node.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
        value = node.as<double>();
        break;
      case ParamType::string:
        if (!node.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
        value = node.as<std::string>();
        break;
      case ParamType::real_list: {
        if (!node.IsSequence()) throw YAML::Exception(YAML::Mark(), "");
        std::vector<double> list;
        for (const auto& e : node) list.push_back(e.as<double>());
        value = list;
        break;
      }
      case ParamType::string_map: {
        if (!node.IsMap()) throw YAML::Exception(YAML::Mark(), "");
        StringMap m;
        for (const auto& e : node) m[e.first.as<std::string>()] = e.second.as<std::string>();
        value = m;
        break;
      }
    }
  } catch (const YAML::Exception&) {
    throw map.error(key, "must be of type " + type_name + (spec.unit.empty() ? "" : " [" + spec.unit + "]"));
  }
  const std::string problem = check_param_value(spec, value);
  if (!problem.empty()) throw map.error(key, problem);
  return value;
}

ParamSet read_params(const std::vector<ParamSpec>& specs, const ConfigMap& params) {
  ParamSet set = default_params(specs);
  std::vector<std::string> declared;
  for (const auto& spec : specs) declared.push_back(spec.name);
  for (const auto& entry : params.yaml()) {
    const std::string key = entry.first.as<std::string>();
    auto spec = std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == key; });
    if (spec == specs.end()) {
      std::string problem = "parameter not declared by the plugin";
      auto close = closest_matches(key, declared, 3);
      if (!close.empty()) {
        std::string list;
        for (const auto& c : close) list += (list.empty() ? "" : ", ") + c;
        problem += "; closest declared: " + list;
      }
      throw ConfigError(params.file(), yaml_line(entry.first), params.child_path(key), scalar_text(entry.second),
                        problem);
    }
    set.set(key, read_param_value(*spec, params, key));
  }
  return set;
}

}  // namespace graspbench
