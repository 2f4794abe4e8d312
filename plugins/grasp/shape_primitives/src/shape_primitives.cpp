#include <shape_primitives/shape_primitives.hpp>

#include <graspbench/neighbours.hpp>
#include <graspbench/parallel_jaw.hpp>
#include <graspbench/synthesizer_plugin.hpp>
#include <graspbench/rng.hpp>

#include <cmath>
#include <limits>

namespace shape_primitives {

using namespace graspbench;
using Vec = Eigen::Vector3d;

const char* to_string(Primitive p) {
  switch (p) {
    case Primitive::box: return "box";
    case Primitive::cylinder: return "cylinder";
    case Primitive::disk: return "disk";
    case Primitive::sphere: return "sphere";
  }
  return "?";
}

void describe(ParamVisitor& v, Config& c) {
  v.real("voxel_leaf_m", c.voxel_leaf_m, "m", 0.0, 0.05, "Voxel down-sampling before fitting (0 = off).");
  v.integer("normal_neighbours", c.normal_neighbours, 4, 100, "Neighbours of the PCA normals.");
  v.integer("ransac_iterations", c.ransac_iterations, 10, 100000, "Minimal samples drawn per primitive.");
  v.real("distance_threshold_m", c.distance_threshold_m, "m", 0.0005, 0.05, "Inlier distance to a primitive's surface.");
  v.real("normal_threshold_rad", c.normal_threshold_rad, "rad", 0.05, 1.57, "Inlier normal deviation (cylinder, sphere).");
  v.real("min_radius_m", c.min_radius_m, "m", 0.001, 0.5, "Smallest cylinder / sphere radius accepted.");
  v.real("max_radius_m", c.max_radius_m, "m", 0.005, 1.0, "Largest cylinder / sphere radius accepted.");
  v.real("disk_ratio", c.disk_ratio, "", 0.05, 2.0, "A cylinder shorter than this times its diameter is a disk.");
  v.real("min_support", c.min_support, "", 0.0, 1.0, "Smallest inlier fraction of the cloud a primitive needs.");
  v.real("clearance_m", c.clearance_m, "m", 0.0, 0.05, "Opening beyond the primitive's width on each side.");
  v.real("table_clearance_m", c.table_clearance_m, "m", 0.0, 0.05, "The open hand stays this far above the support.");
}

namespace {

struct Fit {
  Primitive kind = Primitive::box;
  double support = 0;           // inlier fraction
  Vec centre = Vec::Zero();     // sphere / cylinder axis point / box centre
  Vec axis = Vec::UnitZ();      // cylinder axis; box: first horizontal axis
  double radius_m = 0;
  Eigen::Vector3d half_m = Eigen::Vector3d::Zero();  // box half extents along (axis, up x axis, up)
  double length_m = 0;          // cylinder: inlier extent along the axis
};

struct Data {
  std::vector<Vec> p, n;
  Support support;
};

/// Closest points of the lines a + s u and b + t v; returns the midpoint (false when parallel).
bool closest_midpoint(const Vec& a, const Vec& u, const Vec& b, const Vec& v, Vec* mid) {
  const double uu = u.dot(u), uv = u.dot(v), vv = v.dot(v), den = uu * vv - uv * uv;
  if (std::abs(den) < 1e-9) return false;
  const Vec w = a - b;
  const double s = (uv * v.dot(w) - vv * u.dot(w)) / den, t = (uu * v.dot(w) - uv * u.dot(w)) / den;
  *mid = 0.5 * ((a + s * u) + (b + t * v));
  return true;
}

int count_sphere(const Data& d, const Vec& c, double r, const Config& k) {
  int n = 0;
  const double cos_tol = std::cos(k.normal_threshold_rad);
  for (std::size_t i = 0; i < d.p.size(); ++i) {
    const Vec q = d.p[i] - c;
    const double len = q.norm();
    if (std::abs(len - r) < k.distance_threshold_m && q.dot(d.n[i]) > cos_tol * len) ++n;
  }
  return n;
}

int count_cylinder(const Data& d, const Vec& c, const Vec& a, double r, const Config& k, double* lo, double* hi) {
  int n = 0;
  const double cos_tol = std::cos(k.normal_threshold_rad);
  *lo = 1e9;
  *hi = -1e9;
  for (std::size_t i = 0; i < d.p.size(); ++i) {
    const Vec q = d.p[i] - c;
    const double along = q.dot(a);
    const Vec radial = q - along * a;
    const double len = radial.norm();
    if (std::abs(len - r) < k.distance_threshold_m && radial.dot(d.n[i]) > cos_tol * len) {
      ++n;
      *lo = std::min(*lo, along);
      *hi = std::max(*hi, along);
    }
  }
  return n;
}

Fit fit_sphere(const Data& d, const Config& k, Rng& rng) {
  Fit best;
  best.kind = Primitive::sphere;
  auto pick = [&d](Rng& r) { return std::size_t(uniform_index(r, d.p.size())); };
  for (int it = 0; it < k.ransac_iterations; ++it) {
    const std::size_t i = pick(rng), j = pick(rng);
    Vec c;
    if (i == j || !closest_midpoint(d.p[i], d.n[i], d.p[j], d.n[j], &c)) continue;
    const double r = 0.5 * ((d.p[i] - c).norm() + (d.p[j] - c).norm());
    if (r < k.min_radius_m || r > k.max_radius_m || (d.p[i] - c).dot(d.n[i]) < 0) continue;
    const double s = double(count_sphere(d, c, r, k)) / double(d.p.size());
    if (s > best.support) { best.support = s; best.centre = c; best.radius_m = r; }
  }
  return best;
}

Fit fit_cylinder(const Data& d, const Config& k, Rng& rng) {
  Fit best;
  best.kind = Primitive::cylinder;
  auto pick = [&d](Rng& r) { return std::size_t(uniform_index(r, d.p.size())); };
  for (int it = 0; it < k.ransac_iterations; ++it) {
    const std::size_t i = pick(rng), j = pick(rng);
    Vec a = d.n[i].cross(d.n[j]);
    if (i == j || a.norm() < 0.1) continue;
    a.normalize();
    // In the plane across the axis, the normals' lines meet at the axis.
    auto flat = [&](const Vec& v) { return Vec(v - v.dot(a) * a); };
    Vec c;
    if (!closest_midpoint(flat(d.p[i]), flat(d.n[i]), flat(d.p[j]), flat(d.n[j]), &c)) continue;
    const double r = (flat(d.p[i]) - c).norm();
    if (r < k.min_radius_m || r > k.max_radius_m || (flat(d.p[i]) - c).dot(d.n[i]) < 0) continue;
    double lo, hi;
    const double s = double(count_cylinder(d, c, a, r, k, &lo, &hi)) / double(d.p.size());
    if (s > best.support) {
      best.support = s;
      best.axis = a;
      best.radius_m = r;
      best.centre = c + 0.5 * (lo + hi) * a;
      best.length_m = hi - lo;
    }
  }
  if (best.support > 0 && best.length_m < k.disk_ratio * 2 * best.radius_m) best.kind = Primitive::disk;
  return best;
}

/// Box: the best RANSAC plane gives one face; the table's up the second axis; extents from the points.
Fit fit_box(const Data& d, const Config& k, Rng& rng) {
  Fit best;
  best.kind = Primitive::box;
  const Vec up = d.support.up_camera;
  auto pick = [&d](Rng& r) { return std::size_t(uniform_index(r, d.p.size())); };
  Vec plane_n = up;
  int plane_in = -1;
  for (int it = 0; it < k.ransac_iterations; ++it) {
    const std::size_t a = pick(rng), b = pick(rng), c = pick(rng);
    Vec n = (d.p[b] - d.p[a]).cross(d.p[c] - d.p[a]);
    if (n.norm() < 1e-9) continue;
    n.normalize();
    int in = 0;
    for (const auto& p : d.p) in += std::abs(n.dot(p - d.p[a])) < k.distance_threshold_m ? 1 : 0;
    if (in > plane_in) { plane_in = in; plane_n = n; }
  }
  Vec u1 = plane_n - plane_n.dot(up) * up;
  if (u1.norm() < 0.5) {  // the plane is the top face: horizontal axes from the footprint's PCA
    std::vector<Vec> flat;
    for (const auto& p : d.p) flat.push_back(p - p.dot(up) * up);
    u1 = principal_axes(flat).axes.col(0);
    u1 = u1 - u1.dot(up) * up;
  }
  u1.normalize();
  const Vec u2 = up.cross(u1);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (const auto& p : d.p) {
    const Eigen::Vector3d q(u1.dot(p), u2.dot(p), d.support.height_m(p));
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  lo.z() = std::min(lo.z(), 0.0);  // down to the support: the unseen bottom rests on it
  best.half_m = 0.5 * (hi - lo);
  const Eigen::Vector3d mid = 0.5 * (hi + lo);
  best.centre = mid.x() * u1 + mid.y() * u2 + (d.support.base_m + mid.z()) * up;
  best.axis = u1;
  int in = 0;
  for (const auto& p : d.p) {
    const Vec r = p - best.centre;
    const Eigen::Vector3d q(u1.dot(r), u2.dot(r), up.dot(r));
    const Eigen::Vector3d e = q.cwiseAbs() - best.half_m;
    const double dist = e.maxCoeff() > 0 ? e.cwiseMax(0.0).norm() : -e.maxCoeff();
    in += dist < k.distance_threshold_m ? 1 : 0;
  }
  best.support = double(in) / double(d.p.size());
  return best;
}

/// The pre-grasp the paper assigns to the primitive, as a parallel-jaw grasp (camera frame);
/// false when the primitive is wider than the opening or no hand pose clears the table.
bool pre_grasp(const Fit& f, const Data& d, const GripperModel& g, const Config& k, Eigen::Isometry3d* T, double* width) {
  const Vec up = d.support.up_camera;
  Vec approach = -up, closing;
  Vec through = f.centre;
  double bite = g.finger_depth_m;
  switch (f.kind) {
    case Primitive::sphere:  // from above, across the diameter, tips past the equator
    case Primitive::disk: {  // flat on the support: from above, tips down to the table
      *width = 2 * f.radius_m;
      const Vec view = f.centre - f.centre.dot(up) * up;  // horizontal, away from the camera
      closing = up.cross(view.norm() > 1e-9 ? view.normalized() : Vec(Vec::UnitX()));
      bite = f.kind == Primitive::sphere ? 1.3 * f.radius_m : g.finger_depth_m;
      break;
    }
    case Primitive::cylinder: {
      *width = 2 * f.radius_m;
      const Vec a = f.axis;
      if (std::abs(a.dot(up)) > std::cos(M_PI / 6)) {  // upright: from the side, from the camera's side
        Vec h = f.centre - f.centre.dot(up) * up;
        approach = h.norm() > 1e-9 ? h.normalized() : Vec(up.unitOrthogonal());
        bite = f.radius_m;
      } else {  // lying or tilted: down the part of -up across the axis, tips to the table
        approach = (-up + up.dot(a) * a).normalized();
      }
      closing = a.cross(approach);
      break;
    }
    case Primitive::box: {  // from above across the narrower horizontal side, tips to the table
      const bool across_first = f.half_m.x() <= f.half_m.y();
      *width = 2 * (across_first ? f.half_m.x() : f.half_m.y());
      closing = across_first ? f.axis : up.cross(f.axis);
      through = f.centre;
      break;
    }
  }
  if (*width + 2 * k.clearance_m > g.max_opening_m) return false;
  const double opening = std::min(g.max_opening_m, *width + 2 * k.clearance_m);
  const double near_s = nearest_in_hand_footprint(d.p, through, approach, closing, opening, g);
  if (!std::isfinite(near_s)) return false;
  Vec centre = place_jaw(through, approach, near_s, bite, d.support, g, k.table_clearance_m);
  *T = jaw_frame(centre, approach, closing);
  const double low = hand_lowest_height(*T, opening, g, d.support);
  if (low < k.table_clearance_m) {  // a side grasp on a short object: lift the hand clear of the table
    centre += (k.table_clearance_m - low) * up;
    *T = jaw_frame(centre, approach, closing);
  }
  return true;
}

}  // namespace

GraspResult synthesize(const Config& k, const GraspRequest& request, Rng& rng) {
  const StepClock clock;
  GraspResult r;
  std::vector<Vec> raw;
  if (!accept_parallel_jaw_request("shape_primitives", request, 10, &raw, &r)) return r;
  const GripperModel& g = *request.gripper;
  Data d;
  d.support = support_of(request, raw);
  d.p = voxel_downsample(raw, k.voxel_leaf_m);
  if (d.p.size() < 10) {
    r.status = Status::invalid_input;
    r.message = "shape_primitives: fewer than 10 points after voxel down-sampling";
    return r;
  }
  {
    const NeighbourIndex index(d.p);
    d.n = estimate_normals(d.p, index, k.normal_neighbours, Vec::Zero());
  }
  r.diagnostics.add_time("downsample_normals", clock.elapsed_s());
  std::vector<Fit> fits = {fit_box(d, k, rng), fit_cylinder(d, k, rng), fit_sphere(d, k, rng)};
  r.diagnostics.add_time("ransac", clock.elapsed_s());
  for (const Fit& f : fits) r.diagnostics.values[std::string("support_") + to_string(f.kind)] = f.support;
  std::stable_sort(fits.begin(), fits.end(), [](const Fit& a, const Fit& b) { return a.support > b.support; });
  for (const Fit& f : fits) {
    if (f.support < k.min_support) break;
    Eigen::Isometry3d T;
    double width;
    if (!pre_grasp(f, d, g, k, &T, &width)) {
      r.diagnostics.count("rejected_" + std::string(to_string(f.kind)));
      continue;
    }
    Grasp grasp;
    grasp.T_world_grasp = request.T_world_camera * T;
    grasp.opening_width_m = std::min(g.max_opening_m, width + 2 * k.clearance_m);
    grasp.score = f.support;
    grasp.synthesizer = "shape_primitives";
    grasp.gripper = g.name;
    grasp.metrics = {{"support", f.support}, {"primitive", double(int(f.kind))}, {"object_width_m", width},
                     {"radius_m", f.radius_m}, {"length_m", f.length_m}};
    r.grasps.push_back(grasp);
  }
  r.diagnostics.add_time("total", clock.elapsed_s());
  if (r.grasps.empty()) {
    r.status = Status::no_result;
    r.message = std::string("shape_primitives: best primitive ") + to_string(fits.front().kind) + " (support " +
                std::to_string(fits.front().support) + ") gives no pre-grasp: none with support >= min_support fits the opening " +
                std::to_string(g.max_opening_m) + " m";
  }
  return r;
}

}  // namespace shape_primitives
