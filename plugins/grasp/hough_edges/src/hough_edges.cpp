#include <hough_edges/hough_edges.hpp>

#include <graspbench/parallel_jaw.hpp>
#include <graspbench/synthesizer_plugin.hpp>

#include <cmath>

namespace hough_edges {

using namespace graspbench;
using Vec = Eigen::Vector3d;

void describe(ParamVisitor& v, Config& c) {
  v.real("depth_step_m", c.depth_step_m, "m", 0.001, 0.5, "Depth jump between neighbour pixels that makes an edge pixel.");
  v.integer("theta_bins", c.theta_bins, 8, 3600, "Hough angle bins over [0, pi).");
  v.integer("min_votes", c.min_votes, 2, 100000, "Edge pixels a Hough line needs.");
  v.integer("max_lines", c.max_lines, 2, 1000, "Strongest Hough lines kept after non-maximum suppression.");
  v.real("line_tolerance_px", c.line_tolerance_px, "px", 0.5, 10.0, "An edge pixel within this distance belongs to the line.");
  v.real("min_edge_length_m", c.min_edge_length_m, "m", 0.0, 0.5, "Shortest edge, measured on the table plane, that is used.");
  v.real("parallel_tolerance_rad", c.parallel_tolerance_rad, "rad", 0.0, 0.8, "Largest angle between the two edges of a pair.");
  v.real("min_overlap_m", c.min_overlap_m, "m", 0.0, 0.5, "Shortest common stretch of the two edges of a pair.");
  v.real("clearance_m", c.clearance_m, "m", 0.0, 0.05, "Opening beyond the pair's distance on each side.");
  v.real("table_clearance_m", c.table_clearance_m, "m", 0.0, 0.05, "Finger tips stop this far above the support.");
  v.real("bite_m", c.bite_m, "m", 0.0, 0.2, "Finger tips go this far below the object's top (at most the pad length).");
  v.boolean("check_hand_collision", c.check_hand_collision,
         "Reject hands that hold cloud points (off: the paper's image-only check of edge length and distance).");
  v.integer("max_grasps", c.max_grasps, 1, 100, "Grasps returned at most, longest common stretch first.");
}

namespace {

struct EdgePixel {
  int x, y;
  Vec p;  // the object-side 3-D point of the edge
};

/// Object pixels on the outline (a neighbour is not the object) or at a depth step inside it.
std::vector<EdgePixel> edge_pixels(const ObjectImage& im, double step_m) {
  std::vector<EdgePixel> out;
  for (int y = 1; y + 1 < im.height_px; ++y)
    for (int x = 1; x + 1 < im.width_px; ++x) {
      if (!im.is_object(x, y) || !std::isfinite(im.depth(x, y))) continue;
      const float z = im.depth(x, y);
      bool edge = false;
      static const int kNeighbours[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& d : kNeighbours) {
        const int dx = d[0], dy = d[1];
        const float zn = im.depth(x + dx, y + dy);
        edge = edge || !im.is_object(x + dx, y + dy) || !std::isfinite(zn) || std::abs(zn - z) > step_m;
      }
      if (edge) out.push_back({x, y, im.point(x, y, z)});
    }
  return out;
}

struct Line {
  double theta, rho;
  int votes;
};

std::vector<Line> hough_lines(const std::vector<EdgePixel>& edges, int w, int h, const Config& c) {
  const int rho_max = int(std::ceil(std::hypot(w, h)));
  const int nr = 2 * rho_max + 1;
  std::vector<int> acc(std::size_t(c.theta_bins) * nr, 0);
  std::vector<double> cs(std::size_t(c.theta_bins)), sn(std::size_t(c.theta_bins));
  for (int t = 0; t < c.theta_bins; ++t) {
    cs[std::size_t(t)] = std::cos(M_PI * t / c.theta_bins);
    sn[std::size_t(t)] = std::sin(M_PI * t / c.theta_bins);
  }
  for (const auto& e : edges)
    for (int t = 0; t < c.theta_bins; ++t) {
      const int r = int(std::lround(e.x * cs[std::size_t(t)] + e.y * sn[std::size_t(t)])) + rho_max;
      ++acc[std::size_t(t) * nr + r];
    }
  // Strongest peaks, each suppressing its neighbourhood (+-3 bins in angle, +-3 px in rho).
  std::vector<Line> lines;
  for (int k = 0; k < c.max_lines; ++k) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < acc.size(); ++i) best = acc[i] > acc[best] ? i : best;
    if (acc[best] < c.min_votes) break;
    const int t = int(best / nr), r = int(best % nr);
    lines.push_back({M_PI * t / c.theta_bins, double(r - rho_max), acc[best]});
    for (int dt = -3; dt <= 3; ++dt)
      for (int dr = -3; dr <= 3; ++dr) {
        const int tt = (t + dt + c.theta_bins) % c.theta_bins, rr = r + dr;
        if (rr >= 0 && rr < nr) acc[std::size_t(tt) * nr + rr] = 0;
      }
  }
  return lines;
}

/// A line's edge pixels as a segment on the table plane: direction, middle, extent.
struct Segment {
  Eigen::Vector2d dir, mid;
  double lo = 0, hi = 0, top_m = 0;
  bool ok = false;
};

Segment segment_of(const Line& l, const std::vector<EdgePixel>& edges, const Config& c, const Vec& a, const Vec& b,
                   const Support& s) {
  std::vector<Vec> on;
  double top = 0;
  for (const auto& e : edges)
    if (std::abs(e.x * std::cos(l.theta) + e.y * std::sin(l.theta) - l.rho) <= c.line_tolerance_px) {
      on.emplace_back(a.dot(e.p), b.dot(e.p), 0.0);
      top = std::max(top, s.height_m(e.p));
    }
  Segment seg;
  if (on.size() < 2) return seg;
  const PrincipalAxes pa = principal_axes(on);
  seg.dir = pa.axes.col(0).head<2>().normalized();
  seg.mid = pa.mean_m.head<2>();
  seg.lo = 1e9;
  seg.hi = -1e9;
  for (const auto& q : on) {
    const double t = seg.dir.dot(q.head<2>() - seg.mid);
    seg.lo = std::min(seg.lo, t);
    seg.hi = std::max(seg.hi, t);
  }
  seg.top_m = top;
  // A steep edge (a vertical outline) collapses on the table plane: it is not an edge to close across.
  seg.ok = seg.hi - seg.lo >= c.min_edge_length_m && pa.variances_m2[1] < 0.25 * pa.variances_m2[0];
  return seg;
}

/// True when every point of `flat` whose coordinate along `dir` is in [lo, hi] lies, along `nrm`,
/// between the lines at `lp` and `lq` widened by `margin_m` (and at least one point does).
bool region_between(const std::vector<Eigen::Vector2d>& flat, const Eigen::Vector2d& dir, const Eigen::Vector2d& nrm,
                    double lo, double hi, double lp, double lq, double margin_m) {
  const double low = std::min(lp, lq) - margin_m, high = std::max(lp, lq) + margin_m;
  int inside = 0;
  for (const auto& q : flat) {
    const double t = dir.dot(q);
    if (t < lo || t > hi) continue;
    const double n = nrm.dot(q);
    if (n < low || n > high) return false;
    ++inside;
  }
  return inside > 0;
}

}  // namespace

GraspResult synthesize(const Config& c, const GraspRequest& request, Rng& /*deterministic*/) {
  const StepClock clock;
  GraspResult r;
  std::vector<Vec> pts;
  if (!accept_parallel_jaw_request("hough_edges", request, 3, &pts, &r)) return r;
  const GripperModel& g = *request.gripper;
  const Support s = support_of(request, pts);
  const ObjectImage im = object_image(request, pts, 2);
  const std::vector<EdgePixel> edges = edge_pixels(im, c.depth_step_m);
  const std::vector<Line> lines = hough_lines(edges, im.width_px, im.height_px, c);
  r.diagnostics.values["edge_pixels"] = double(edges.size());
  r.diagnostics.values["hough_lines"] = double(lines.size());
  r.diagnostics.add_time("edges_hough", clock.elapsed_s());
  const Vec up = s.up_camera, seed = std::abs(up.x()) < 0.9 ? Vec::UnitX() : Vec::UnitY();
  const Vec a = (seed - seed.dot(up) * up).normalized(), b = up.cross(a);
  std::vector<Segment> segs;
  for (const Line& l : lines) {
    Segment sg = segment_of(l, edges, c, a, b, s);
    if (sg.ok) segs.push_back(sg);
  }
  r.diagnostics.values["edges_long_enough"] = double(segs.size());
  std::vector<Eigen::Vector2d> flat;  // the object's region on the table plane
  flat.reserve(pts.size());
  for (const Vec& p : pts) flat.emplace_back(a.dot(p), b.dot(p));
  std::vector<Grasp> grasps;
  for (std::size_t i = 0; i < segs.size(); ++i)
    for (std::size_t j = i + 1; j < segs.size(); ++j) {
      const Segment &p = segs[i], &q = segs[j];
      const double cosang = std::abs(p.dir.dot(q.dir));
      if (cosang < std::cos(c.parallel_tolerance_rad)) continue;
      const Eigen::Vector2d dir = (p.dir.dot(q.dir) > 0 ? Eigen::Vector2d(p.dir + q.dir) : Eigen::Vector2d(p.dir - q.dir)).normalized();
      const Eigen::Vector2d nrm(-dir.y(), dir.x());
      const double dist = std::abs(nrm.dot(q.mid - p.mid));
      if (dist < 0.005) continue;  // one edge found twice
      if (dist + 2 * c.clearance_m > g.max_opening_m) {
        r.diagnostics.count("rejected_too_wide");
        continue;
      }
      // Common stretch of the two edges along their direction.
      const double pl = dir.dot(p.mid) + (p.dir.dot(dir) > 0 ? p.lo : -p.hi), ph = dir.dot(p.mid) + (p.dir.dot(dir) > 0 ? p.hi : -p.lo);
      const double ql = dir.dot(q.mid) + (q.dir.dot(dir) > 0 ? q.lo : -q.hi), qh = dir.dot(q.mid) + (q.dir.dot(dir) > 0 ? q.hi : -q.lo);
      const double lo = std::max(pl, ql), hi = std::min(ph, qh);
      if (hi - lo < c.min_overlap_m) continue;
      // The object's region over the common stretch must lie between the two edges (each finger may
      // go clearance_m past its edge): two edges of one side, seen twice, do not bound the object.
      if (!region_between(flat, dir, nrm, lo, hi, nrm.dot(p.mid), nrm.dot(q.mid), c.clearance_m)) {
        r.diagnostics.count("rejected_object_outside_pair");
        continue;
      }
      const Eigen::Vector2d mid2 = 0.5 * (lo + hi) * dir + 0.5 * (nrm.dot(p.mid) + nrm.dot(q.mid)) * nrm;
      const double top = std::max(p.top_m, q.top_m);
      const Vec through = mid2.x() * a + mid2.y() * b + (s.base_m + top) * up;
      const Vec closing = nrm.x() * a + nrm.y() * b;
      const double opening = std::min(g.max_opening_m, dist + 2 * c.clearance_m);
      const Vec centre = place_jaw(through, -up, -(s.base_m + top), c.bite_m, s, g, c.table_clearance_m);
      const Eigen::Isometry3d T = jaw_frame(centre, -up, closing);
      if (c.check_hand_collision && points_in_hand(pts, T, opening, g) > 0) {
        r.diagnostics.count("rejected_collision");
        continue;
      }
      Grasp grasp;
      grasp.T_world_grasp = request.T_world_camera * T;
      grasp.opening_width_m = opening;
      grasp.score = hi - lo;
      grasp.synthesizer = "hough_edges";
      grasp.gripper = g.name;
      grasp.metrics = {{"overlap_m", hi - lo}, {"edge_distance_m", dist}, {"edge_angle_rad", std::acos(std::min(1.0, cosang))},
                       {"edge_a_length_m", p.hi - p.lo}, {"edge_b_length_m", q.hi - q.lo}};
      grasps.push_back(grasp);
    }
  rank_grasps(&grasps, std::size_t(c.max_grasps));
  r.grasps = std::move(grasps);
  r.diagnostics.add_time("total", clock.elapsed_s());
  if (r.grasps.empty()) {
    r.status = Status::no_result;
    auto n = [&](const char* key) { return std::to_string(std::lround(r.diagnostics.values[key])); };
    r.message = "hough_edges: " + std::to_string(segs.size()) + " long edges; " + n("rejected_too_wide") +
                " near-parallel pairs where the object exceeds the opening " + std::to_string(g.max_opening_m) +
                " m, " + n("rejected_object_outside_pair") + " that do not bound the object";
  }
  return r;
}

}  // namespace hough_edges
