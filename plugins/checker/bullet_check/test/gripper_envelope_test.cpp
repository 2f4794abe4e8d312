// The shipped grippers' collision boxes, exactly as bullet_check simulates them, against each
// hand's documented envelope (docs/grippers.md, sources in each gripper file). Each test also
// renders the boxes and the envelope as an SVG (a side view y_G-z_G and a top view y_G-x_G) under
// build/tests/gripper_envelopes/ for a reader to look at.
#include "bullet_checker.hpp"

#include <graspbench/gripper.hpp>
#include <graspbench/gripper_geometry.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace graspbench::bullet_check {
namespace {

namespace fs = std::filesystem;

/// An axis-aligned envelope in the grasp frame G [m].
struct Envelope {
  Eigen::Vector3d lo, hi;
};

Eigen::AlignedBox3d bounds(const ColliderBox& b) {
  Eigen::AlignedBox3d out;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
    out.extend(b.T_base_box * corner.cwiseProduct(b.size_m));
  }
  return out;
}

/// Two views (looking along -x_G: y right, z down the page = approach; looking along +z_G:
/// y right, x up), boxes in blue, envelope dashed red.
void render(const std::string& name, const std::vector<ColliderBox>& boxes, const Envelope& env) {
  const fs::path dir = fs::path(GRASPBENCH_BINARY_DIR) / "tests/gripper_envelopes";
  fs::create_directories(dir);
  std::ofstream svg(dir / (name + ".svg"));
  const double s = 2000;  // px per m
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='1000' height='520'>\n";
  auto rect = [&](double ox, double u0, double v0, double u1, double v1, const char* style) {
    svg << "<rect x='" << ox + 250 + s * u0 << "' y='" << 260 + s * v0 << "' width='" << s * (u1 - u0) << "' height='"
        << s * (v1 - v0) << "' style='" << style << "'/>\n";
  };
  for (const auto& b : boxes) {
    const auto a = bounds(b);
    rect(0, a.min().y(), a.min().z(), a.max().y(), a.max().z(), "fill:#5b8def;fill-opacity:0.4;stroke:#124");
    rect(500, a.min().y(), -a.max().x(), a.max().y(), -a.min().x(), "fill:#5b8def;fill-opacity:0.4;stroke:#124");
  }
  rect(0, env.lo.y(), env.lo.z(), env.hi.y(), env.hi.z(), "fill:none;stroke:red;stroke-dasharray:4");
  rect(500, env.lo.y(), -env.hi.x(), env.hi.y(), -env.lo.x(), "fill:none;stroke:red;stroke-dasharray:4");
  svg << "<text x='10' y='20'>" << name << ": side view (y_G right, z_G = approach down), top view (y_G right, x_G up); "
      << "boxes as simulated, envelope dashed</text>\n</svg>\n";
}

std::vector<ColliderBox> boxes_of(const GripperModel& g) { return gripper_collision_boxes(CheckConfig{}, g, 0.0); }

void expect_inside(const std::vector<ColliderBox>& boxes, const Envelope& env, double tol) {
  for (const auto& b : boxes) {
    const auto a = bounds(b);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(a.min()[k], env.lo[k] - tol) << b.name << " axis " << k;
      EXPECT_LE(a.max()[k], env.hi[k] + tol) << b.name << " axis " << k;
    }
  }
}

GripperModel shipped(const std::string& name) {
  return load_gripper(fs::path(GRASPBENCH_SOURCE_DIR) / "configs/grippers" / (name + ".yaml"));
}

TEST(GripperEnvelope, SimulatedBoxesAreTheSharedGeometry) {
  // wrench_check closes the boxes of graspbench/gripper_geometry.hpp kinematically; bullet_check
  // must simulate the same ones, open (a Bullet box keeps its collision margin inside its extents).
  for (const char* name : {"franka_hand_like", "robotiq_2f85", "robotiq_3f", "lacquey_fetch"}) {
    const GripperModel g = shipped(name);
    for (double opening : {0.0, 0.03}) {
      const auto simulated = gripper_collision_boxes(CheckConfig{}, g, opening);
      const auto shared = open_gripper_boxes_G(g, opening);
      ASSERT_EQ(simulated.size(), shared.size()) << name;
      for (std::size_t i = 0; i < shared.size(); ++i) {
        EXPECT_EQ(simulated[i].name, shared[i].name) << name;
        EXPECT_LT((simulated[i].T_base_box.translation() - shared[i].centre_G).norm(), 1e-6) << name << " " << shared[i].name;
        EXPECT_LT(Eigen::AngleAxisd(simulated[i].T_base_box.linear()).angle(), 1e-6) << name << " " << shared[i].name;
        EXPECT_LT((simulated[i].size_m - shared[i].size_m).norm(), 1e-6) << name << " " << shared[i].name;
      }
    }
  }
}

TEST(GripperEnvelope, FrankaHandIsLongAlongTheClosingAxisWithPadsAtTheTcp) {
  const GripperModel g = shipped("franka_hand_like");
  const auto boxes = boxes_of(g);
  // franka_description: flange at z_G = -0.1034 (TCP), finger joints 58.4 mm from the flange,
  // fingertip 112.9 mm from it (+9.5 mm beyond the TCP); 80 mm opening; housing within the
  // collision capsules (radius 40 mm across, 180 mm + housing estimate 200 mm along y_G).
  const Envelope env{{-0.04, -0.1, -0.1034}, {0.04, 0.1, 0.0095}};
  render(g.name, boxes, env);
  expect_inside(boxes, env, 1e-6);
  ASSERT_EQ(boxes.size(), 3u);
  const auto palm = bounds(boxes[0]);
  EXPECT_GT(palm.sizes().y(), 3 * palm.sizes().x()) << "the housing is long along the closing axis";
  EXPECT_NEAR(palm.max().z(), -0.045, 1e-6) << "palm face 45 mm behind the TCP";
  for (int pad = 1; pad <= 2; ++pad) {
    const auto a = bounds(boxes[pad]);
    EXPECT_NEAR(a.max().z(), 0.0095, 1e-6) << "fingertip 9.5 mm beyond the TCP";
    EXPECT_NEAR(std::min(std::abs(a.min().y()), std::abs(a.max().y())), 0.04, 1e-6) << "inner face at half the opening";
    // The open pads lie inside the housing's length, so a side grasp's palm does not hang past them.
    EXPECT_LE(std::max(std::abs(a.min().y()), std::abs(a.max().y())), palm.max().y());
  }
}

/// Under-actuated hands: the open fingers are the C-shape's band r1 <= |y| <= r1 + t, they
/// reach `proximal + distal` from the palm face, the palm carries both hinges, and nothing is
/// wider than the C's width (the palm aside).
void expect_cshape_envelope(const std::string& name) {
  const GripperModel g = shipped(name);
  const auto boxes = boxes_of(g);
  const double reach = g.proximal_length_m + g.distal_length_m - g.palm_offset_m;
  const Envelope env{{-0.5 * g.palm_size_m.x(), -((0.5 * g.max_opening_m) + g.finger_thickness_m), -g.palm_offset_m - g.palm_size_m.z()},
                     {0.5 * g.palm_size_m.x(), (0.5 * g.max_opening_m) + g.finger_thickness_m, reach}};
  render(g.name, boxes, env);
  const auto palm = bounds(boxes[0]);
  EXPECT_GE(palm.max().y(), (0.5 * g.max_opening_m) + 0.5 * g.finger_thickness_m) << name << ": the palm carries the +y hinge";
  EXPECT_LE(palm.min().y(), -((0.5 * g.max_opening_m) + 0.5 * g.finger_thickness_m)) << name << ": the palm carries the -y hinge";
  double tip = -1;
  for (std::size_t i = 1; i < boxes.size(); ++i) {
    const auto a = bounds(boxes[i]);
    EXPECT_GE(std::min(std::abs(a.min().y()), std::abs(a.max().y())), (0.5 * g.max_opening_m) - 1e-6) << name << " " << boxes[i].name;
    EXPECT_LE(std::max(std::abs(a.min().y()), std::abs(a.max().y())), (0.5 * g.max_opening_m) + g.finger_thickness_m + 1e-6);
    EXPECT_LE(a.sizes().x(), g.width_m + 1e-6);
    tip = std::max(tip, a.max().z());
  }
  EXPECT_NEAR(tip, reach, 1e-6) << name << ": the open fingers reach proximal + distal from the palm face";
  expect_inside(std::vector<ColliderBox>(boxes.begin() + 1, boxes.end()), env, 1e-6);
}

TEST(GripperEnvelope, LacqueyFetchFingersFormTheCShape) { expect_cshape_envelope("lacquey_fetch"); }
TEST(GripperEnvelope, Robotiq2F85FingersFormTheCShape) { expect_cshape_envelope("robotiq_2f85"); }
TEST(GripperEnvelope, Robotiq3FFingersFormTheCShape) { expect_cshape_envelope("robotiq_3f"); }

}  // namespace
}  // namespace graspbench::bullet_check
