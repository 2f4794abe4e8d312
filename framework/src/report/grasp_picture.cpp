// A picture to judge grasps by eye: the object cloud projected through the camera's pinhole model,
// coloured by depth and zoomed onto the object, with the top grasps drawn over it in cairo.
#include <graspbench/error.hpp>
#include <graspbench/grasp_picture.hpp>

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace graspbench {

Eigen::Vector2d GraspPictureView::picture_px(const Eigen::Vector3d& p) const {
  const Eigen::Vector2d image(intrinsics.fx_px * p.x() / p.z() + intrinsics.cx_px,
                              intrinsics.fy_px * p.y() / p.z() + intrinsics.cy_px);
  return centre_picture_px + scale * (image - centre_image_px);
}

Eigen::Vector3d grasp_picture_colour(std::size_t rank) {
  // Warm, saturated colours: none of them occurs in the blue depth ramp of the cloud.
  static const Eigen::Vector3d colours[] = {{0.90, 0.05, 0.05}, {1.00, 0.55, 0.00}, {0.80, 0.10, 0.80},
                                            {0.10, 0.65, 0.10}, {0.55, 0.35, 0.10}, {0.95, 0.85, 0.00}};
  return colours[rank % (sizeof(colours) / sizeof(colours[0]))];
}

Eigen::Vector3d grasp_picture_background() { return {1.0, 1.0, 1.0}; }

namespace {

constexpr double kMinDepthM = 1e-3;  // points closer than this (or behind) cannot be projected

/// Depth ramp: near = light blue, far = dark blue, so shape reads like shading.
Eigen::Vector3d depth_colour(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const Eigen::Vector3d near(0.72, 0.86, 0.97), far(0.05, 0.15, 0.42);
  return near + t * (far - near);
}

/// 3-D outline of what is drawn for one grasp, in the camera frame.
struct GraspShape {
  Eigen::Vector3d centre, arrow_tail, finger_a, finger_b;
  std::vector<Eigen::Vector3d> cshape;  ///< closed C outline (empty without an under-actuated gripper)
};

GraspShape grasp_shape(const Grasp& g, const GripperModel* gripper) {
  const Eigen::Isometry3d& T = g.T_world_grasp;
  const Eigen::Vector3d y = T.linear().col(1), z = T.linear().col(2);
  GraspShape s;
  s.centre = T.translation();
  // The open under-actuated hand, seen along x_G: an annulus from the fingers' inner faces (r1 =
  // max_opening/2) to their outer faces (r2 = r1 + finger thickness), the paper's C-shape (Fig. 2)
  // from the hand's generic dimensions.
  const bool cshape = gripper && gripper->type == GripperType::under_actuated && gripper->max_opening_m > 0 &&
                      gripper->finger_thickness_m > 0;
  const double r1 = cshape ? 0.5 * gripper->max_opening_m : 0.0;
  const double r2 = cshape ? r1 + gripper->finger_thickness_m : 0.0;
  // Arrow from behind the palm side to the centre: long enough to clear the C-shape's back.
  const double arrow_m = cshape ? 1.6 * r2 : std::max(0.06, 0.8 * g.opening_width_m);
  s.arrow_tail = s.centre - arrow_m * z;
  const double half_open = 0.5 * g.opening_width_m;
  s.finger_a = s.centre + half_open * y;
  s.finger_b = s.centre - half_open * y;
  if (cshape) {
    // The C of the paper's Fig. 2 in the plane x_G = 0: the annulus r1..r2 around the centre, open
    // towards +z_G (the object) with a gap |y| < r1. Outline: outer arc from the gap edge round the
    // back (-z_G) to the other gap edge, down the gap edge to the inner circle, inner arc back.
    const double a_out = std::asin(r1 / r2);  // angle from +z_G where the outer circle meets |y| = r1
    const int n = 48;
    auto at = [&](double r, double phi) { return Eigen::Vector3d(s.centre + r * (std::sin(phi) * y + std::cos(phi) * z)); };
    for (int i = 0; i <= n; ++i) s.cshape.push_back(at(r2, a_out + (2 * M_PI - 2 * a_out) * i / n));
    for (int i = 0; i <= n; ++i) s.cshape.push_back(at(r1, 1.5 * M_PI - M_PI * i / n));
  }
  return s;
}

void set_rgb(cairo_t* cr, const Eigen::Vector3d& c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c.x(), c.y(), c.z(), alpha);
}

/// Strokes the polyline through the projected points; segments touching points behind the
/// camera are skipped.
void polyline(cairo_t* cr, const GraspPictureView& v, const std::vector<Eigen::Vector3d>& pts, bool close) {
  bool pen = false;
  for (const auto& p : pts) {
    if (p.z() < kMinDepthM) {
      pen = false;
      continue;
    }
    const Eigen::Vector2d q = v.picture_px(p);
    if (pen) cairo_line_to(cr, q.x(), q.y());
    else cairo_move_to(cr, q.x(), q.y());
    pen = true;
  }
  if (close && pen) cairo_close_path(cr);
}

/// Line in the grasp colour over a white halo, so it reads on dark and light points alike.
void haloed_stroke(cairo_t* cr, const Eigen::Vector3d& colour, double width) {
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_set_line_width(cr, width + 3);
  cairo_stroke_preserve(cr);
  set_rgb(cr, colour);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
}

void draw_grasp(cairo_t* cr, const GraspPictureView& v, const GraspShape& s, const Eigen::Vector3d& colour,
                bool best, std::size_t rank) {
  const double w = best ? 3.5 : 2.0;
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  if (!s.cshape.empty()) {
    polyline(cr, v, s.cshape, true);
    // Only the best C is tinted: several filled Cs over each other hide the object.
    if (best) {
      set_rgb(cr, colour, 0.16);
      cairo_fill_preserve(cr);
    }
    const double dash[] = {6.0, 4.0};
    cairo_set_dash(cr, dash, 2, 0);
    haloed_stroke(cr, colour, best ? 2.0 : 1.2);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  if (s.centre.z() < kMinDepthM) return;
  const Eigen::Vector2d c = v.picture_px(s.centre);
  // Closing axis between the two finger positions (y_G, ±opening/2).
  if (s.finger_a.z() > kMinDepthM && s.finger_b.z() > kMinDepthM) {
    const Eigen::Vector2d a = v.picture_px(s.finger_a), b = v.picture_px(s.finger_b);
    cairo_move_to(cr, a.x(), a.y());
    cairo_line_to(cr, b.x(), b.y());
    haloed_stroke(cr, colour, w * 0.6);
    for (const Eigen::Vector2d& f : {a, b}) {
      cairo_arc(cr, f.x(), f.y(), best ? 6.0 : 4.5, 0, 2 * M_PI);
      set_rgb(cr, colour);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 1, 1, 1);
      cairo_set_line_width(cr, 1.5);
      cairo_stroke(cr);
    }
  }
  // Approach axis (z_G) as an arrow ending at the centre.
  if (s.arrow_tail.z() > kMinDepthM) {
    const Eigen::Vector2d t = v.picture_px(s.arrow_tail);
    const Eigen::Vector2d d = c - t;
    const double len = d.norm();
    if (len > 1.0) {
      const Eigen::Vector2d u = d / len, n(-u.y(), u.x());
      const double head = std::min(best ? 16.0 : 12.0, 0.45 * len);
      const Eigen::Vector2d base = c - head * u;
      cairo_move_to(cr, t.x(), t.y());
      cairo_line_to(cr, base.x(), base.y());
      haloed_stroke(cr, colour, w);
      const Eigen::Vector2d l = base + 0.5 * head * n, r = base - 0.5 * head * n;
      cairo_move_to(cr, c.x(), c.y());
      cairo_line_to(cr, l.x(), l.y());
      cairo_line_to(cr, r.x(), r.y());
      cairo_close_path(cr);
      set_rgb(cr, colour);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 1, 1, 1);
      cairo_set_line_width(cr, 1.0);
      cairo_stroke(cr);
    }
  }
  // Centre dot and rank label.
  cairo_arc(cr, c.x(), c.y(), best ? 5.0 : 3.5, 0, 2 * M_PI);
  set_rgb(cr, colour);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  char label[24];
  std::snprintf(label, sizeof(label), "%zu", rank);
  cairo_set_font_size(cr, best ? 15 : 13);
  cairo_move_to(cr, c.x() + 8, c.y() - 8);
  cairo_text_path(cr, label);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_set_line_width(cr, 3.0);
  cairo_stroke_preserve(cr);
  set_rgb(cr, colour);
  cairo_fill(cr);
}

/// Median distance in the image from a point to its nearest neighbour, over up to 256 evenly
/// picked points (brute force: a few hundred thousand distance tests); at least one pixel.
template <class Project>
double point_spacing_image_px(const std::vector<Eigen::Vector3d>& pts, const Project& image_px) {
  std::vector<Eigen::Vector2d> q;
  q.reserve(pts.size());
  for (const auto& p : pts) q.push_back(image_px(p));
  const std::size_t step = std::max<std::size_t>(1, q.size() / 256);
  std::vector<double> nearest;
  for (std::size_t i = 0; i < q.size(); i += step) {
    double best = INFINITY;
    for (std::size_t j = 0; j < q.size(); ++j) {
      const double d = (q[j] - q[i]).squaredNorm();
      if (j != i && d > 1e-12 && d < best) best = d;
    }
    if (std::isfinite(best)) nearest.push_back(std::sqrt(best));
  }
  if (nearest.empty()) return 1.0;
  std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
  return std::max(1.0, nearest[nearest.size() / 2]);
}

}  // namespace

GraspPictureView draw_grasp_picture(const PointCloud& cloud_camera, const std::vector<Grasp>& grasps_camera,
                                    const GripperModel* gripper, const CameraIntrinsics& intrinsics,
                                    const GraspPictureOptions& options, const std::filesystem::path& png) {
  if (options.width_px < 64 || options.width_px > 8192)
    throw Error("grasp picture: width " + std::to_string(options.width_px) + " px is outside [64, 8192]");
  if (options.height_px != 0 && (options.height_px < 64 || options.height_px > 8192))
    throw Error("grasp picture: height " + std::to_string(options.height_px) + " px is outside [64, 8192]");
  if (!(intrinsics.fx_px > 0) || !(intrinsics.fy_px > 0))
    throw Error("grasp picture: the camera's focal lengths must be positive");

  GraspPictureView view;
  view.intrinsics = intrinsics;
  view.width_px = options.width_px;
  view.height_px = options.height_px != 0
                       ? options.height_px
                       : std::max(64, int(std::lround(double(options.width_px) * intrinsics.height_px /
                                                      std::max<std::uint32_t>(1, intrinsics.width_px))));

  // Points in front of the camera, sorted far to near so nearer points paint over farther ones.
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(cloud_camera.size());
  for (const auto& p : cloud_camera.points)
    if (p.allFinite() && p.z() > kMinDepthM) pts.push_back(p.cast<double>());
  if (pts.empty()) throw Error("grasp picture: the cloud has no finite point in front of the camera (z > 0)");
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.z() > b.z(); });
  const double z_far = pts.front().z(), z_near = pts.back().z();

  const std::size_t shown = std::min(options.top_n, grasps_camera.size());
  std::vector<GraspShape> shapes;
  for (std::size_t i = 0; i < shown; ++i) shapes.push_back(grasp_shape(grasps_camera[i], gripper));

  // Legend: one line per drawn grasp plus a header; it gets its own band at the top so it never
  // covers the object.
  const double font_px = std::clamp(options.width_px / 60.0, 10.0, 20.0);
  const double line_px = 1.45 * font_px;
  const double legend_px = (shown + (options.title.empty() ? 2 : 3)) * line_px + 0.6 * line_px;

  // Fit: the bounding box, in image pixels, of the cloud and the drawn grasps, plus a margin,
  // zoomed (aspect kept) into the area below the legend.
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  auto image_px = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector2d(intrinsics.fx_px * p.x() / p.z() + intrinsics.cx_px,
                           intrinsics.fy_px * p.y() / p.z() + intrinsics.cy_px);
  };
  auto extend = [&](const Eigen::Vector3d& p) {
    if (p.z() < kMinDepthM) return;
    const Eigen::Vector2d q = image_px(p);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  };
  for (const auto& p : pts) extend(p);
  for (const auto& s : shapes) {
    for (const auto& p : {s.centre, s.arrow_tail, s.finger_a, s.finger_b}) extend(p);
    for (const auto& p : s.cshape) extend(p);
  }
  Eigen::Vector2d size = (hi - lo).cwiseMax(Eigen::Vector2d(8, 8));
  size += Eigen::Vector2d::Constant(2 * options.margin * size.maxCoeff());
  const double area_h = std::max(16.0, view.height_px - legend_px);
  view.scale = std::min(view.width_px / size.x(), area_h / size.y());
  view.centre_image_px = 0.5 * (lo + hi);
  view.centre_picture_px = Eigen::Vector2d(0.5 * view.width_px, legend_px + 0.5 * area_h);

  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, view.width_px, view.height_px);
  cairo_t* cr = cairo_create(surface);
  set_rgb(cr, grasp_picture_background());
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  // Each point is a square as large as the typical gap to its neighbour in the image (one camera
  // pixel for a raw depth cloud, more for a down-sampled one), so the surface reads closed.
  const double side = std::clamp(view.scale * 1.2 * point_spacing_image_px(pts, image_px), 1.5, 0.04 * view.width_px);
  const double depth_span = std::max(1e-6, z_far - z_near);
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
  for (const auto& p : pts) {
    const Eigen::Vector2d q = view.picture_px(p);
    set_rgb(cr, depth_colour((p.z() - z_near) / depth_span));
    cairo_rectangle(cr, q.x() - 0.5 * side, q.y() - 0.5 * side, side, side);
    cairo_fill(cr);
  }
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);

  // Worst first so the best grasp ends on top.
  for (std::size_t i = shown; i-- > 0;) draw_grasp(cr, view, shapes[i], grasp_picture_colour(i), i == 0, i);

  // Legend band.
  cairo_set_font_size(cr, font_px);
  double y = 0.3 * line_px;
  auto text = [&](double x, const std::string& s, const Eigen::Vector3d& c) {
    cairo_move_to(cr, x, y + font_px);
    set_rgb(cr, c);
    cairo_show_text(cr, s.c_str());
  };
  const double x0 = 0.6 * font_px;
  if (!options.title.empty()) {
    text(x0, options.title, {0.1, 0.1, 0.1});
    y += line_px;
  }
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), "%zu of %zu grasps shown; depth %.3f m (light) .. %.3f m (dark); %zu points",
                shown, grasps_camera.size(), z_near, z_far, pts.size());
  text(x0, buffer, {0.25, 0.25, 0.25});
  y += line_px;
  text(x0,
       gripper && gripper->type == GripperType::under_actuated
           ? "arrow: approach z_G into the centre; dots: fingers at +-opening/2 along y_G; dashed: C-shape r1, r2"
           : "arrow: approach z_G into the centre; dots: fingers at +-opening/2 along y_G",
       {0.25, 0.25, 0.25});
  y += line_px;
  for (std::size_t i = 0; i < shown; ++i) {
    const Grasp& g = grasps_camera[i];
    set_rgb(cr, grasp_picture_colour(i));
    cairo_rectangle(cr, x0, y + 0.25 * font_px, 1.6 * font_px, 0.75 * font_px);
    cairo_fill(cr);
    std::snprintf(buffer, sizeof(buffer), "rank %zu%s   score %.3f   opening %.0f mm   centre %.3f m deep", i,
                  i == 0 ? " (best)" : "", g.score, 1e3 * g.opening_width_m, g.T_world_grasp.translation().z());
    text(x0 + 2.2 * font_px, buffer, i == 0 ? Eigen::Vector3d(0.0, 0.0, 0.0) : Eigen::Vector3d(0.2, 0.2, 0.2));
    y += line_px;
  }
  cairo_move_to(cr, 0, legend_px - 0.5);
  cairo_line_to(cr, view.width_px, legend_px - 0.5);
  cairo_set_source_rgb(cr, 0.8, 0.8, 0.8);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);

  cairo_surface_flush(surface);
  const cairo_status_t status = cairo_surface_write_to_png(surface, png.string().c_str());
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
    throw Error("grasp picture: cannot write '" + png.string() + "': " + cairo_status_to_string(status));
  return view;
}

}  // namespace graspbench
