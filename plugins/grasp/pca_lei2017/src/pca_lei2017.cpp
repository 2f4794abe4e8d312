#include <pca_lei2017/pca_lei2017.hpp>

#include <graspbench/parallel_jaw.hpp>
#include <graspbench/synthesizer_plugin.hpp>

#include <cmath>

namespace pca_lei2017 {

using namespace graspbench;

void describe(ParamVisitor& v, Config& c) {
  v.real("clearance_m", c.clearance_m, "m", 0.0, 0.05, "Opening beyond the object's width on each side.");
  v.real("table_clearance_m", c.table_clearance_m, "m", 0.0, 0.05, "The open hand stays this far above the support.");
  v.real("bite_m", c.bite_m, "m", 0.0, 0.2, "Finger tips go this far past the object's nearest point (at most the pad length).");
  v.real("min_bite_m", c.min_bite_m, "m", 0.0, 0.1,
         "Smallest depth the finger tips must reach past the object's nearest point once the hand clears the table.");
  v.real("slide_step_m", c.slide_step_m, "m", 0.001, 0.1, "Spacing of the alternative grasps along the first principal axis.");
  v.real("max_approach_rise", c.max_approach_rise, "", -1.0, 1.0,
         "Largest approach·up accepted (cosine; 0 = horizontal at most, nothing from below the table).");
  v.boolean("try_first_axis_closing", c.try_first_axis_closing,
         "Also close along the first axis (approach still along the third) when the object fits that way.");
  v.integer("max_grasps", c.max_grasps, 1, 100, "Grasps returned at most.");
}

namespace {

struct Slice {
  double width_m = 0, mid_m = 0;
  int points = 0;
};

/// Points whose coordinate along `slide` is within `half_m` of `at`: their extent along `closing`.
Slice slice(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& slide, double at, double half_m,
            const Eigen::Vector3d& closing) {
  Slice s;
  double lo = 1e9, hi = -1e9;
  for (const auto& p : pts) {
    if (std::abs(slide.dot(p) - at) > half_m) continue;
    const double c = closing.dot(p);
    lo = std::min(lo, c);
    hi = std::max(hi, c);
    ++s.points;
  }
  s.width_m = hi - lo;
  s.mid_m = 0.5 * (lo + hi);
  return s;
}

/// The jaw on the line through `through` along `approach`, tips `bite_m` past the nearest point
/// `near_s`, then backed off along the approach until the lowest corner of the open hand (not only
/// the tips' centre line, which is all place_jaw bounds) is `table_clearance_m` above the support.
/// False when the backed-off tips no longer pass `near_s` by `min_bite_m`.
bool place_clear_of_table(const Eigen::Vector3d& through, const Eigen::Vector3d& approach, const Eigen::Vector3d& closing,
                          double near_s, double opening, const Support& support, const GripperModel& g, const Config& c,
                          Eigen::Isometry3d* T_camera_grasp) {
  Eigen::Vector3d centre = place_jaw(through, approach, near_s, c.bite_m, support, g, c.table_clearance_m);
  *T_camera_grasp = jaw_frame(centre, approach, closing);
  const double low = hand_lowest_height(*T_camera_grasp, opening, g, support);
  const double descent = approach.dot(support.up_camera);  // height change per metre along the approach
  if (low < c.table_clearance_m) {
    if (descent > -1e-6) return false;  // backing off would not raise the hand
    centre -= (c.table_clearance_m - low) / -descent * approach;
    *T_camera_grasp = jaw_frame(centre, approach, closing);
  }
  const double tip_s = approach.dot(centre) + (g.finger_depth_m - g.palm_offset_m);
  return tip_s - near_s >= c.min_bite_m;
}

}  // namespace

GraspResult synthesize(const Config& c, const GraspRequest& request, Rng& /*deterministic*/) {
  const StepClock clock;
  GraspResult r;
  std::vector<Eigen::Vector3d> pts;
  if (!accept_parallel_jaw_request("pca_lei2017", request, 10, &pts, &r)) return r;
  const GripperModel& g = *request.gripper;
  const Support support = support_of(request, pts);
  const PrincipalAxes pa = principal_axes(pts);
  // Approach along the third axis, from the sensor's side (the camera is at the origin).
  Eigen::Vector3d approach = pa.axes.col(2);
  if (approach.dot(pa.mean_m) < 0) approach = -approach;
  r.diagnostics.values["approach_rise"] = approach.dot(support.up_camera);
  r.diagnostics.add_time("pca", clock.elapsed_s());
  if (approach.dot(support.up_camera) > c.max_approach_rise) {
    r.status = Status::no_result;
    r.message = "pca_lei2017: the third principal axis approaches from below (approach·up = " +
                std::to_string(approach.dot(support.up_camera)) + " > max_approach_rise)";
    return r;
  }
  const double pad_half = 0.5 * (g.width_m > 0 ? g.width_m : 0.02);
  std::vector<Grasp> grasps;
  int rejected_width = 0, rejected_table = 0;
  for (int axis : {1, 0}) {
    if (axis == 0 && !c.try_first_axis_closing) break;
    const Eigen::Vector3d closing = pa.axes.col(axis), slide = pa.axes.col(1 - axis);
    const double centre_at = slide.dot(pa.mean_m);
    double lo = 1e9, hi = -1e9;
    for (const auto& p : pts) {
      lo = std::min(lo, slide.dot(p));
      hi = std::max(hi, slide.dot(p));
    }
    for (int k = 0; std::abs(double((k + 1) / 2) * c.slide_step_m) <= std::max(hi - centre_at, centre_at - lo); ++k) {
      const double offset = (k % 2 ? 1.0 : -1.0) * double((k + 1) / 2) * c.slide_step_m;
      // The whole pad width on the object: a slice over the object's end measures a corner, not a cross-section.
      if (centre_at + offset - pad_half < lo || centre_at + offset + pad_half > hi) continue;
      const Slice s = slice(pts, slide, centre_at + offset, pad_half, closing);
      if (s.points == 0) continue;
      if (s.width_m + 2 * c.clearance_m > g.max_opening_m) { ++rejected_width; continue; }
      const Eigen::Vector3d through = pa.mean_m + offset * slide + (s.mid_m - closing.dot(pa.mean_m)) * closing;
      const double opening = std::min(g.max_opening_m, s.width_m + 2 * c.clearance_m);
      // The palm stops at the nearest point under the whole open hand, not only the slice.
      const double near_s = nearest_in_hand_footprint(pts, through, approach, closing, opening, g);
      Eigen::Isometry3d T_camera_grasp;
      if (!place_clear_of_table(through, approach, closing, near_s, opening, support, g, c, &T_camera_grasp)) {
        ++rejected_table;
        continue;
      }
      Grasp grasp;
      grasp.T_world_grasp = request.T_world_camera * T_camera_grasp;
      grasp.opening_width_m = opening;
      // The paper's grasp at the centroid across the second axis first; then margin minus distance.
      grasp.score = (g.max_opening_m - s.width_m) - std::abs(offset) - (axis == 0 ? 0.05 : 0.0);
      grasp.synthesizer = "pca_lei2017";
      grasp.gripper = g.name;
      grasp.metrics = {{"object_width_m", s.width_m}, {"axis_offset_m", offset}, {"closing_axis", double(axis + 1)},
                       {"approach_rise", approach.dot(support.up_camera)},
                       {"variance_ratio_23", pa.variances_m2[2] / std::max(pa.variances_m2[1], 1e-12)}};
      grasps.push_back(grasp);
      if (int(grasps.size()) >= 4 * c.max_grasps) break;
    }
  }
  r.diagnostics.values["rejected_width"] = rejected_width;
  r.diagnostics.values["rejected_table"] = rejected_table;
  rank_grasps(&grasps, std::size_t(c.max_grasps));
  r.grasps = std::move(grasps);
  r.diagnostics.add_time("total", clock.elapsed_s());
  if (r.grasps.empty()) {
    r.status = Status::no_result;
    r.message = "pca_lei2017: no slice fits the opening " + std::to_string(g.max_opening_m) + " m (" +
                std::to_string(rejected_width) + " too wide, " + std::to_string(rejected_table) + " hand below the table)";
  }
  return r;
}

}  // namespace pca_lei2017
