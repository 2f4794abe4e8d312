// Gripper files (configs/grippers/*.yaml), schema in docs/grippers.md, read strictly: unknown
// keys, wrong types and impossible dimensions are ConfigErrors naming the file, line and key.
// Plugin-specific sections (`plugins:`) pass through unread; each plugin reads its own.
#include <graspbench/config.hpp>
#include <graspbench/gripper.hpp>

#include <cmath>
#include <sstream>

namespace graspbench {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

/// A length that must be strictly positive (get_real's bounds are inclusive).
double positive(const ConfigMap& map, const std::string& key, double max_m) {
  const double v = map.get_real(key, 0.0, max_m);
  if (v <= 0.0) throw map.error(key, "must be > 0");
  return v;
}

/// `plugins:`: plugin name -> a mapping the framework does not read (docs/grippers.md).
std::shared_ptr<const YAML::Node> read_plugin_sections(const ConfigMap& root) {
  if (!root.has("plugins")) return nullptr;
  const ConfigMap plugins = root.get_map("plugins");
  for (const auto& entry : plugins.yaml()) {
    const std::string name = entry.first.as<std::string>();
    plugins.get_map(name);  // must be a mapping; its keys are the plugin's to check
  }
  plugins.finish();
  return std::make_shared<const YAML::Node>(plugins.yaml());
}

}  // namespace

GripperModel load_gripper(const std::filesystem::path& file) {
  const ConfigMap root(load_yaml_file(file), file);
  GripperModel g;
  g.source_file = file.string();
  g.name = root.get_string("name");
  if (g.name.empty()) throw root.error("name", "must not be empty");
  const std::string type = root.get_string("type");
  if (type == "under_actuated") {
    g.type = GripperType::under_actuated;
  } else if (type == "parallel_jaw") {
    g.type = GripperType::parallel_jaw;
  } else {
    throw root.error("type", "must be under_actuated or parallel_jaw");
  }
  g.provenance = root.get_string("provenance");
  if (g.provenance.empty()) throw root.error("provenance", "must say where the dimensions come from");
  const bool under = g.type == GripperType::under_actuated;

  const ConfigMap f = root.get_map("fingers");
  g.finger_count = int(f.get_int("count", 1, 5));
  g.finger_thickness_m = positive(f, "thickness_m", 0.2);
  g.width_m = positive(f, "width_m", 1.0);
  g.max_opening_m = positive(f, "max_opening_m", 2.0);
  if (under) {
    g.proximal_length_m = positive(f, "proximal_length_m", 0.5);
    g.distal_length_m = positive(f, "distal_length_m", 0.5);
    g.finger_depth_m = f.get_real("depth_m", 0.0, 0.0, 0.5);
  } else {
    g.finger_depth_m = positive(f, "depth_m", 0.5);
    g.proximal_length_m = f.get_real("proximal_length_m", 0.0, 0.0, 0.5);
    g.distal_length_m = f.get_real("distal_length_m", 0.0, 0.0, 0.5);
  }
  g.max_grip_force_n = positive(f, "max_grip_force_n", 10000.0);
  // The fingers stand straight along +z_G at y = +-max_opening/2 and fold round the object.
  if (under && g.proximal_length_m + g.distal_length_m < 0.5 * g.max_opening_m)
    throw f.error("distal_length_m", "proximal + distal (" + num(g.proximal_length_m + g.distal_length_m) +
                                         " m) cannot reach around half the opening (" +
                                         num(0.5 * g.max_opening_m) + " m)");
  f.finish();

  const ConfigMap palm = root.get_map("palm");
  const std::vector<double> size = palm.get_reals("size_m", 3);
  for (int i = 0; i < 3; ++i)
    if (!(size[std::size_t(i)] > 0.0 && size[std::size_t(i)] <= 2.0))
      throw palm.error("size_m", "must hold three edge lengths in (0, 2] m");
  g.palm_size_m = Eigen::Vector3d(size[0], size[1], size[2]);
  g.palm_offset_m = palm.get_real("offset_m", 0.0, 1.0);
  palm.finish();

  g.mass_kg = positive(root, "mass_kg", 50.0);
  g.T_flange_grasp = root.get_pose("mount");
  g.plugin_sections = read_plugin_sections(root);
  root.finish();
  return g;
}

std::optional<ConfigMap> plugin_section(const GripperModel& gripper, const std::string& plugin) {
  if (!gripper.plugin_sections) return std::nullopt;
  const YAML::Node& sections = *gripper.plugin_sections;
  const YAML::Node section = sections[plugin];
  if (!section.IsDefined()) return std::nullopt;
  return ConfigMap(section, gripper.source_file, "plugins." + plugin);
}

void set_plugin_section(GripperModel* gripper, const std::string& plugin, const std::string& yaml_mapping) {
  YAML::Node sections = gripper->plugin_sections ? YAML::Clone(*gripper->plugin_sections) : YAML::Node(YAML::NodeType::Map);
  const YAML::Node section = YAML::Load(yaml_mapping);
  throw_unless(section.IsMap(), "plugin section '" + plugin + "' must be a mapping: " + yaml_mapping);
  sections[plugin] = section;
  gripper->plugin_sections = std::make_shared<const YAML::Node>(sections);
}

}  // namespace graspbench
