// Writes the calibration case sets configs/calibration/<gripper>.yaml from physics and
// geometry alone (docs/physics_check.md, "Calibration"):
//
//   graspbench_make_calibration <source dir>     (rewrites configs/calibration/*_cases.yaml)
//
// Each case is a grasp on a shipped object resting upright on the table. Its class and expected
// outcome follow from a quasi-static argument computed here from the gripper file (force,
// opening, finger and palm boxes) and the object file (mass, friction, size, centre of mass):
// - geometry: clearances of pads, fingers and palm to the object and the table;
// - force: the fingers' friction capacity (combined mu = object mu x finger mu, finger mu = 1)
//   against gravity plus the worst tug of the protocol (one weight along ACRONYM's directions);
// - torsion: the contact patch's torsional friction about the closing axis against the tugs'
//   moment about the patch (a flat patch: 2/3 mu N r_eq; a line of length L: mu N L / 4).
// A grasp is a clear hold when every clearance is >= 10 mm (twice the pose noise; to the table,
// and an under-actuated hand's fingertips to the object, two deviations of the noise at the point
// concerned, noise_clearance_m), the force margin >= 3 and the
// torsion margin >= 2; a clear failure when the geometry forbids the grasp (too wide, through
// the table or the object, nothing between the fingers); borderline otherwise. Nothing here
// depends on what a simulator reports.
#include <graspbench/gripper.hpp>
#include <graspbench/mesh.hpp>
#include <graspbench/scene.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using graspbench::GripperModel;
using graspbench::GripperType;
using V3 = Eigen::Vector3d;

namespace {

constexpr double kG = 9.81;
// Clearance of a clear case [m]: twice the suite's pose noise (sigma 5 mm), so a clear hold
// stays clear under the noise trials in most draws.
constexpr double kClear = 0.010 - 1e-9;
// The suite's pose noise (configs/calibration/suite.yaml): offset per axis [m], rotation per
// grasp axis [rad].
constexpr double kNoiseSigmaM = 0.005;
constexpr double kNoiseSigmaRad = 0.05;

/// Clearance of a clear case for a gripper point `lever_m` from the grasp centre [m]: the
/// noise's rotation moves that point by about sigma_rad x lever on top of the offset, so the
/// clearance is two standard deviations of both together (one-sided: the point stays clear in
/// 97.7 % of draws), never below kClear. A 155 mm hand's open fingertips (77.5 mm out) need
/// 12.4 mm; a fingertip 45 mm ahead of the centre, 11.0 mm.
double noise_clearance_m(double lever_m) {
  return std::max(kClear, 2.0 * std::hypot(kNoiseSigmaM, kNoiseSigmaRad * lever_m));
}
constexpr double kForceMargin = 3.0;   // friction capacity / load of a clear hold [-]
constexpr double kTorsionMargin = 2.0; // torsional capacity / tug moment of a clear hold [-]

/// An upright object: a box (sx x sy) or a round body (radius) of height h, footprint centre at
/// the object origin on the table.
struct Obj {
  std::string name, file;
  bool round = false;
  double sx = 0, sy = 0, r = 0, h = 0;
  double mass = 0, mu = 0;
  V3 com = V3::Zero();
  double max_grasp_z = 1e9;  ///< above this the shape is not the modelled prism (a neck, a cap)
  double extent_across(bool closing_along_x) const { return round ? 2 * r : (closing_along_x ? sx : sy); }
  double half_depth(bool closing_along_x) const { return round ? r : 0.5 * (closing_along_x ? sy : sx); }
};

Obj load(const fs::path& root, const std::string& name, bool round, double max_grasp_z = 1e9) {
  const fs::path file = root / "objects" / name / "object.yaml";
  const graspbench::ObjectModel m = graspbench::load_object(file);
  V3 lo = m.mesh_object.vertices_m.front(), hi = lo;
  for (const auto& v : m.mesh_object.vertices_m) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  Obj o;
  o.name = name;
  o.file = "../../objects/" + name + "/object.yaml";
  o.round = round;
  o.sx = hi.x() - lo.x();
  o.sy = hi.y() - lo.y();
  o.r = 0.5 * std::min(o.sx, o.sy);
  o.h = hi.z();
  o.mass = m.mass_kg;
  o.mu = m.friction;
  o.com = graspbench::centre_of_mass(m.mesh_object);
  o.max_grasp_z = max_grasp_z;
  return o;
}

/// One generated case.
struct Case {
  std::string id, object, cls, expect, why;
  double yaw = 0;
  V3 centre, approach, closing;
};

std::string num(double v, int prec = 1) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", prec, v);
  return b;
}
std::string mm(double v) { return num(1e3 * v, 1) + " mm"; }

/// Worst moment about the closing axis (through the patch centre) of gravity plus each
/// protocol tug, one weight along ACRONYM's directions in the grasp frame [N m].
double worst_tug_moment(const Eigen::Matrix3d& R_world_grasp, const V3& com_world, const V3& patch_world, double m) {
  const V3 dirs[] = {V3(0, 0, 1), V3(0, 2, 1), V3(0, -2, 1), V3(2, 0, 1), V3(-2, 0, 1)};
  const V3 g(0, 0, -kG * m), y = R_world_grasp.col(1);
  double worst = std::abs((com_world - patch_world).cross(g).dot(y));
  for (const auto& d : dirs) {
    const V3 f = g + kG * m * (R_world_grasp * d.normalized());
    worst = std::max(worst, std::abs((com_world - patch_world).cross(f).dot(y)));
  }
  return worst;
}

Eigen::Matrix3d frame(const V3& approach, const V3& closing) {
  Eigen::Matrix3d R;
  R.col(2) = approach.normalized();
  R.col(1) = closing.normalized();
  R.col(0) = R.col(1).cross(R.col(2));
  return R;
}

/// Class, expectation and argument of a centred grasp (top-down or horizontal).
struct Verdict {
  std::string cls, expect;
  std::ostringstream why;
};

/// The verdict from geometry problems (any -> failure or borderline) and margins.
void settle(Verdict& v, const std::string& fail_outcome, bool geometric_fail, bool marginal, double mf, double mt) {
  if (geometric_fail) {
    v.cls = "fail";
    v.expect = fail_outcome;
  } else if (marginal || mf < kForceMargin || mt < kTorsionMargin) {
    v.cls = "borderline";
    v.expect = mf < 1.0 ? "dropped" : "success";
  } else {
    v.cls = "hold";
    v.expect = "success";
  }
}

class Generator {
 public:
  Generator(GripperModel g, std::string prefix) : g_(std::move(g)), p_(std::move(prefix)) {}

  const std::vector<Case>& cases() const { return cases_; }

  /// Top-down grasp on the object's axis, grasp centre `depth` below the top, closing along
  /// the object's x (or y) axis, object turned by `yaw` about world z.
  void top(const Obj& o, double depth, bool along_x, double yaw) {
    Case c = base(o, yaw);
    const V3 ax = rot(yaw, along_x ? V3::UnitX() : V3::UnitY());
    c.approach = V3(0, 0, -1);
    c.closing = ax;
    c.centre = V3(0.5, 0, o.h - depth);
    c.id = p_ + "_" + o.name + "_top_" + (along_x ? "x" : "y") + "_d" + num(1e3 * depth, 0) + "_yaw" + num(yaw, 1);
    Verdict v;
    if (g_.type == GripperType::parallel_jaw) {
      parallel_top(o, depth, along_x, c, v);
    } else {
      underactuated_top(o, depth, along_x, c, v);
    }
    finish(c, v);
  }

  /// Horizontal grasp at height `z` on the object's axis, approaching at azimuth `az` in the
  /// object's frame (closing perpendicular, horizontal); object turned by `yaw`.
  void side(const Obj& o, double z, double az, double yaw) {
    Case c = base(o, yaw);
    c.approach = rot(yaw + az, V3::UnitX());
    c.closing = rot(yaw + az, V3::UnitY());
    c.centre = V3(0.5, 0, z);
    c.id = p_ + "_" + o.name + "_side_z" + num(1e3 * z, 0) + "_az" + num(az, 2) + "_yaw" + num(yaw, 1);
    const bool along_x = std::abs(std::sin(az)) > 0.7;  // closing along the object's x
    Verdict v;
    if (g_.type == GripperType::parallel_jaw) {
      parallel_side(o, z, along_x, c, v);
    } else {
      underactuated_side(o, z, along_x, c, v);
    }
    finish(c, v);
  }

  /// Clear failures: nothing between the fingers (beside, above) or the fingers through the
  /// table.
  void beside(const Obj& o, double yaw) {
    Case c = base(o, yaw);
    c.approach = V3(0, 0, -1);
    c.closing = V3(0, 1, 0);
    const double lateral = 0.5 * o.sx + 0.5 * opening() + 0.1;
    c.centre = V3(0.5 + lateral, 0, tip_reach_down() + 0.03);
    c.id = p_ + "_" + o.name + "_beside_yaw" + num(yaw, 1);
    c.cls = "fail";
    c.expect = "no_contact";
    c.why = "top-down " + mm(lateral) + " beside the object's axis, fingers " + mm(0.03) +
            " above the table: the object lies wholly outside the fingers' reach, so they close on nothing";
    cases_.push_back(c);
  }
  void above(const Obj& o, double yaw) {
    Case c = base(o, yaw);
    c.approach = V3(0, 0, -1);
    c.closing = V3(0, 1, 0);
    c.centre = V3(0.5, 0, o.h + tip_reach_down() + 0.02);
    c.id = p_ + "_" + o.name + "_above_yaw" + num(yaw, 1);
    c.cls = "fail";
    c.expect = "no_contact";
    c.why = "top-down with the fingers' lowest reach 20 mm above the object's top (" + mm(o.h) +
            "): no part of the object is between the fingers";
    cases_.push_back(c);
  }
  void through_table(const Obj& o, double yaw, double below) {
    Case c = base(o, yaw);
    c.approach = V3(0, 0, -1);
    c.closing = V3(0, 1, 0);
    c.centre = V3(0.5, 0.25, tip_reach_down() - below);
    c.id = p_ + "_" + o.name + "_table_" + num(1e3 * below, 0) + "mm";
    c.cls = "fail";
    c.expect = "approach_collision";
    c.why = "top-down 0.25 m beside the object with the fingers' lowest point " + mm(below) +
            " below the table top: the fingers meet the table before reaching the grasp";
    cases_.push_back(c);
  }

 private:
  static V3 rot(double yaw, const V3& v) { return Eigen::AngleAxisd(yaw, V3::UnitZ()) * v; }

  Case base(const Obj& o, double yaw) const {
    Case c;
    c.object = o.name;
    c.yaw = yaw;
    return c;
  }
  double opening() const { return g_.max_opening_m; }  // both types: the open hand's span
  /// How far below the grasp centre the fingers reach (open), along the approach [m].
  double tip_reach_down() const {
    return g_.type == GripperType::parallel_jaw ? g_.finger_depth_m - g_.palm_offset_m
                                                : g_.proximal_length_m + g_.distal_length_m - g_.palm_offset_m;
  }
  double pad_width() const { return g_.width_m > 0 ? g_.width_m : 0.02; }

  void finish(Case& c, Verdict& v) {
    c.cls = v.cls;
    c.expect = v.expect;
    c.why = v.why.str();
    cases_.push_back(c);
  }

  /// World positions for the torsion argument: the object's centre of mass (object upright,
  /// turned by yaw, at (0.5, 0, 0)).
  static V3 com_world(const Obj& o, double yaw) { return V3(0.5, 0, 0) + rot(yaw, o.com); }

  void force_text(Verdict& v, double capacity, double load, double mf) {
    v.why << "; force: capacity " << num(capacity) << " N (mu " << "x grip) vs <= " << num(load)
          << " N (weight + one-weight tug) = " << num(mf) << "x";
  }
  void torsion_text(Verdict& v, double cap, double demand, double mt) {
    v.why << "; torsion about the closing axis: " << num(cap, 3) << " N m vs tug moment " << num(demand, 3)
          << " N m = " << (demand > 1e-9 ? num(mt) + "x" : std::string("no moment (tugs through the contact line)"));
  }

  void parallel_top(const Obj& o, double depth, bool along_x, Case& c, Verdict& v) {
    const double F = g_.max_grip_force_n, mu = o.mu, W = g_.max_opening_m;
    const double across = o.extent_across(along_x);
    const double side_clear = 0.5 * (W - across);
    const double palm_face = c.centre.z() + g_.palm_offset_m;  // world z of the palm face
    const double tip = palm_face - g_.finger_depth_m;
    const double lo = std::max(0.0, tip), hi = std::min(o.h, palm_face);
    const double overlap = hi - lo;
    v.why << "top-down pinch " << mm(depth) << " below the top, closing across " << mm(across) << " at "
          << mm(W) << " opening (" << mm(side_clear) << " a side); palm face " << mm(palm_face - o.h)
          << " above the top, pad tips " << mm(tip) << " above the table, pads overlap the object " << mm(overlap);
    if (tip > o.max_grasp_z - kClear) {
      // Above max_grasp_z the object is narrower than its body (a neck, a lid): not modelled.
      v.why << " => the pads stay on the neck above " << mm(o.max_grasp_z) << ", whose shape is not modelled here";
      settle(v, "", false, true, 1e9, 1e9);
      return;
    }
    if (across > W + 0.001) {
      v.why << " => too wide: the pads land on the top";
      settle(v, "approach_collision", true, false, 0, 0);
      return;
    }
    if (palm_face < o.h - 0.001) {
      v.why << " => the palm meets the top before the grasp";
      settle(v, "approach_collision", true, false, 0, 0);
      return;
    }
    if (tip < -0.001) {
      v.why << " => the pads meet the table";
      settle(v, "approach_collision", true, false, 0, 0);
      return;
    }
    if (overlap < -0.002) {
      v.why << " => pads above the object";
      settle(v, "no_contact", true, false, 0, 0);
      return;
    }
    const double load = 2 * o.mass * kG, capacity = 2 * mu * F, mf = capacity / load;
    force_text(v, capacity, load, mf);
    const Eigen::Matrix3d R = frame(c.approach, c.closing);
    const V3 patch(0.5, 0, 0.5 * (lo + hi));
    double cap = 0;
    if (o.name == "sphere") {
      const double eq = o.com.z();
      const bool spans = eq > lo + kClear && eq < hi - kClear;
      cap = 0;
      const double demand = spans ? 0.0 : 1.0;
      v.why << (spans ? "; the pads span the equator: point contacts on the line through the centre, so the tugs "
                        "exert no moment about it"
                      : "; the pads do not span the equator: they squeeze the sphere out");
      settle(v, "dropped", false,
             !spans || side_clear < kClear || palm_face - o.h < kClear || tip < noise_clearance_m(0.5 * W), mf,
             demand == 0 ? 1e9 : 0);
      return;
    }
    const double demand = worst_tug_moment(R, com_world(o, c.yaw), patch, o.mass);
    if (o.round) {
      cap = 2 * mu * F * overlap / 4;  // two line contacts of length `overlap`
      v.why << "; two line contacts " << mm(overlap) << " long";
    } else {
      const double a = std::min(pad_width(), o.extent_across(!along_x)), r_eq = std::sqrt(a * overlap / M_PI);
      cap = 2 * (2.0 / 3.0) * mu * F * r_eq;  // two flat patches, equivalent disc radius r_eq
      v.why << "; two flat patches " << mm(a) << " x " << mm(overlap) << " (r_eq " << mm(r_eq) << ")";
    }
    const double mt = demand > 1e-9 ? cap / demand : 1e9;
    torsion_text(v, cap, demand, mt);
    const bool marginal = side_clear < kClear || palm_face - o.h < kClear || tip < noise_clearance_m(0.5 * W) || overlap < 0.008 ||
                          c.centre.z() > o.max_grasp_z;
    settle(v, "", false, marginal, mf, mt);
  }

  void parallel_side(const Obj& o, double z, bool along_x, Case& c, Verdict& v) {
    const double F = g_.max_grip_force_n, mu = o.mu, W = g_.max_opening_m;
    const double across = o.extent_across(along_x), half_depth = o.half_depth(along_x);
    const double side_clear = 0.5 * (W - across);
    const double palm_clear = g_.palm_offset_m - half_depth;      // palm face behind the object
    const double palm_low = z - 0.5 * g_.palm_size_m.x();         // palm's lowest point (x_G vertical)
    const double pad_low = z - 0.5 * pad_width();
    const double reach = g_.finger_depth_m - g_.palm_offset_m;    // pads beyond the axis
    v.why << "horizontal pinch at " << mm(z) << " on the axis, closing across " << mm(across) << " at " << mm(W)
          << " opening (" << mm(side_clear) << " a side); palm face " << mm(palm_clear)
          << " behind the object, palm bottom " << mm(palm_low) << " and pads' bottom " << mm(pad_low)
          << " above the table";
    if (palm_low < -0.001 || pad_low < -0.001) {
      v.why << " => the gripper is in the table";
      settle(v, "approach_collision", true, false, 0, 0);
      return;
    }
    if (across > W + 0.001 || palm_clear < -0.001) {
      v.why << (across > W + 0.001 ? " => too wide: the pads meet the object" : " => the palm meets the object");
      settle(v, "approach_collision", true, false, 0, 0);
      return;
    }
    const double lo = std::max(0.0, pad_low), hi = std::min(o.h, z + 0.5 * pad_width());
    const double load = 2 * o.mass * kG, capacity = 2 * mu * F, mf = capacity / load;
    force_text(v, capacity, load, mf);
    const Eigen::Matrix3d R = frame(c.approach, c.closing);
    double cap = 0, s_patch = 0;
    if (o.round) {
      cap = 2 * mu * F * (hi - lo) / 4;  // vertical line contacts of length hi - lo
      v.why << "; two vertical line contacts " << mm(hi - lo) << " long";
    } else {
      const double a0 = std::max(-half_depth, -g_.palm_offset_m), a1 = std::min(half_depth, reach);
      s_patch = 0.5 * (a0 + a1);
      const double r_eq = std::sqrt((hi - lo) * (a1 - a0) / M_PI);
      cap = 2 * (2.0 / 3.0) * mu * F * r_eq;
      v.why << "; two flat patches " << mm(hi - lo) << " x " << mm(a1 - a0) << " (r_eq " << mm(r_eq) << ")";
    }
    const V3 patch = V3(0.5, 0, 0.5 * (lo + hi)) + s_patch * c.approach.normalized();
    const double demand = worst_tug_moment(R, com_world(o, c.yaw), patch, o.mass);
    const double mt = demand > 1e-9 ? cap / demand : 1e9;
    torsion_text(v, cap, demand, mt);
    const bool marginal = side_clear < kClear || palm_clear < kClear ||
                          palm_low < noise_clearance_m(0.5 * g_.palm_size_m.x()) ||
                          pad_low < noise_clearance_m(std::hypot(0.5 * pad_width(), reach)) || reach < 0.5 * kClear || hi - lo < 0.008 || z > o.max_grasp_z;
    settle(v, "", false, marginal, mf, mt);
  }

  /// C-shape geometry shared by the under-actuated cases.
  double reach_beyond_centre() const { return g_.proximal_length_m + g_.distal_length_m - g_.palm_offset_m; }

  void underactuated_side(const Obj& o, double z, bool along_x, Case& c, Verdict& v) {
    const double F = g_.max_grip_force_n, mu = o.mu, r1 = 0.5 * g_.max_opening_m;
    const double across = o.extent_across(along_x), half_depth = o.half_depth(along_x);
    const double side_clear = r1 - 0.5 * across;
    const double palm_clear = g_.palm_offset_m - half_depth;
    const double palm_low = z - 0.5 * g_.palm_size_m.x(), finger_low = z - 0.5 * g_.width_m;
    const double reach = reach_beyond_centre();
    v.why << "horizontal wrap at " << mm(z) << " on the axis, " << mm(across) << " across in the " << mm(2 * r1)
          << " opening (" << mm(side_clear) << " a side); palm face " << mm(palm_clear)
          << " behind the object, open fingertips " << mm(reach) << " beyond the axis (object half-depth "
          << mm(half_depth) << "), palm bottom " << mm(palm_low) << ", finger bottom " << mm(finger_low)
          << " above the table";
    if (palm_low < -0.001 || finger_low < -0.001) {
      v.why << " => the gripper is in the table";
      settle(v, "approach_collision", true, false, 0, 0);
      return;
    }
    if (across > 2 * r1 + 0.002 || palm_clear < -0.001) {
      v.why << (palm_clear < -0.001 ? " => the palm meets the object" : " => too wide: the fingers meet the object");
      settle(v, "approach_collision", true, false, 0, 0);
      return;
    }
    // Caged in the closing plane once the distal phalanges close behind the axis; along the
    // finger width only friction holds: at least the tip force F per finger.
    const double load = 2 * o.mass * kG, capacity = 2 * mu * F, mf = capacity / load;
    v.why << "; the distal phalanges close behind the axis, caging the object in the closing plane";
    force_text(v, capacity, load, mf);
    const double lo = std::max(0.0, finger_low), hi = std::min(o.h, z + 0.5 * g_.width_m);
    const double cap = 4 * mu * F * (hi - lo) / 4;  // >= 2 contact lines a finger across the finger width
    const Eigen::Matrix3d R = frame(c.approach, c.closing);
    const double demand = worst_tug_moment(R, com_world(o, c.yaw), V3(0.5, 0, 0.5 * (lo + hi)), o.mass);
    const double mt = demand > 1e-9 ? cap / demand : 1e9;
    torsion_text(v, cap, demand, mt);
    const bool marginal = side_clear < noise_clearance_m(reach_beyond_centre()) || palm_clear < kClear ||
                          palm_low < noise_clearance_m(0.5 * g_.palm_size_m.x()) ||
                          finger_low < noise_clearance_m(std::hypot(0.5 * g_.width_m, reach)) ||
                          reach < 0.5 * half_depth + kClear || hi - lo < 0.008 || z > o.max_grasp_z;
    settle(v, "", false, marginal, mf, mt);
  }

  void underactuated_top(const Obj& o, double depth, bool along_x, Case& c, Verdict& v) {
    const double F = g_.max_grip_force_n, mu = o.mu, r1 = 0.5 * g_.max_opening_m;
    const double across = o.extent_across(along_x);
    const double side_clear = r1 - 0.5 * across;
    const double palm_face = c.centre.z() + g_.palm_offset_m;
    const double tip = c.centre.z() - reach_beyond_centre();  // open fingertips' height
    const double overlap = std::min(o.h, palm_face) - std::max(0.0, tip);
    v.why << "top-down fingertip grasp, C centre " << mm(depth) << " below the top, " << mm(across) << " across in the "
          << mm(2 * r1) << " opening (" << mm(side_clear) << " a side); palm face " << mm(palm_face - o.h)
          << " above the top, open fingertips " << mm(tip) << " above the table";
    if (tip > o.max_grasp_z - kClear) {
      v.why << " => the fingers stay on the neck above " << mm(o.max_grasp_z) << ", whose shape is not modelled here";
      settle(v, "", false, true, 1e9, 1e9);
      return;
    }
    if (across > 2 * r1 + 0.002) {
      v.why << " => too wide: the fingers land on the top";
      settle(v, "approach_collision", true, false, 0, 0);
      return;
    }
    if (palm_face < o.h - 0.001 || tip < -0.001) {
      v.why << (tip < -0.001 ? " => the fingertips meet the table" : " => the palm meets the top");
      settle(v, "approach_collision", true, false, 0, 0);
      return;
    }
    // The fingers close onto the object's sides below its top: two fingertip contacts of at
    // least the tip force F, each a line across the finger width.
    const double load = 2 * o.mass * kG, capacity = 2 * mu * F, mf = capacity / load;
    force_text(v, capacity, load, mf);
    const double line = o.round ? 0.0 : std::min(g_.width_m, o.extent_across(!along_x));
    // Contact near the open fingertips' height on the sides (the fingers tilt inward by
    // asin((r1 - half width) / finger length) before touching).
    const double L = g_.proximal_length_m + g_.distal_length_m;
    const double tilt = std::asin(std::min(1.0, std::max(0.0, side_clear) / L));
    const double contact_z = palm_face - L * std::cos(tilt);
    const double cap = 2 * mu * F * line / 4;
    const Eigen::Matrix3d R = frame(c.approach, c.closing);
    const double demand = worst_tug_moment(R, com_world(o, c.yaw), V3(0.5, 0, contact_z), o.mass);
    const double mt = demand > 1e-9 ? cap / demand : (line > 0 ? 1e9 : 0);
    v.why << "; fingertips meet the sides at " << mm(contact_z) << " height, " << mm(o.h - contact_z)
          << " below the top (finger tilt " << num(tilt, 2) << " rad)";
    if (o.round) v.why << "; point contacts on a round body: no torsional margin from geometry";
    torsion_text(v, cap, demand, mt);
    const bool marginal = side_clear < noise_clearance_m(reach_beyond_centre()) || palm_face - o.h < kClear || tip < noise_clearance_m(r1) || overlap < 0.015 ||
                          o.h - contact_z < 0.015 || c.centre.z() > o.max_grasp_z;
    settle(v, "", false, marginal, mf, mt);
  }

  GripperModel g_;
  std::string p_;
  std::vector<Case> cases_;
};

void write(const fs::path& file, const std::string& gripper_file, const std::vector<Obj>& objects,
           const std::vector<Case>& cases) {
  std::ofstream out(file);
  out << "# Generated by tests/calibration/make_cases.cpp from the gripper and object files (rerun it after\n"
         "# changing either; see docs/physics_check.md, \"Calibration\"). Each case: the object upright at\n"
         "# (0.5, 0, 0) turned by its yaw, a world-frame grasp (centre, approach = +z_G, closing = +y_G), its\n"
         "# class (hold, fail, borderline), the outcomes that agree and the quasi-static argument.\n";
  out << "gripper: " << gripper_file << "\nobjects:\n";
  for (const auto& o : objects) out << "  " << o.name << ": " << o.file << "\n";
  out << "cases:\n";
  auto v3 = [](const V3& v) {
    return "[" + num(v.x(), 5) + ", " + num(v.y(), 5) + ", " + num(v.z(), 5) + "]";
  };
  for (const auto& c : cases) {
    out << "  - id: " << c.id << "\n    object: " << c.object << "\n    object_pose: {xyz: [0.5, 0.0, 0.0], rpy: [0.0, 0.0, "
        << num(c.yaw, 4) << "]}\n    grasp: {centre_m: " << v3(c.centre) << ", approach: " << v3(c.approach)
        << ", closing: " << v3(c.closing) << "}\n    class: " << c.cls << "\n    expect: [" << c.expect
        << "]\n    why: \"" << c.why << "\"\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: graspbench_make_calibration <source dir>\n";
    return 2;
  }
  const fs::path root = argv[1];
  std::vector<Obj> objects = {load(root, "box", false),         load(root, "cylinder", true),
                              load(root, "can", true),          load(root, "sphere", true),
                              load(root, "bottle", true, 0.15), load(root, "chips_can", true),
                              load(root, "coffee_jar", true, 0.12), load(root, "tape_roll", true)};
  auto obj = [&](const std::string& n) -> const Obj& {
    for (const auto& o : objects)
      if (o.name == n) return o;
    throw std::runtime_error(n);
  };
  struct Set {
    const char* gripper;
    const char* prefix;
  };
  const Set sets[] = {{"franka_hand_like", "fr"}, {"robotiq_2f85", "2f"}, {"robotiq_3f", "3f"}, {"lacquey_fetch", "lq"}};
  for (const auto& s : sets) {
    const GripperModel g = graspbench::load_gripper(root / "configs/grippers" / (std::string(s.gripper) + ".yaml"));
    Generator gen(g, s.prefix);
    const double yaws[] = {0.0, 0.6};
    // Top-down at several depths below the top, both closing axes of the box.
    for (double yaw : yaws) {
      for (double d : {0.012, 0.02, 0.025, 0.03, 0.035, 0.04}) {
        gen.top(obj("box"), d, true, yaw);
        gen.top(obj("box"), d, false, yaw);
        gen.top(obj("cylinder"), d, true, yaw);
        gen.top(obj("can"), d, true, yaw);
      }
      for (double d : {0.025, 0.04}) {
        gen.top(obj("sphere"), d, true, yaw);
        gen.top(obj("chips_can"), d, true, yaw);
        gen.top(obj("coffee_jar"), d, true, yaw);
        gen.top(obj("tape_roll"), d, true, yaw);
      }
    }
    // Horizontal grasps at several heights, two approach azimuths.
    for (double az : {0.0, M_PI / 2}) {
      for (double z : {0.035, 0.05, 0.06, 0.07, 0.085}) {
        gen.side(obj("box"), z, az, 0.0);
        gen.side(obj("cylinder"), z, az, 0.3);
        gen.side(obj("can"), z, az, 0.3);
      }
      for (double z : {0.06, 0.1}) gen.side(obj("bottle"), z, az, 0.0);
      for (double z : {0.06, 0.12}) gen.side(obj("chips_can"), z, az, 0.0);
      gen.side(obj("sphere"), 0.035, az, 0.0);
      gen.side(obj("coffee_jar"), 0.07, az, 0.0);
    }
    // Clear failures by geometry alone.
    for (const char* n : {"box", "cylinder", "can", "sphere"}) {
      gen.beside(obj(n), 0.0);
      gen.above(obj(n), 0.0);
    }
    gen.through_table(obj("box"), 0.0, 0.01);
    gen.through_table(obj("can"), 0.0, 0.02);
    const fs::path out = root / "configs/calibration" / (std::string(s.gripper) + "_cases.yaml");
    write(out, "../grippers/" + std::string(s.gripper) + ".yaml", objects, gen.cases());
    int hold = 0, fail = 0, border = 0;
    for (const auto& c : gen.cases()) (c.cls == "hold" ? hold : c.cls == "fail" ? fail : border)++;
    std::cout << out.string() << ": " << gen.cases().size() << " cases, " << hold << " holds, " << fail << " failures, "
              << border << " borderline\n";
  }
  return 0;
}
