// Speed-ups that must not change a single bit of a check: box-hull pairs proved apart not given
// to GJK (separated_pairs.hpp), and the SSE2 rigid-body rows (row_solver.hpp). Each whole check
// is run with the speed-up on and off: the outcome, slip, every diagnostic and the trace file
// (every body's pose at every recorded step) must be identical.
#include "bullet_checker.hpp"
#include "test_support.hpp"

#include <graspbench/gripper.hpp>
#include <graspbench/mesh.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include <unistd.h>

namespace graspbench::bullet_check {
namespace {

namespace fs = std::filesystem;
namespace t = testing;

std::string file_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// `without`: the speed-up turned off. Diagnostics whose key starts with `own_prefix` count the
/// speed-up's own work and are not compared.
void expect_same_check(const Scene& scene, const Grasp& grasp, const GripperModel& gripper,
                       const std::function<void(CheckConfig&)>& without_speed_up, const std::string& own_prefix,
                       const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("same_check_" + tag + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  CheckConfig off;
  without_speed_up(off);
  const CheckResult on_result = t::check(scene, grasp, gripper, CheckConfig{}, 1, dir / "on.json");
  const CheckResult off_result = t::check(scene, grasp, gripper, off, 1, dir / "off.json");
  ASSERT_EQ(on_result.status, Status::ok) << on_result.message;
  EXPECT_EQ(on_result.outcome, off_result.outcome);
  EXPECT_EQ(on_result.slip_m, off_result.slip_m);
  EXPECT_EQ(on_result.contact_count, off_result.contact_count);
  for (const auto& [key, value] : off_result.diagnostics.values) {
    if (!own_prefix.empty() && key.rfind(own_prefix, 0) == 0) continue;
    EXPECT_EQ(on_result.diagnostics.values.at(key), value) << key;
  }
  const std::string on_trace = file_text(dir / "on.json");
  EXPECT_GT(on_trace.size(), 1000u);
  EXPECT_TRUE(on_trace == file_text(dir / "off.json")) << "traces differ";
  fs::remove_all(dir);
}

GripperModel shipped_gripper(const std::string& name) {
  return load_gripper(std::string(GRASPBENCH_SOURCE_DIR "/configs/grippers/") + name + ".yaml");
}

Scene shipped_mug_scene() {
  return t::table_scene(load_object(GRASPBENCH_SOURCE_DIR "/objects/mug/object.yaml"), Eigen::Isometry3d::Identity());
}

/// The Franka Hand pinching the mug's wall top-down (80 mm, narrower than the 82 mm body).
Grasp franka_wall_pinch() {
  Grasp grasp = t::top_down_grasp({0, 0.039, 0.07});
  grasp.opening_width_m = 0.03;
  return grasp;
}

void no_pair_skip(CheckConfig& c) { c.skip_separated_pairs = false; }
void scalar_rows(CheckConfig& c) { c.sse2_rows = false; }

TEST(SameCheck, SeparatedPairSkipLeavesAnUnderactuatedWrapTheSame) {
  expect_same_check(shipped_mug_scene(), t::side_grasp({0, 0, 0.05}), shipped_gripper("robotiq_2f85"), no_pair_skip,
                    "separated_pairs_", "pairs_2f85");
}

TEST(SameCheck, SeparatedPairSkipLeavesAParallelJawPinchTheSame) {
  expect_same_check(shipped_mug_scene(), franka_wall_pinch(), shipped_gripper("franka_hand_like"), no_pair_skip,
                    "separated_pairs_", "pairs_franka");
}

TEST(SameCheck, SeparatedPairSkipSkipsPairs) {
  const CheckResult r = t::check(shipped_mug_scene(), t::side_grasp({0, 0, 0.05}), shipped_gripper("robotiq_2f85"));
  CheckConfig off;
  no_pair_skip(off);
  const CheckResult r_off =
      t::check(shipped_mug_scene(), t::side_grasp({0, 0, 0.05}), shipped_gripper("robotiq_2f85"), off);
  EXPECT_GT(r.diagnostics.values.at("separated_pairs_skipped"), 0);
  EXPECT_EQ(r_off.diagnostics.values.at("separated_pairs_skipped"), 0);
}

TEST(SameCheck, Sse2RowsLeaveAnUnderactuatedWrapTheSame) {
  expect_same_check(shipped_mug_scene(), t::side_grasp({0, 0, 0.05}), shipped_gripper("robotiq_2f85"), scalar_rows,
                    "", "rows_2f85");
}

TEST(SameCheck, Sse2RowsLeaveATendonHandTheSame) {
  expect_same_check(shipped_mug_scene(), t::side_grasp({0, 0, 0.08}), shipped_gripper("robotiq_3f"), scalar_rows, "",
                    "rows_3f");
}

TEST(SameCheck, Sse2RowsLeaveAParallelJawPinchTheSame) {
  expect_same_check(shipped_mug_scene(), franka_wall_pinch(), shipped_gripper("franka_hand_like"), scalar_rows, "",
                    "rows_franka");
}

}  // namespace
}  // namespace graspbench::bullet_check
