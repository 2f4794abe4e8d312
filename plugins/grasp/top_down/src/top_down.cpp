#include <top_down/top_down.hpp>

#include <graspbench/parallel_jaw.hpp>
#include <graspbench/synthesizer_plugin.hpp>

#include <cmath>

namespace top_down {

using namespace graspbench;

void describe(ParamVisitor& v, Config& c) {
  v.real("angle_step_rad", c.angle_step_rad, "rad", 0.005, 0.5,
         "Step between the horizontal closing directions tried over [0, pi) (5 deg).");
  v.real("clearance_m", c.clearance_m, "m", 0.0, 0.05,
         "Opening beyond the object's extent on each side; the object must fit max_opening - 2 clearance.");
  v.real("table_clearance_m", c.table_clearance_m, "m", 0.0, 0.05, "Finger tips stop this far above the support.");
  v.real("bite_m", c.bite_m, "m", 0.0, 0.2, "Finger tips go this far below the object's top (at most the pad length).");
  v.real("min_separation_rad", c.min_separation_rad, "rad", 0.0, 1.6,
         "Smallest angle between the closing axes of two returned grasps.");
  v.integer("max_grasps", c.max_grasps, 1, 100, "Grasps returned at most, narrowest first.");
}

namespace {

struct Candidate {
  double angle_rad, width_m, mid_m;  // closing direction, extent along it, middle of the extent
};

/// Horizontal basis (a, b) orthogonal to `up`.
void horizontal_basis(const Eigen::Vector3d& up, Eigen::Vector3d* a, Eigen::Vector3d* b) {
  const Eigen::Vector3d seed = std::abs(up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  *a = (seed - seed.dot(up) * up).normalized();
  *b = up.cross(*a);
}

}  // namespace

GraspResult synthesize(const Config& c, const GraspRequest& request, Rng& /*rng: deterministic*/) {
  const StepClock clock;
  GraspResult r;
  std::vector<Eigen::Vector3d> pts;
  if (!accept_parallel_jaw_request("top_down", request, 3, &pts, &r)) return r;
  const GripperModel& g = *request.gripper;
  const Support support = support_of(request, pts);
  Eigen::Vector3d a, b;
  horizontal_basis(support.up_camera, &a, &b);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double top_h = -1e9;
  std::vector<Eigen::Vector2d> flat(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    centroid += pts[i];
    top_h = std::max(top_h, support.height_m(pts[i]));
    flat[i] = Eigen::Vector2d(a.dot(pts[i]), b.dot(pts[i]));
  }
  centroid /= double(pts.size());
  std::vector<Candidate> cands;
  for (double th = 0.0; th < M_PI - 1e-9; th += c.angle_step_rad) {
    const Eigen::Vector2d dir(std::cos(th), std::sin(th));
    double lo = 1e9, hi = -1e9;
    for (const auto& q : flat) {
      const double s = dir.dot(q);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    cands.push_back({th, hi - lo, 0.5 * (lo + hi)});
  }
  std::stable_sort(cands.begin(), cands.end(), [](const Candidate& x, const Candidate& y) { return x.width_m < y.width_m; });
  r.diagnostics.values["narrowest_width_m"] = cands.front().width_m;
  r.diagnostics.values["directions_tried"] = double(cands.size());
  const Eigen::Vector3d approach = -support.up_camera;
  std::vector<double> taken;
  for (const Candidate& k : cands) {
    if (int(r.grasps.size()) >= c.max_grasps || k.width_m + 2.0 * c.clearance_m > g.max_opening_m) break;
    bool close = false;
    for (double t : taken) {
      const double d = std::abs(std::remainder(k.angle_rad - t, M_PI));
      close = close || d < c.min_separation_rad;
    }
    if (close) continue;
    taken.push_back(k.angle_rad);
    const Eigen::Vector3d closing = std::cos(k.angle_rad) * a + std::sin(k.angle_rad) * b;
    // Above the centroid, moved to the middle of the extent along the closing axis so both fingers clear.
    const Eigen::Vector3d through = centroid + (k.mid_m - closing.dot(centroid)) * closing;
    const double near_s = -(support.base_m + top_h);  // approach = -up: s of the object's top
    const Eigen::Vector3d centre = place_jaw(through, approach, near_s, c.bite_m, support, g, c.table_clearance_m);
    Grasp grasp;
    grasp.T_world_grasp = request.T_world_camera * jaw_frame(centre, approach, closing);
    grasp.opening_width_m = std::min(g.max_opening_m, k.width_m + 2.0 * c.clearance_m);
    grasp.score = g.max_opening_m - k.width_m;
    grasp.synthesizer = "top_down";
    grasp.gripper = g.name;
    grasp.metrics = {{"object_width_m", k.width_m}, {"closing_angle_rad", k.angle_rad},
                     {"object_height_m", top_h}, {"centre_height_m", support.height_m(centre)}};
    r.grasps.push_back(grasp);
  }
  r.diagnostics.add_time("total", clock.elapsed_s());
  if (r.grasps.empty()) {
    r.status = Status::no_result;
    r.message = "top_down: the object's narrowest horizontal extent " + std::to_string(cands.front().width_m) +
                " m plus 2 x clearance exceeds the opening " + std::to_string(g.max_opening_m) + " m";
  }
  return r;
}

}  // namespace top_down
