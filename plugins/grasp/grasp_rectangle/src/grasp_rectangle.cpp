#include <grasp_rectangle/grasp_rectangle.hpp>

#include <graspbench/parallel_jaw.hpp>
#include <graspbench/synthesizer_plugin.hpp>

#include <cmath>
#include <limits>

namespace grasp_rectangle {

using namespace graspbench;
using Vec = Eigen::Vector3d;

void describe(ParamVisitor& v, Config& c) {
  v.real("cell_m", c.cell_m, "m", 0.0005, 0.02, "Cell of the top-view depth image the rectangles are laid on.");
  v.real("gradient_threshold", c.gradient_threshold, "", 0.05, 100.0,
         "Depth-gradient magnitude (height change per metre) that makes a cell an edge feature.");
  v.integer("position_stride_cells", c.position_stride_cells, 1, 20, "Rectangle centres every this many cells.");
  v.integer("angles", c.angles, 1, 180, "Rectangle orientations over [0, pi).");
  v.real("opening_step_m", c.opening_step_m, "m", 0.001, 0.1, "Openings tried: multiples of this up to max_opening_m.");
  v.real("table_clearance_m", c.table_clearance_m, "m", 0.0, 0.05, "Finger tips stop this far above the support.");
  v.real("bite_m", c.bite_m, "m", 0.0, 0.2, "Finger tips go this far below the object's top between the jaws.");
  v.real("contact_tolerance_m", c.contact_tolerance_m, "m", 0.0, 0.05,
         "Rows of a pad that close within this of the nearest touch the object (the pad's squeeze).");
  v.real("min_contact_width_fraction", c.min_contact_width_fraction, "", 0.0, 1.0,
         "Smallest fraction of each pad's width in contact: a face parallel to the pad, not a corner.");
  v.real("min_contact_area_m2", c.min_contact_area_m2, "m^2", 0.0, 0.01, "Smallest contact area under each jaw.");
  v.real("nms_distance_m", c.nms_distance_m, "m", 0.0, 0.1, "Returned rectangles differ by this much in centre or ...");
  v.real("nms_angle_rad", c.nms_angle_rad, "rad", 0.0, 1.6, "... by this much in angle.");
  v.integer("max_grasps", c.max_grasps, 1, 100, "Grasps returned at most, largest contact area first.");
}

namespace {

/// Heights above the support on a table-plane grid (the object's depth image seen from above):
/// 0 where the object is not (the table), the highest object point elsewhere.
struct HeightMap {
  Vec a, b;            // grid axes on the table plane (camera frame)
  double a0 = 0, b0 = 0, cell = 0;
  int w = 0, h = 0;
  std::vector<float> height, grad;
  std::vector<unsigned char> object;
  float at(int x, int y) const { return (x < 0 || y < 0 || x >= w || y >= h) ? 0.0f : height[std::size_t(y) * w + x]; }
  bool edge(int x, int y, float threshold) const {
    return !(x < 0 || y < 0 || x >= w || y >= h) && grad[std::size_t(y) * w + x] > threshold;
  }
};

HeightMap height_map(const std::vector<Vec>& pts, const Support& s, double cell, double margin) {
  HeightMap m;
  const Vec up = s.up_camera, seed = std::abs(up.x()) < 0.9 ? Vec::UnitX() : Vec::UnitY();
  m.a = (seed - seed.dot(up) * up).normalized();
  m.b = up.cross(m.a);
  m.cell = cell;
  double alo = 1e9, ahi = -1e9, blo = 1e9, bhi = -1e9;
  for (const auto& p : pts) {
    alo = std::min(alo, m.a.dot(p)); ahi = std::max(ahi, m.a.dot(p));
    blo = std::min(blo, m.b.dot(p)); bhi = std::max(bhi, m.b.dot(p));
  }
  m.a0 = alo - margin;
  m.b0 = blo - margin;
  m.w = int(std::ceil((ahi - alo + 2 * margin) / cell)) + 1;
  m.h = int(std::ceil((bhi - blo + 2 * margin) / cell)) + 1;
  m.height.assign(std::size_t(m.w) * m.h, 0.0f);
  m.object.assign(m.height.size(), 0);
  for (const auto& p : pts) {
    const int x = int((m.a.dot(p) - m.a0) / cell), y = int((m.b.dot(p) - m.b0) / cell);
    const std::size_t i = std::size_t(y) * m.w + x;
    m.height[i] = std::max(m.height[i], float(std::max(0.0, s.height_m(p))));
    m.object[i] = 1;
  }
  // Sobel depth gradient (height change per metre).
  m.grad.assign(m.height.size(), 0.0f);
  for (int y = 0; y < m.h; ++y)
    for (int x = 0; x < m.w; ++x) {
      const float gx = (m.at(x + 1, y - 1) + 2 * m.at(x + 1, y) + m.at(x + 1, y + 1)) -
                       (m.at(x - 1, y - 1) + 2 * m.at(x - 1, y) + m.at(x - 1, y + 1));
      const float gy = (m.at(x - 1, y + 1) + 2 * m.at(x, y + 1) + m.at(x + 1, y + 1)) -
                       (m.at(x - 1, y - 1) + 2 * m.at(x, y - 1) + m.at(x + 1, y - 1));
      m.grad[std::size_t(y) * m.w + x] = std::sqrt(gx * gx + gy * gy) / float(8 * cell);
    }
  return m;
}

struct Rect {
  double cx, cy, angle, opening, area_a, area_b, top, tip;
};

/// Contact of one jaw: its area [m^2] and the fraction of the pad's width that touches.
struct Contact {
  bool free = true;       ///< the pad's own footprint is below its tips (it does not land on the object)
  double area_m2 = 0;
  double width_fraction = 0;
};

/// The jaw at signed side `side` of the rectangle centred on cell (cx, cy), closing along (ux, uy);
/// geometry in cells. Each row across the pad's width moves inward from the pad's face to the first
/// edge feature higher than the tips: the distance it closes. The pad touches the rows that close
/// within `tolerance_cells` of the nearest (a face parallel to the pad: all rows; an oblique face or
/// a corner: a few), each over one cell times the height it covers above the tips, weighted from 1
/// (closes first) down to 1/2 (at the tolerance), so the most parallel face has the largest area.
Contact jaw_contact(const HeightMap& m, double cx, double cy, double ux, double uy, double opening_cells, double side,
                    double pad_width_cells, double pad_thickness_cells, double tip_m, float threshold,
                    double tolerance_cells) {
  const double vx = -uy, vy = ux;  // along the pad's width
  const int rows = std::max(1, int(std::lround(pad_width_cells)));
  Contact contact;
  std::vector<double> closes(std::size_t(rows), -1.0), covers(std::size_t(rows), 0.0);
  for (int r = 0; r < rows; ++r) {
    const double off = r + 0.5 - 0.5 * rows;
    for (double t = 0; t < pad_thickness_cells; t += 1.0) {
      const double d = 0.5 * opening_cells + t;
      if (m.at(int(std::floor(cx + side * d * ux + off * vx)), int(std::floor(cy + side * d * uy + off * vy))) > tip_m) {
        contact.free = false;
        return contact;
      }
    }
    for (double d = 0.5 * opening_cells; d > 0; d -= 1.0) {
      const int x = int(std::floor(cx + side * d * ux + off * vx)), y = int(std::floor(cy + side * d * uy + off * vy));
      if (m.at(x, y) > tip_m && m.edge(x, y, threshold)) {
        closes[std::size_t(r)] = 0.5 * opening_cells - d;
        covers[std::size_t(r)] = m.cell * (m.at(x, y) - tip_m);
        break;
      }
    }
  }
  double nearest = 1e9;
  for (double c : closes)
    if (c >= 0) nearest = std::min(nearest, c);
  int touching = 0;
  for (int r = 0; r < rows; ++r)
    if (closes[std::size_t(r)] >= 0 && closes[std::size_t(r)] <= nearest + tolerance_cells) {
      ++touching;
      // A row's contact fades linearly with how much further the pad must squeeze to reach it.
      const double squeeze = tolerance_cells > 0 ? (closes[std::size_t(r)] - nearest) / tolerance_cells : 0.0;
      contact.area_m2 += covers[std::size_t(r)] * (1.0 - 0.5 * squeeze);
    }
  contact.width_fraction = double(touching) / double(rows);
  return contact;
}

}  // namespace

GraspResult synthesize(const Config& c, const GraspRequest& request, Rng& /*deterministic*/) {
  const StepClock clock;
  GraspResult r;
  std::vector<Vec> pts;
  if (!accept_parallel_jaw_request("grasp_rectangle", request, 3, &pts, &r)) return r;
  const GripperModel& g = *request.gripper;
  const Support s = support_of(request, pts);
  const ObjectImage im = object_image(request, pts, 1);
  std::vector<Vec> view;  // the object's pixels of the depth image, back-projected
  for (int y = 0; y < im.height_px; ++y)
    for (int x = 0; x < im.width_px; ++x)
      if (im.is_object(x, y) && std::isfinite(im.depth(x, y))) view.push_back(im.point(x, y, im.depth(x, y)));
  if (view.size() < 3) view = pts;
  const double pad_w = g.width_m > 0 ? g.width_m : 0.02, pad_t = g.finger_thickness_m;
  const HeightMap m = height_map(view, s, c.cell_m, 0.5 * g.max_opening_m + pad_t + c.cell_m);
  r.diagnostics.add_time("depth_image_gradient", clock.elapsed_s());
  r.diagnostics.values["cells"] = double(m.w) * m.h;
  std::vector<Rect> rects;
  const float threshold = float(c.gradient_threshold);
  for (int y = 0; y < m.h; y += c.position_stride_cells)
    for (int x = 0; x < m.w; x += c.position_stride_cells) {
      if (!m.object[std::size_t(y) * m.w + x]) continue;
      for (int ai = 0; ai < c.angles; ++ai) {
        const double ang = M_PI * ai / c.angles, ux = std::cos(ang), uy = std::sin(ang);
        for (double open = c.opening_step_m; open <= g.max_opening_m + 1e-9; open += c.opening_step_m) {
          // Top between the jaws along the closing line: where the tips stop.
          float top = 0;
          for (double t = -0.5 * open; t <= 0.5 * open; t += m.cell)
            top = std::max(top, m.at(int(std::floor(x + 0.5 + t / m.cell * ux)), int(std::floor(y + 0.5 + t / m.cell * uy))));
          const double tip = std::max(c.table_clearance_m, double(top) - c.bite_m);
          const double oc = open / m.cell, pw = pad_w / m.cell, pt = pad_t / m.cell, tol = c.contact_tolerance_m / m.cell;
          const Contact ea = jaw_contact(m, x + 0.5, y + 0.5, ux, uy, oc, 1, pw, pt, tip, threshold, tol);
          const Contact eb = jaw_contact(m, x + 0.5, y + 0.5, ux, uy, oc, -1, pw, pt, tip, threshold, tol);
          r.diagnostics.count("rectangles");
          if (!ea.free || !eb.free) {  // a jaw lands on the object: try a wider opening
            if (open + c.opening_step_m > g.max_opening_m + 1e-9) r.diagnostics.count("rejected_wider_than_opening");
            continue;
          }
          if (std::min(ea.width_fraction, eb.width_fraction) < c.min_contact_width_fraction) {
            r.diagnostics.count("rejected_contact_width");
          } else if (std::min(ea.area_m2, eb.area_m2) < c.min_contact_area_m2) {
            r.diagnostics.count("rejected_contact_area");
          } else {
            rects.push_back({double(x), double(y), ang, open, ea.area_m2, eb.area_m2, top, tip});
          }
          break;  // the narrowest free opening of this rectangle
        }
      }
    }
  r.diagnostics.add_time("rectangles", clock.elapsed_s());
  std::stable_sort(rects.begin(), rects.end(),
                   [](const Rect& p, const Rect& q) {
                     const double ap = std::min(p.area_a, p.area_b), aq = std::min(q.area_a, q.area_b);
                     return ap != aq ? ap > aq : p.opening < q.opening;  // ties: the narrower opening
                   });
  const Vec up = s.up_camera;
  std::vector<Rect> kept;
  for (const Rect& k : rects) {
    if (int(kept.size()) >= c.max_grasps) break;
    bool dup = false;
    for (const Rect& o : kept)
      dup = dup || (std::hypot(k.cx - o.cx, k.cy - o.cy) * m.cell < c.nms_distance_m &&
                    std::abs(std::remainder(k.angle - o.angle, M_PI)) < c.nms_angle_rad);
    if (dup) continue;
    const double ga = m.a0 + (k.cx + 0.5) * m.cell, gb = m.b0 + (k.cy + 0.5) * m.cell;
    const Vec through = ga * m.a + gb * m.b + (s.base_m + k.top) * up;
    const Vec closing = std::cos(k.angle) * m.a + std::sin(k.angle) * m.b;
    const Vec centre = place_jaw(through, -up, -(s.base_m + k.top), k.top - k.tip, s, g, c.table_clearance_m);
    const Eigen::Isometry3d T_camera_grasp = jaw_frame(centre, -up, closing);
    const double opening = std::min(g.max_opening_m, k.opening);
    // The grid is coarse and the view partial: the open hand must also miss every seen point.
    if (points_in_hand(pts, T_camera_grasp, opening, g) > 0) {
      r.diagnostics.count("rejected_collision");
      continue;
    }
    kept.push_back(k);
    Grasp grasp;
    grasp.T_world_grasp = request.T_world_camera * T_camera_grasp;
    grasp.opening_width_m = opening;
    grasp.score = std::min(k.area_a, k.area_b);
    grasp.synthesizer = "grasp_rectangle";
    grasp.gripper = g.name;
    grasp.metrics = {{"contact_area_min_m2", std::min(k.area_a, k.area_b)}, {"contact_area_sum_m2", k.area_a + k.area_b},
                     {"rectangle_angle_rad", k.angle}, {"rectangle_opening_m", k.opening}, {"object_top_m", k.top}};
    r.grasps.push_back(grasp);
  }
  r.diagnostics.values["rectangles_kept"] = double(rects.size());
  r.diagnostics.add_time("total", clock.elapsed_s());
  if (r.grasps.empty()) {
    r.status = Status::no_result;
    auto n = [&](const char* key) { return std::to_string(std::lround(r.diagnostics.values[key])); };
    r.message = "grasp_rectangle: no rectangle: at " + n("rejected_wider_than_opening") +
                " positions x angles the object exceeds the opening " + std::to_string(g.max_opening_m) + " m, " +
                n("rejected_contact_width") + " touch too little of a pad's width, " + n("rejected_contact_area") +
                " too little area";
  }
  return r;
}

}  // namespace grasp_rectangle
