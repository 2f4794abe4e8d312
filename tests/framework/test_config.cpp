// Strict configuration: every bad value is an error naming file, line, key and value.
#include "test_support.hpp"

#include <graspbench/config.hpp>
#include <graspbench/experiment.hpp>

#include <gtest/gtest.h>

namespace graspbench {
namespace {

using test::TempDir;

/// The ConfigError thrown by `f`, or a failed test.
template <class F>
ConfigError config_error(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError thrown";
  return ConfigError("", 0, "", "", "");
}

ParamSpec range_spec() { return real_param("leaf_m", 0.005, "m", 0.0, 0.1, "a leaf"); }

TEST(Params, DefaultsFillAndValuesValidate) {
  const std::vector<ParamSpec> specs = {range_spec(), int_param("k", 10, 1, 100, "neighbours"),
                                        string_param("mode", "first", {"first", "all"}, "mode")};
  YAML::Node node = YAML::Load("{leaf_m: 0.01, mode: all}");
  const ParamSet set = read_params(specs, ConfigMap(node, "x.yaml", "params"));
  EXPECT_DOUBLE_EQ(set.get_real("leaf_m"), 0.01);
  EXPECT_EQ(set.get_int("k"), 10);
  EXPECT_EQ(set.get_string("mode"), "all");
}

TEST(Params, IntegerAcceptedForRealButNotTheReverse) {
  const std::vector<ParamSpec> specs = {range_spec(), int_param("k", 10, 1, 100, "neighbours")};
  YAML::Node ok = YAML::Load("{leaf_m: 0}");
  EXPECT_DOUBLE_EQ(read_params(specs, ConfigMap(ok, "x.yaml", "params")).get_real("leaf_m"), 0.0);
  YAML::Node bad = YAML::Load("{k: 2.5}");
  const ConfigError e = config_error([&] { read_params(specs, ConfigMap(bad, "x.yaml", "params")); });
  EXPECT_EQ(e.key(), "params.k");
  EXPECT_EQ(e.value(), "2.5");
}

TEST(Params, OutOfRangeAndBadChoiceNameTheValue) {
  const std::vector<ParamSpec> specs = {range_spec(), string_param("mode", "first", {"first", "all"}, "mode")};
  YAML::Node far = YAML::Load("{leaf_m: 0.5}");
  ConfigError e = config_error([&] { read_params(specs, ConfigMap(far, "x.yaml", "params")); });
  EXPECT_EQ(e.value(), "0.5");
  EXPECT_NE(e.problem().find("maximum 0.1 m"), std::string::npos) << e.what();
  YAML::Node choice = YAML::Load("{mode: some}");
  e = config_error([&] { read_params(specs, ConfigMap(choice, "x.yaml", "params")); });
  EXPECT_NE(e.problem().find("first, all"), std::string::npos) << e.what();
}

TEST(Params, UndeclaredParameterSuggestsClosest) {
  YAML::Node node = YAML::Load("leaf_m: 0.01\nleaf: 0.1\n");
  const ConfigError e = config_error([&] { read_params({range_spec()}, ConfigMap(node, "x.yaml", "params")); });
  EXPECT_EQ(e.key(), "params.leaf");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.problem().find("leaf_m"), std::string::npos) << e.what();
}

TEST(ConfigMap, UnknownKeyNamesLineAndSuggestion) {
  TempDir dir;
  const auto file = dir.write("c.yaml", "name: x\ntrails: 3\n");
  const ConfigMap map(load_yaml_file(file), file);
  map.get_string("name");
  map.get_int("trials", 1, 1, 10);
  const ConfigError e = config_error([&] { map.finish(); });
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "trails");
  EXPECT_NE(e.problem().find("did you mean 'trials'"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("c.yaml:2"), std::string::npos) << e.what();
}

TEST(ConfigMap, MalformedMissingAndEmptyFiles) {
  TempDir dir;
  EXPECT_NE(std::string(config_error([&] { load_yaml_file(dir.path() / "none.yaml"); }).what()).find("not found"),
            std::string::npos);
  const auto bad = dir.write("bad.yaml", "name: [unclosed\n");
  EXPECT_NE(config_error([&] { load_yaml_file(bad); }).problem().find("malformed YAML"), std::string::npos);
  const auto empty = dir.write("empty.yaml", "");
  EXPECT_NE(config_error([&] { load_yaml_file(empty); }).problem().find("empty"), std::string::npos);
}

TEST(ConfigMap, PosesFromRpyAndQuaternion) {
  YAML::Node node = YAML::Load("{a: {xyz: [1, 2, 3], rpy: [0, 0, 1.5707963267948966]}, b: {quaternion: [0, 0, 0, 1]}}");
  const ConfigMap map(node, "p.yaml");
  const Eigen::Isometry3d a = map.get_pose("a");
  EXPECT_TRUE(a.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_TRUE((a.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  const Eigen::Isometry3d b = map.get_pose("b");
  EXPECT_TRUE((b.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitX(), 1e-12));
  YAML::Node both = YAML::Load("{c: {rpy: [0, 0, 0], quaternion: [1, 0, 0, 0]}}");
  EXPECT_EQ(config_error([&] { ConfigMap(both, "p.yaml").get_pose("c"); }).key(), "c.quaternion");
}

TEST(Experiment, UnknownPluginListsClosestNames) {
  TempDir dir;
  const auto file = dir.write("e.yaml", "name: e\npipeline:\n  sensor: {plugin: pcd_fil}\n");
  const Registry registry(test::test_plugin_path());
  const ConfigError e = config_error([&] { load_experiment(file, registry); });
  EXPECT_EQ(e.key(), "pipeline.sensor.plugin");
  EXPECT_EQ(e.value(), "pcd_fil");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.problem().find("closest known: pcd_file"), std::string::npos) << e.what();
}

TEST(Experiment, WrongKindUndeclaredParamAndWrongTypeAreRefused) {
  TempDir dir;
  const Registry registry(test::test_plugin_path());
  const auto kind = dir.write("k.yaml", "name: e\npipeline:\n  sensor: {plugin: table_segmenter}\n");
  EXPECT_NE(config_error([&] { load_experiment(kind, registry); }).problem().find("needs a sensor"), std::string::npos);
  const auto undeclared = dir.write("u.yaml",
                                    "name: e\npipeline:\n  sensor: {plugin: pcd_file}\n"
                                    "  segmenter:\n    plugin: table_segmenter\n    params: {voxel_leaf: 0.01}\n");
  const ConfigError u = config_error([&] { load_experiment(undeclared, registry); });
  EXPECT_EQ(u.key(), "pipeline.segmenter.params.voxel_leaf");
  EXPECT_EQ(u.line(), 6);
  const auto typed = dir.write("t.yaml",
                               "name: e\npipeline:\n  sensor: {plugin: pcd_file}\n"
                               "  segmenter: {plugin: table_segmenter, params: {voxel_leaf_m: fine}}\n");
  const ConfigError t = config_error([&] { load_experiment(typed, registry); });
  EXPECT_EQ(t.key(), "pipeline.segmenter.params.voxel_leaf_m");
  EXPECT_EQ(t.value(), "fine");
}

TEST(Experiment, GraspStagesNeedDistinctLabelsAndAGripper) {
  TempDir dir;
  const Registry registry(test::test_plugin_path());
  const auto no_gripper = dir.write("g.yaml",
                                    "name: e\npipeline:\n  sensor: {plugin: pcd_file}\n"
                                    "  grasp:\n    - {plugin: misbehaving_synthesizer}\n");
  EXPECT_NE(config_error([&] { load_experiment(no_gripper, registry); }).problem().find("no gripper"), std::string::npos);
  test::write_test_gripper(dir);
  const auto twice = dir.write("d.yaml",
                               "name: e\ngripper: gripper.yaml\npipeline:\n  sensor: {plugin: pcd_file}\n"
                               "  grasp:\n    - {plugin: misbehaving_synthesizer}\n    - {plugin: misbehaving_synthesizer}\n");
  EXPECT_NE(config_error([&] { load_experiment(twice, registry); }).problem().find("share this label"), std::string::npos);
}


// One binding per field: the declarations and the read both come from describe().
enum class Shade { light, dark };
struct BoundConfig {
  double leaf_m = 0.005;
  int k = 10;
  std::int64_t budget = 7;
  bool fast = true;
  std::string name = "x";
  Shade shade = Shade::dark;
  std::vector<double> box_m = {1, 2, 3};
  StringMap extra = {{"a", "1"}};
  double unbound = 42.0;
};
void describe(ParamVisitor& v, BoundConfig& c) {
  v.real("leaf_m", c.leaf_m, "m", 0.0, 0.1, "a leaf");
  v.integer("k", c.k, 1, 100, "neighbours");
  v.integer("budget", c.budget, 0, 1e6, "tries");
  v.boolean("fast", c.fast, "go fast");
  v.text("name", c.name, {}, "a name");
  v.choice("shade", c.shade, {{"light", Shade::light}, {"dark", Shade::dark}}, "how dark");
  v.list("box_m", c.box_m, "m", "a box");
  v.map("extra", c.extra, "more");
}

TEST(Params, BindingDeclaresEveryFieldWithTheStructsDefaults) {
  const std::vector<ParamSpec> specs = param_specs(describe);
  ASSERT_EQ(specs.size(), 8u);
  EXPECT_EQ(specs[0].name, "leaf_m");
  EXPECT_EQ(specs[0].unit, "m");
  EXPECT_EQ(*specs[0].max, 0.1);
  EXPECT_EQ(std::get<double>(specs[0].default_value), 0.005);
  EXPECT_EQ(std::get<std::int64_t>(specs[1].default_value), 10);
  EXPECT_EQ(specs[5].type, ParamType::string);
  EXPECT_EQ(std::get<std::string>(specs[5].default_value), "dark");
  EXPECT_EQ(specs[5].choices, (std::vector<std::string>{"light", "dark"}));
  EXPECT_EQ(std::get<StringMap>(specs[7].default_value).at("a"), "1");
  for (const auto& spec : specs) EXPECT_EQ(check_param_value(spec, spec.default_value), "") << spec.name;
}

TEST(Params, BindingReadsAValidatedSetBackIntoTheStruct) {
  const std::vector<ParamSpec> specs = param_specs(describe);
  YAML::Node node = YAML::Load("{leaf_m: 0.02, k: 3, budget: 99, fast: false, name: y, shade: light, box_m: [4]}");
  const BoundConfig c = read_config(describe, read_params(specs, ConfigMap(node, "x.yaml", "params")));
  EXPECT_EQ(c.leaf_m, 0.02);
  EXPECT_EQ(c.k, 3);
  EXPECT_EQ(c.budget, 99);
  EXPECT_FALSE(c.fast);
  EXPECT_EQ(c.name, "y");
  EXPECT_EQ(c.shade, Shade::light);
  EXPECT_EQ(c.box_m, std::vector<double>{4});
  EXPECT_EQ(c.extra.at("a"), "1");  // the default, not given
  EXPECT_EQ(c.unbound, 42.0);
  EXPECT_THROW(read_params(specs, ConfigMap(YAML::Load("{shade: grey}"), "x.yaml", "params")), ConfigError);
}

}  // namespace
}  // namespace graspbench
