// load_gripper (strict schema, docs/grippers.md), grasps.json round trip
// (docs/grasps_json.md) and `graspbench grasp` on a rendered cloud.
#include <graspbench/cloud_io.hpp>
#include <graspbench/error.hpp>
#include <graspbench/grasp_io.hpp>
#include <graspbench/gripper.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace graspbench;

namespace {

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("graspbench_grasp_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path p = temp_dir() / name;
  std::ofstream(p) << text;
  return p;
}

const char* const kGoodGripper = R"(name: test
type: under_actuated
provenance: made up for a test
plugins: {cshape: {r1_m: 0.05, r2_m: 0.08, width_m: 0.04}, other_plugin: {any: [1, 2]}}
fingers: {count: 2, thickness_m: 0.02, width_m: 0.04, proximal_length_m: 0.05, distal_length_m: 0.04, max_opening_m: 0.10, max_grip_force_n: 20}
palm: {size_m: [0.09, 0.07, 0.06], offset_m: 0.055}
mass_kg: 0.6
mount: {xyz: [0, 0, 0.115], rpy: [0, 0, 0]}
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// ---- gripper files ------------------------------------------------------------------------------

TEST(Gripper, EveryShippedGripperLoads) {
  int count = 0, under = 0, parallel = 0;
  for (const auto& e : fs::directory_iterator(fs::path(GRASPBENCH_SOURCE_DIR) / "configs/grippers")) {
    if (e.path().extension() != ".yaml") continue;
    const GripperModel g = load_gripper(e.path());
    ++count;
    EXPECT_FALSE(g.provenance.empty()) << e.path();
    EXPECT_GT(g.width_m, 0.0) << e.path();
    EXPECT_GT(g.max_opening_m, 0.0) << e.path();
    if (g.type == GripperType::under_actuated) {
      ++under;
      EXPECT_TRUE(plugin_section(g, "cshape")) << e.path();  // the C-shape grippers
    } else {
      ++parallel;
    }
  }
  EXPECT_GE(under, 3);
  EXPECT_GE(parallel, 1);
  const GripperModel lacquey = load_gripper(fs::path(GRASPBENCH_SOURCE_DIR) / "configs/grippers/lacquey_fetch.yaml");
  EXPECT_EQ(lacquey.name, "lacquey_fetch");
  EXPECT_DOUBLE_EQ(plugin_section(lacquey, "cshape")->get_real("r1_m"), 0.05);
  EXPECT_DOUBLE_EQ(plugin_section(lacquey, "cshape")->get_real("r2_m"), 0.08);
  EXPECT_DOUBLE_EQ(lacquey.width_m, 0.04);
  EXPECT_DOUBLE_EQ(lacquey.max_opening_m, 0.10);
  EXPECT_EQ(lacquey.finger_count, 2);
  EXPECT_DOUBLE_EQ(lacquey.palm_offset_m, 0.055);
  EXPECT_DOUBLE_EQ(lacquey.T_flange_grasp.translation().z(), 0.115);
  (void)count;
}

TEST(Gripper, MapsEveryKey) {
  const GripperModel g = load_gripper(write_file("good.yaml", kGoodGripper));
  EXPECT_EQ(g.type, GripperType::under_actuated);
  EXPECT_EQ(g.provenance, "made up for a test");
  EXPECT_DOUBLE_EQ(g.finger_thickness_m, 0.02);
  EXPECT_DOUBLE_EQ(g.proximal_length_m, 0.05);
  EXPECT_DOUBLE_EQ(g.distal_length_m, 0.04);
  EXPECT_DOUBLE_EQ(g.max_opening_m, 0.10);
  EXPECT_DOUBLE_EQ(g.max_grip_force_n, 20);
  EXPECT_TRUE(g.palm_size_m.isApprox(Eigen::Vector3d(0.09, 0.07, 0.06)));
  EXPECT_DOUBLE_EQ(g.mass_kg, 0.6);
}

TEST(Gripper, PluginSectionsPassThroughUnread) {
  const fs::path file = write_file("good.yaml", kGoodGripper);
  const GripperModel g = load_gripper(file);
  const std::optional<ConfigMap> other = plugin_section(g, "other_plugin");
  ASSERT_TRUE(other);
  EXPECT_EQ(other->get_sequence("any").size(), 2u);
  EXPECT_EQ(other->key_path(), "plugins.other_plugin");  // a plugin's errors name file and key
  EXPECT_EQ(other->file(), file);
  EXPECT_FALSE(plugin_section(g, "absent"));
  GripperModel copy = g;
  set_plugin_section(&copy, "absent", "{x: 1}");
  EXPECT_TRUE(plugin_section(copy, "absent"));
  EXPECT_FALSE(plugin_section(g, "absent"));  // the original keeps its own sections
}

void expect_config_error(const std::string& text, const std::string& key, const std::string& what) {
  try {
    load_gripper(write_file("bad.yaml", text));
    ADD_FAILURE() << "no error for " << key;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_GT(e.line(), 0) << e.what();
  }
}

TEST(Gripper, ImpossibleDimensionsNameTheKey) {
  // A plugin's section must be a mapping; what is in it is the plugin's to check.
  expect_config_error(replace(kGoodGripper, "other_plugin: {any: [1, 2]}", "other_plugin: 5"), "plugins.other_plugin",
                      "mapping");
  expect_config_error(replace(kGoodGripper, "plugins: {", "cshape: {r1_m: 0.05}\nplugins: {"), "cshape", "");
  expect_config_error(replace(kGoodGripper, "thickness_m: 0.02", "thickness_m: 0"), "fingers.thickness_m", "> 0");
  expect_config_error(replace(kGoodGripper, "max_opening_m: 0.10, ", ""), "fingers.max_opening_m", "missing");
  // Fingers of 0.03 m in all cannot fold round half an opening of 0.10 m.
  expect_config_error(replace(kGoodGripper, "proximal_length_m: 0.05, distal_length_m: 0.04",
                              "proximal_length_m: 0.02, distal_length_m: 0.01"),
                      "fingers.distal_length_m", "cannot reach");
  expect_config_error(replace(kGoodGripper, "size_m: [0.09, 0.07, 0.06]", "size_m: [0.09, 0.07]"), "palm.size_m", "3");
  expect_config_error(replace(kGoodGripper, "count: 2", "count: 9"), "fingers.count", "<= 5");
  expect_config_error(replace(kGoodGripper, "mass_kg: 0.6", "mass_kg: 0.6\ncolour: red"), "colour", "");
  expect_config_error(replace(kGoodGripper, "type: under_actuated", "type: suction"), "type", "under_actuated or parallel_jaw");
  // Parallel jaw: no plugin section needed, but opening, pad depth and width are.
  std::string jaw = replace(kGoodGripper, "type: under_actuated", "type: parallel_jaw");
  jaw = replace(jaw, "plugins: {cshape: {r1_m: 0.05, r2_m: 0.08, width_m: 0.04}, other_plugin: {any: [1, 2]}}\n", "");
  expect_config_error(jaw, "fingers.depth_m", "missing");
  jaw = replace(jaw, "max_opening_m: 0.10, ", "max_opening_m: 0.08, depth_m: 0.04, ");
  jaw = replace(jaw, "offset_m: 0.055", "offset_m: 0.02");
  const GripperModel g = load_gripper(write_file("jaw.yaml", jaw));
  EXPECT_EQ(g.type, GripperType::parallel_jaw);
  EXPECT_DOUBLE_EQ(g.max_opening_m, 0.08);
  EXPECT_FALSE(g.plugin_sections);
}

// ---- grasps.json ----------------------------------------------------------------------------------

TEST(GraspFile, RoundTripsBitForBit) {
  GraspFile f;
  f.synthesizer = "cshape";
  f.gripper_file = "configs/grippers/lacquey_fetch.yaml";
  f.cloud_file = "cloud.pcd";
  f.cloud_points = 1234;
  f.T_world_camera.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  f.T_world_camera.translation() = Eigen::Vector3d(0.1, -0.2, 1.0 / 3.0);
  f.result.status = Status::ok;
  f.result.message = "fine \"quoted\"";
  for (int i = 0; i < 3; ++i) {
    Grasp g;
    g.T_world_grasp.rotate(Eigen::AngleAxisd(0.1 * i + 0.05, Eigen::Vector3d(0.3, -1, 0.2).normalized()));
    g.T_world_grasp.translation() = Eigen::Vector3d(0.01 * i, M_PI / 10, -1e-7);
    g.score = 3.0 - 0.1 * i;
    g.opening_width_m = 0.1;
    g.synthesizer = "cshape";
    g.gripper = "lacquey_fetch";
    g.metrics["sigma_rad"] = g.score;
    g.metrics["variance_m"] = 0.00123456789;
    f.result.grasps.push_back(g);
  }
  f.result.diagnostics.values["normals_tried"] = 7;
  f.result.diagnostics.add_time("step2_normals", 0.000123);
  f.result.diagnostics.add_time("total", 0.0042);
  const fs::path p = temp_dir() / "grasps.json";
  write_grasp_file(p, f);
  const GraspFile r = read_grasp_file(p);
  EXPECT_EQ(r.synthesizer, f.synthesizer);
  EXPECT_EQ(r.gripper_file, f.gripper_file);
  EXPECT_EQ(r.cloud_file, f.cloud_file);
  EXPECT_EQ(r.cloud_points, f.cloud_points);
  EXPECT_TRUE(r.T_world_camera.matrix() == f.T_world_camera.matrix());
  EXPECT_EQ(r.result.status, Status::ok);
  EXPECT_EQ(r.result.message, f.result.message);
  ASSERT_EQ(r.result.grasps.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(r.result.grasps[i].T_world_grasp.matrix() == f.result.grasps[i].T_world_grasp.matrix());
    EXPECT_EQ(r.result.grasps[i].score, f.result.grasps[i].score);
    EXPECT_EQ(r.result.grasps[i].metrics, f.result.grasps[i].metrics);
    EXPECT_EQ(r.result.grasps[i].gripper, "lacquey_fetch");
  }
  EXPECT_EQ(r.result.diagnostics.values, f.result.diagnostics.values);
  EXPECT_EQ(r.result.diagnostics.step_times_s, f.result.diagnostics.step_times_s);
}

TEST(GraspFile, ErrorsNameTheFileAndField) {
  auto expect_error = [](const std::string& text, const std::string& field) {
    const fs::path p = write_file("broken.json", text);
    try {
      read_grasp_file(p);
      ADD_FAILURE() << "no error for " << field;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  expect_error("{", "JSON");
  expect_error(R"({"format": "other", "version": 1})", "format");
  GraspFile f;
  Grasp g;
  f.result.grasps.push_back(g);
  const fs::path good = temp_dir() / "good.json";
  write_grasp_file(good, f);
  std::stringstream ss;
  ss << std::ifstream(good).rdbuf();
  const std::string text = ss.str();
  expect_error(replace(text, "\"score\"", "\"scor\""), "grasps[0].score");
  expect_error(replace(text, "\"status\": \"ok\"", "\"status\": \"fine\""), "status");
  std::string not_rotation = text;
  const auto one = not_rotation.find("1.0", not_rotation.find("T_world_grasp"));
  ASSERT_NE(one, std::string::npos);
  not_rotation.replace(one, 3, "2.0");
  expect_error(not_rotation, "grasps[0].T_world_grasp.rotation");
  EXPECT_THROW(read_grasp_file(temp_dir() / "missing.json"), Error);
}

// ---- graspbench grasp -----------------------------------------------------------------------------

/// Ray-cast of an upright cylinder (axis along camera -y, i.e. up) 0.6 m in front of the camera.
PointCloud cylinder_cloud(double radius, double half_height, double depth) {
  PointCloud cloud;
  const double f = 570.3, cx = 319.5, cy = 239.5;
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const Eigen::Vector3d d((u - cx) / f, (v - cy) / f, 1.0);
      // Lateral surface: (t dx)^2 + (t dz - depth)^2 = r^2.
      const double a = d.x() * d.x() + d.z() * d.z(), b = -2 * depth * d.z(), c = depth * depth - radius * radius;
      const double disc = b * b - 4 * a * c;
      if (disc < 0) continue;
      const double t = (-b - std::sqrt(disc)) / (2 * a);
      const Eigen::Vector3d p = t * d;
      if (std::abs(p.y()) > half_height) continue;
      cloud.points.push_back(p.cast<float>());
    }
  cloud.width = std::uint32_t(cloud.points.size());
  return cloud;
}

int run_cli(const std::string& args, std::string* output) {
  const fs::path out = temp_dir() / "cli_output.txt";
  const std::string cmd = std::string(GRASPBENCH_BINARY_DIR) + "/bin/graspbench grasp " + args + " > " +
                          out.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::stringstream ss;
  ss << std::ifstream(out).rdbuf();
  *output = ss.str();
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(GraspCommand, FindsAGraspOnARenderedCylinderAndWritesGraspsJson) {
  const fs::path cloud = temp_dir() / "cylinder.pcd";
  write_cloud(cloud, cylinder_cloud(0.03, 0.08, 0.6));
  const fs::path json = temp_dir() / "grasps.json";
  std::string out;
  const int rc = run_cli("--cloud " + cloud.string() + " --synthesiser cshape --param mode=all --out " + json.string(), &out);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("best grasp"), std::string::npos) << out;
  EXPECT_NE(out.find("step5_centre"), std::string::npos) << out;
  const GraspFile f = read_grasp_file(json);
  EXPECT_EQ(f.synthesizer, "cshape");
  ASSERT_FALSE(f.result.grasps.empty());
  // Cylinder axis = camera y: the best grasp closes across it.
  EXPECT_LT(std::abs(f.result.grasps.front().closing_axis_world().y()), 0.2);
}

TEST(GraspCommand, CameraOptionReportsGraspsInTheCloudFrame) {
  // The same view, with the cloud expressed in a world frame where the camera sits at (1, 0, 0.5)
  // looking along -x at the cylinder (up = +z).
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  T_world_camera.linear().col(0) = Eigen::Vector3d(0, 1, 0);   // right
  T_world_camera.linear().col(1) = Eigen::Vector3d(0, 0, -1);  // down
  T_world_camera.linear().col(2) = Eigen::Vector3d(-1, 0, 0);  // forward
  T_world_camera.translation() = Eigen::Vector3d(1.0, 0.0, 0.5);
  const PointCloud world = transform_cloud(cylinder_cloud(0.03, 0.08, 0.6), T_world_camera, "world");
  const fs::path cloud = temp_dir() / "cylinder_world.pcd";
  write_cloud(cloud, world);
  const fs::path json = temp_dir() / "grasps_world.json";
  std::string out;
  const int rc = run_cli("--cloud " + cloud.string() + " --camera 1,0,0.5 --out " + json.string(), &out);
  ASSERT_EQ(rc, 0) << out;
  const GraspFile f = read_grasp_file(json);
  ASSERT_FALSE(f.result.grasps.empty());
  const Grasp& g = f.result.grasps.front();
  EXPECT_LT(std::abs(g.closing_axis_world().z()), 0.2);             // across the vertical axis
  EXPECT_LT(std::hypot(g.centre_world().y(), g.centre_world().z() - 0.5), 0.1);  // at the cylinder
  EXPECT_NEAR(g.centre_world().x(), 0.4, 0.06);
}

TEST(GraspCommand, BadParameterAndEmptyCloudAreReported) {
  const fs::path cloud = temp_dir() / "cylinder2.pcd";
  write_cloud(cloud, cylinder_cloud(0.03, 0.08, 0.6));
  std::string out;
  EXPECT_EQ(run_cli("--cloud " + cloud.string() + " --param normal_kk=5", &out), 2) << out;
  EXPECT_NE(out.find("normal_k"), std::string::npos) << out;
  EXPECT_EQ(run_cli("--cloud " + cloud.string() + " --param normal_k=1", &out), 2) << out;
  EXPECT_EQ(run_cli("--synthesiser cshape", &out), 2) << out;
  PointCloud few;
  for (int i = 0; i < 4; ++i) few.points.emplace_back(0.01f * i, 0.0f, 0.6f);
  few.width = 4;
  const fs::path tiny = temp_dir() / "tiny.pcd";
  write_cloud(tiny, few);
  EXPECT_EQ(run_cli("--cloud " + tiny.string(), &out), 1) << out;
  EXPECT_NE(out.find("invalid_input"), std::string::npos) << out;
}

}  // namespace
