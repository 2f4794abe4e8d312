// Z-buffer rendering of a Scene and the structured-light noise model (docs/depth_camera.md).
#include <depth_camera/depth_camera.hpp>

#include <graspbench/error.hpp>
#include <graspbench/params.hpp>
#include <graspbench/rng.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>

namespace graspbench::depth_camera {
namespace {

constexpr double kNearPlaneM = 1e-3;  // clip plane; anything closer than min range gives no point anyway
constexpr float kInf = std::numeric_limits<float>::infinity();
const float kNaN = std::numeric_limits<float>::quiet_NaN();

/// Rasterises triangles given in the camera frame into the workspace's z-buffer.
class Rasterizer {
 public:
  Rasterizer(const CameraIntrinsics& k, Workspace& ws) : k_(k), ws_(ws) {
    w_ = static_cast<int>(k.width_px);
    h_ = static_cast<int>(k.height_px);
  }

  /// One triangle (camera frame, metres). Triangles crossing the near plane are clipped.
  void triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const bool ia = a.z() >= kNearPlaneM, ib = b.z() >= kNearPlaneM, ic = c.z() >= kNearPlaneM;
    if (!ia && !ib && !ic) return;
    Eigen::Vector3d n = (b - a).cross(c - a);
    const double len = n.norm();
    if (!(len > 0.0)) return;
    const int id = static_cast<int>(ws_.normals_camera.size());
    ws_.normals_camera.push_back((n / len).cast<float>());
    if (ia && ib && ic) {
      draw(a, b, c, id);
      return;
    }
    // Sutherland-Hodgman against z = near: at most a quadrilateral, drawn as a fan.
    const Eigen::Vector3d v[3] = {a, b, c};
    Eigen::Vector3d poly[4];
    int m = 0;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d& p = v[i];
      const Eigen::Vector3d& q = v[(i + 1) % 3];
      const bool pin = p.z() >= kNearPlaneM, qin = q.z() >= kNearPlaneM;
      if (pin) poly[m++] = p;
      if (pin != qin) poly[m++] = p + (kNearPlaneM - p.z()) / (q.z() - p.z()) * (q - p);
    }
    for (int i = 1; i + 1 < m; ++i) draw(poly[0], poly[i], poly[i + 1], id);
  }

 private:
  void draw(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, int id) {
    // Pixel (i, j) has its centre at image coordinates (i, j): u = fx x / z + cx.
    double x[3], y[3], iz[3];
    const Eigen::Vector3d* p[3] = {&p0, &p1, &p2};
    for (int k = 0; k < 3; ++k) {
      iz[k] = 1.0 / p[k]->z();
      x[k] = k_.fx_px * p[k]->x() * iz[k] + k_.cx_px;
      y[k] = k_.fy_px * p[k]->y() * iz[k] + k_.cy_px;
    }
    double area = (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
    if (area < 0) {
      std::swap(x[1], x[2]);
      std::swap(y[1], y[2]);
      std::swap(iz[1], iz[2]);
      area = -area;
    }
    if (!(area > 1e-12)) return;  // edge-on: covers no pixel centre
    const int xmin = std::max(0, static_cast<int>(std::ceil(std::min({x[0], x[1], x[2]}))));
    const int xmax = std::min(w_ - 1, static_cast<int>(std::floor(std::max({x[0], x[1], x[2]}))));
    const int ymin = std::max(0, static_cast<int>(std::ceil(std::min({y[0], y[1], y[2]}))));
    const int ymax = std::min(h_ - 1, static_cast<int>(std::floor(std::max({y[0], y[1], y[2]}))));
    if (xmin > xmax || ymin > ymax) return;
    // Edge functions w_k (k opposite vertex k), linear in (i, j); 1/z is linear in screen space
    // for a planar triangle, so interpolating it gives the exact depth of the plane.
    const double inv_area = 1.0 / area;
    double ex[3], ey[3], e0[3];  // w_k(i, j) = ex*i + ey*j + e0
    for (int k = 0; k < 3; ++k) {
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      ex[k] = -(y[b] - y[a]);
      ey[k] = x[b] - x[a];
      e0[k] = -(ex[k] * x[a] + ey[k] * y[a]);
    }
    const double zx = (ex[0] * iz[0] + ex[1] * iz[1] + ex[2] * iz[2]) * inv_area;
    const double zy = (ey[0] * iz[0] + ey[1] * iz[1] + ey[2] * iz[2]) * inv_area;
    const double z0 = (e0[0] * iz[0] + e0[1] * iz[1] + e0[2] * iz[2]) * inv_area;
    const double eps = -1e-9 * area;  // a pixel on a shared edge is drawn by both (z-test decides)
    float* depth = ws_.depth_m.data();
    int* tri = ws_.triangle.data();
    for (int j = ymin; j <= ymax; ++j) {
      double w0 = ex[0] * xmin + ey[0] * j + e0[0];
      double w1 = ex[1] * xmin + ey[1] * j + e0[1];
      double w2 = ex[2] * xmin + ey[2] * j + e0[2];
      double izr = zx * xmin + zy * j + z0;
      const std::size_t row = static_cast<std::size_t>(j) * w_;
      for (int i = xmin; i <= xmax; ++i) {
        if (w0 >= eps && w1 >= eps && w2 >= eps && izr > 0.0) {
          const float z = static_cast<float>(1.0 / izr);
          if (z < depth[row + i]) {
            depth[row + i] = z;
            tri[row + i] = id;
          }
        }
        w0 += ex[0];
        w1 += ex[1];
        w2 += ex[2];
        izr += zx;
      }
    }
  }

  const CameraIntrinsics& k_;
  Workspace& ws_;
  int w_ = 0, h_ = 0;
};

/// Draws a mesh placed at T_camera_mesh; triangles of transparent parts are skipped.
void draw_mesh(Rasterizer& r, Workspace& ws, const Mesh& mesh, const Eigen::Isometry3d& T_camera_mesh,
               const std::vector<ObjectPart>* parts, RenderStats* stats) {
  ws.vertices_camera.resize(mesh.vertices_m.size());
  for (std::size_t i = 0; i < mesh.vertices_m.size(); ++i) ws.vertices_camera[i] = T_camera_mesh * mesh.vertices_m[i];
  const bool has_parts = parts && mesh.triangle_part.size() == mesh.triangles.size();
  const int n = static_cast<int>(ws.vertices_camera.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (has_parts) {
      const int part = mesh.triangle_part[t];
      if (part >= 0 && part < static_cast<int>(parts->size()) && (*parts)[part].transparent_to_depth) {
        ++stats->triangles_transparent;
        continue;
      }
    }
    const Eigen::Vector3i& f = mesh.triangles[t];
    if (f.minCoeff() < 0 || f.maxCoeff() >= n) throw Error("mesh triangle index out of range");
    ++stats->triangles_in;
    r.triangle(ws.vertices_camera[f[0]], ws.vertices_camera[f[1]], ws.vertices_camera[f[2]]);
  }
}

void draw_box(Rasterizer& r, Workspace& ws, const Eigen::Vector3d& size, const Eigen::Isometry3d& T_camera_box,
              RenderStats* stats) {
  static const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  Eigen::Vector3d v[8];
  const Eigen::Vector3d h = 0.5 * size;
  for (int i = 0; i < 8; ++i) {
    v[i] = T_camera_box * Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  }
  (void)ws;
  for (const auto& f : faces) {
    stats->triangles_in += 2;
    r.triangle(v[f[0]], v[f[1]], v[f[2]]);
    r.triangle(v[f[0]], v[f[2]], v[f[3]]);
  }
}

}  // namespace

void rasterize(const Scene& scene, const CameraView& camera, Workspace& ws, RenderStats* stats) {
  const CameraIntrinsics& k = camera.intrinsics;
  const std::size_t pixels = static_cast<std::size_t>(k.width_px) * k.height_px;
  ws.depth_m.assign(pixels, kInf);
  ws.triangle.assign(pixels, -1);
  ws.normals_camera.clear();
  Rasterizer r(k, ws);
  const Eigen::Isometry3d T_camera_world = camera.T_world_camera.inverse();
  if (scene.table) {
    // The table is a box whose top face is the support plane (types.hpp: Table).
    const Table& t = *scene.table;
    Eigen::Isometry3d T_top_box = Eigen::Isometry3d::Identity();
    T_top_box.translation().z() = -0.5 * t.thickness_m;
    draw_box(r, ws, Eigen::Vector3d(t.size_m.x(), t.size_m.y(), t.thickness_m), T_camera_world * t.T_world_top * T_top_box,
             stats);
  }
  for (const auto& o : scene.obstacles) {
    const Eigen::Isometry3d T = T_camera_world * o.T_world_obstacle;
    if (o.mesh) {
      draw_mesh(r, ws, *o.mesh, T, nullptr, stats);
    } else {
      draw_box(r, ws, o.box_size_m, T, stats);
    }
  }
  for (const auto& o : scene.objects) {
    draw_mesh(r, ws, o.model.mesh_object, T_camera_world * o.T_world_object, &o.model.parts, stats);
  }
}

SensorFrame render(const Scene& scene, int camera_index, const NoiseModel& noise, Rng& rng, Workspace& ws) {
  SensorFrame frame;
  if (camera_index < 0 || camera_index >= static_cast<int>(scene.cameras.size())) {
    frame.status = Status::invalid_input;
    frame.message = "depth_camera: camera_index " + std::to_string(camera_index) + " but scene '" + scene.name +
                    "' has " + std::to_string(scene.cameras.size()) + " camera(s)";
    return frame;
  }
  const CameraView& camera = scene.cameras[camera_index];
  const CameraIntrinsics& k = camera.intrinsics;
  if (k.width_px == 0 || k.height_px == 0 || !(k.fx_px > 0) || !(k.fy_px > 0)) {
    frame.status = Status::invalid_input;
    frame.message = "depth_camera: camera '" + camera.name + "' has invalid intrinsics (" + std::to_string(k.width_px) +
                    "x" + std::to_string(k.height_px) + ", fx " + std::to_string(k.fx_px) + ", fy " +
                    std::to_string(k.fy_px) + ")";
    return frame;
  }
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  RenderStats stats;
  rasterize(scene, camera, ws, &stats);
  const auto t1 = clock::now();

  PointCloud& cloud = frame.cloud_camera;
  cloud.frame = "camera";
  cloud.width = k.width_px;
  cloud.height = k.height_px;
  cloud.points.assign(static_cast<std::size_t>(k.width_px) * k.height_px, Eigen::Vector3f::Constant(kNaN));

  const double fb = k.fx_px * noise.baseline_m;  // disparity [px] = fb / z
  const bool quantise = noise.enabled && noise.disparity_step_px > 0.0 && noise.baseline_m > 0.0;
  const double steps_per_inv_m = quantise ? fb / noise.disparity_step_px : 0.0;  // disparity steps = this / z
  const double cos_start = std::cos(noise.grazing_start_rad);
  const double cos_max = std::cos(noise.grazing_max_rad);
  const double cos_start2 = cos_start * cos_start, cos_max2 = cos_max * cos_max;
  const double inv_fx = 1.0 / k.fx_px, inv_fy = 1.0 / k.fy_px;
  for (std::uint32_t j = 0; j < k.height_px; ++j) {
    const double yr = (j - k.cy_px) * inv_fy;
    for (std::uint32_t i = 0; i < k.width_px; ++i) {
      const std::size_t idx = static_cast<std::size_t>(j) * k.width_px + i;
      const int tri = ws.triangle[idx];
      if (tri < 0) continue;
      ++stats.pixels_hit;
      double z = ws.depth_m[idx];
      const double xr = (i - k.cx_px) * inv_fx;
      // Incidence: angle between the pixel's ray (xr, yr, 1) and the surface normal, compared
      // through squared cosines so the common case needs no sqrt.
      const Eigen::Vector3f& n = ws.normals_camera[tri];
      const double dot = n.x() * xr + n.y() * yr + n.z();
      const double ray2 = xr * xr + yr * yr + 1.0;
      const double cos2 = dot * dot / ray2;
      if (cos2 <= cos_max2) {
        ++stats.dropped_grazing;
        continue;
      }
      if (noise.enabled) {
        if (cos2 < cos_start2) {
          // Linear ramp in angle between grazing_start and grazing_max.
          const double angle = std::acos(std::sqrt(cos2));
          const double p = (angle - noise.grazing_start_rad) / (noise.grazing_max_rad - noise.grazing_start_rad);
          if (uniform01(rng) < p) {
            ++stats.dropped_grazing;
            continue;
          }
        }
        if (noise.dropout_probability > 0.0 && uniform01(rng) < noise.dropout_probability) {
          ++stats.dropped_random;
          continue;
        }
        z += (noise.sigma_a_m + noise.sigma_b_per_m * z * z) * standard_normal(rng);
        if (quantise && z > 0.0) {
          // Round the disparity to whole steps (positive: +0.5 and truncate is round-half-up).
          const double steps = static_cast<double>(static_cast<long long>(steps_per_inv_m / z + 0.5));
          z = steps > 0.0 ? steps_per_inv_m / steps : std::numeric_limits<double>::infinity();
        }
      }
      if (!(z >= k.min_range_m && z <= k.max_range_m)) {
        ++stats.dropped_range;
        continue;
      }
      cloud.points[idx] = Eigen::Vector3f(static_cast<float>(xr * z), static_cast<float>(yr * z), static_cast<float>(z));
      ++stats.points_valid;
    }
  }
  const auto t2 = clock::now();

  frame.status = Status::ok;
  frame.T_world_camera = camera.T_world_camera;
  frame.intrinsics = k;
  auto& d = frame.diagnostics;
  d.values["triangles"] = static_cast<double>(stats.triangles_in);
  d.values["triangles_transparent"] = static_cast<double>(stats.triangles_transparent);
  d.values["pixels_hit"] = static_cast<double>(stats.pixels_hit);
  d.values["points_valid"] = static_cast<double>(stats.points_valid);
  d.values["dropped_grazing"] = static_cast<double>(stats.dropped_grazing);
  d.values["dropped_range"] = static_cast<double>(stats.dropped_range);
  d.values["dropped_random"] = static_cast<double>(stats.dropped_random);
  d.add_time("rasterize", std::chrono::duration<double>(t1 - t0).count());
  d.add_time("noise", std::chrono::duration<double>(t2 - t1).count());
  if (stats.points_valid == 0) frame.message = "no surface in range";
  return frame;
}

namespace {
// Every parameter once; the default is NoiseModel's initialiser.
void describe(ParamVisitor& v, NoiseModel& n) {
  v.boolean("noise_enabled", n.enabled,
            "false renders ideal depths (no Gaussian noise, quantisation or random dropout); the hard "
            "grazing-angle cutoff, the range limits and transparency still apply");
  v.real("sigma_a_m", n.sigma_a_m, "m", 0.0, 0.1,
         "constant term of the axial noise sigma(z) = a + b z^2 (fit of Nguyen et al. 2012, Kinect v1: "
         "1.2 mm + 1.9 mm (z - 0.4 m)^2 / m^2 over 0.5-1.5 m)");
  v.real("sigma_b_per_m", n.sigma_b_per_m, "1/m", 0.0, 0.1,
         "quadratic term b of the axial noise sigma(z) = a + b z^2 (fit of Nguyen et al. 2012)");
  v.real("baseline_m", n.baseline_m, "m", 0.0, 1.0,
         "projector-camera baseline for disparity quantisation (Xtion Pro Live / Kinect v1: 75 mm)");
  v.real("disparity_step_px", n.disparity_step_px, "px", 0.0, 10.0,
         "disparity quantisation step (1/8 px sub-pixel disparity of PrimeSense sensors); 0 disables");
  v.real("grazing_start_rad", n.grazing_start_rad, "rad", 0.0, M_PI / 2,
         "incidence angle where grazing dropout starts, ramping linearly to certain (70 deg)");
  v.real("grazing_max_rad", n.grazing_max_rad, "rad", 0.0, M_PI / 2,
         "incidence angle beyond which no point returns (85 deg)");
  v.real("dropout_probability", n.dropout_probability, "", 0.0, 1.0,
         "probability that any valid pixel drops out (speckle, absorption); 0 by default");
}
}  // namespace

std::vector<ParamSpec> param_specs() { return graspbench::param_specs(describe); }

NoiseModel noise_from_params(const ParamSet& params) {
  const NoiseModel n = read_config(describe, params);
  if (n.grazing_max_rad < n.grazing_start_rad) {
    throw Error("depth_camera: grazing_max_rad (" + std::to_string(n.grazing_max_rad) +
                ") must not be less than grazing_start_rad (" + std::to_string(n.grazing_start_rad) + ")");
  }
  return n;
}

}  // namespace graspbench::depth_camera
