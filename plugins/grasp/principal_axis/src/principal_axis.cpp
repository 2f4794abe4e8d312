#include <principal_axis/principal_axis.hpp>

#include <graspbench/parallel_jaw.hpp>
#include <graspbench/synthesizer_plugin.hpp>

#include <cmath>
#include <set>

namespace principal_axis {

using namespace graspbench;

void describe(ParamVisitor& v, Config& c) {
  v.real("cell_m", c.cell_m, "m", 0.0005, 0.02,
         "Table-plane grid cell: the region's pixels count once per cell, as in a top view (3 mm).");
  v.real("clearance_m", c.clearance_m, "m", 0.0, 0.05, "Opening beyond the object's width on each side.");
  v.real("table_clearance_m", c.table_clearance_m, "m", 0.0, 0.05, "Finger tips stop this far above the support.");
  v.real("bite_m", c.bite_m, "m", 0.0, 0.2, "Finger tips go this far below the object's top (at most the pad length).");
  v.real("slide_step_m", c.slide_step_m, "m", 0.001, 0.1, "Spacing of the alternative grasps along the principal axis.");
  v.real("min_height_m", c.min_height_m, "m", 0.0, 0.05,
         "Region pixels lower than this above the support are the table's fringe, not the object.");
  v.integer("max_grasps", c.max_grasps, 1, 100, "Grasps returned at most: the centroid's, then alternatives along the axis.");
}

namespace {

/// The object region's pixels as camera-frame points (the depth image back-projected).
std::vector<Eigen::Vector3d> region_points(const ObjectImage& im) {
  std::vector<Eigen::Vector3d> out;
  for (int y = 0; y < im.height_px; ++y)
    for (int x = 0; x < im.width_px; ++x)
      if (im.is_object(x, y) && std::isfinite(im.depth(x, y))) out.push_back(im.point(x, y, im.depth(x, y)));
  return out;
}

}  // namespace

GraspResult synthesize(const Config& c, const GraspRequest& request, Rng& /*deterministic*/) {
  const StepClock clock;
  GraspResult r;
  std::vector<Eigen::Vector3d> pts;
  if (!accept_parallel_jaw_request("principal_axis", request, 3, &pts, &r)) return r;
  const GripperModel& g = *request.gripper;
  const Support support = support_of(request, pts);
  // Step 1 (paper: object region of the depth image).
  const ObjectImage im = object_image(request, pts, 1);
  std::vector<Eigen::Vector3d> region = region_points(im);
  if (region.size() < 3) region = pts;
  r.diagnostics.values["region_pixels"] = double(region.size());
  r.diagnostics.values["image_from_frame"] = im.from_frame ? 1.0 : 0.0;
  // Seen from above: one sample per table-plane cell (the camera here is oblique).
  const Eigen::Vector3d up = support.up_camera;
  const Eigen::Vector3d seed = std::abs(up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d a = (seed - seed.dot(up) * up).normalized(), b = up.cross(a);
  std::set<std::pair<long, long>> cells;
  double top_h = -1e9;
  for (const auto& p : region) {
    if (support.height_m(p) < c.min_height_m) continue;  // the table fringe a depth-based region includes
    cells.emplace(std::lround(a.dot(p) / c.cell_m), std::lround(b.dot(p) / c.cell_m));
    top_h = std::max(top_h, support.height_m(p));
  }
  std::vector<Eigen::Vector3d> flat;
  flat.reserve(cells.size());
  for (const auto& [i, j] : cells) flat.emplace_back(double(i) * c.cell_m, double(j) * c.cell_m, 0.0);
  if (flat.size() < 3) {
    r.status = Status::no_result;
    r.message = "principal_axis: the object region has fewer than 3 cells above min_height_m";
    return r;
  }
  // Step 2: centroid and principal axis from the region's second moments.
  const PrincipalAxes pa = principal_axes(flat);
  const Eigen::Vector2d major = pa.axes.col(0).head<2>().normalized();
  const Eigen::Vector2d minor(-major.y(), major.x());
  const Eigen::Vector2d centroid = pa.mean_m.head<2>();
  r.diagnostics.values["region_cells"] = double(flat.size());
  r.diagnostics.values["elongation"] = std::sqrt(pa.variances_m2[0] / std::max(pa.variances_m2[1], 1e-12));
  r.diagnostics.add_time("region_and_moments", clock.elapsed_s());
  // Step 3: close across the axis at the centroid, alternatives slid along the axis as long as
  // the whole pad width stays on the region.
  const double half_slice = 0.5 * (g.width_m > 0 ? g.width_m : 0.02);
  double major_lo = 1e9, major_hi = -1e9;
  for (const auto& q : flat) {
    major_lo = std::min(major_lo, major.dot(q.head<2>() - centroid));
    major_hi = std::max(major_hi, major.dot(q.head<2>() - centroid));
  }
  std::vector<Grasp> grasps;
  for (int k = 0; int(grasps.size()) < 4 * c.max_grasps && k <= 400; ++k) {
    const double offset = (k % 2 ? 1.0 : -1.0) * double((k + 1) / 2) * c.slide_step_m;
    if (k > 0 && (offset - half_slice < major_lo || offset + half_slice > major_hi)) continue;
    double lo = 1e9, hi = -1e9, slice_n = 0;
    for (const auto& q : flat) {
      if (std::abs(major.dot(q.head<2>() - centroid) - offset) > half_slice) continue;
      const double s = minor.dot(q.head<2>());
      lo = std::min(lo, s);
      hi = std::max(hi, s);
      ++slice_n;
    }
    if (slice_n == 0) continue;
    const double width = hi - lo;
    if (width + 2 * c.clearance_m > g.max_opening_m) continue;
    const Eigen::Vector2d at2 = centroid + offset * major + (0.5 * (lo + hi) - minor.dot(centroid)) * minor;
    const Eigen::Vector3d through = at2.x() * a + at2.y() * b + (support.base_m + top_h) * up;
    const Eigen::Vector3d closing = minor.x() * a + minor.y() * b;
    const Eigen::Vector3d centre = place_jaw(through, -up, -(support.base_m + top_h), c.bite_m, support, g, c.table_clearance_m);
    Grasp grasp;
    grasp.T_world_grasp = request.T_world_camera * jaw_frame(centre, -up, closing);
    grasp.opening_width_m = std::min(g.max_opening_m, width + 2 * c.clearance_m);
    grasp.score = (g.max_opening_m - width) - std::abs(offset);
    grasp.synthesizer = "principal_axis";
    grasp.gripper = g.name;
    grasp.metrics = {{"object_width_m", width}, {"axis_offset_m", offset}, {"object_height_m", top_h},
                     {"elongation", r.diagnostics.values["elongation"]}};
    grasps.push_back(grasp);
  }
  rank_grasps(&grasps, std::size_t(c.max_grasps));
  r.grasps = std::move(grasps);
  r.diagnostics.add_time("total", clock.elapsed_s());
  if (r.grasps.empty()) {
    r.status = Status::no_result;
    r.message = "principal_axis: the object's width across its principal axis plus 2 x clearance exceeds the opening " +
                std::to_string(g.max_opening_m) + " m everywhere along the axis";
  }
  return r;
}

}  // namespace principal_axis
