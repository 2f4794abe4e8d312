// Renders analytic shapes and compares against closed-form geometry (issue 3's correctness tests).
#include <depth_camera/depth_camera.hpp>

#include <graspbench/primitives.hpp>
#include <graspbench/rng.hpp>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace graspbench::depth_camera {
namespace {

/// A camera at the world origin looking along world +z (optical frame = world frame).
Scene empty_scene() {
  Scene s;
  s.name = "test";
  s.cameras.push_back(CameraView{});
  return s;
}

SceneObject placed(const Mesh& mesh, const Eigen::Vector3d& xyz) {
  SceneObject o;
  o.model = make_object("o", mesh, 0.1, 0.5);
  o.T_world_object = Eigen::Translation3d(xyz) * Eigen::Isometry3d::Identity();
  return o;
}

NoiseModel ideal() {
  NoiseModel n;
  n.enabled = false;
  return n;
}

Eigen::Vector3d pixel_ray(const CameraIntrinsics& k, std::uint32_t i, std::uint32_t j) {
  return Eigen::Vector3d((i - k.cx_px) / k.fx_px, (j - k.cy_px) / k.fy_px, 1.0);
}

/// First intersection depth (z) of the pixel's ray with a sphere, or NaN.
double sphere_depth(const Eigen::Vector3d& ray, const Eigen::Vector3d& c, double r) {
  const Eigen::Vector3d d = ray.normalized();
  const double b = d.dot(c), disc = b * b - (c.squaredNorm() - r * r);
  if (disc < 0) return std::nan("");
  return (b - std::sqrt(disc)) * d.z();
}

// The normal draws themselves are the framework's (tests/framework/test_rng.cpp).

TEST(DepthCamera, SphereDepthsMatchAnalyticWithoutNoise) {
  const double r = 0.05;
  const Eigen::Vector3d c(0.02, -0.01, 0.8);
  Scene s = empty_scene();
  s.objects.push_back(placed(make_sphere_mesh(r, 48, 96), c));
  Workspace ws;
  Rng rng = make_rng(1, 0, "t");
  const SensorFrame f = render(s, 0, ideal(), rng, ws);
  ASSERT_EQ(f.status, Status::ok);
  const CameraIntrinsics& k = *f.intrinsics;
  ASSERT_EQ(f.cloud_camera.width, 640u);
  ASSERT_EQ(f.cloud_camera.height, 480u);
  std::size_t inside = 0, valid = 0;
  double error_sum = 0.0;
  for (std::uint32_t j = 0; j < k.height_px; ++j) {
    for (std::uint32_t i = 0; i < k.width_px; ++i) {
      const Eigen::Vector3f& p = f.cloud_camera.points[j * k.width_px + i];
      const double z = sphere_depth(pixel_ray(k, i, j), c, r);
      if (std::isnan(z)) {
        // No point farther than the silhouette allows.
        EXPECT_FALSE(p.allFinite()) << "pixel " << i << "," << j << " outside the silhouette has a point";
        continue;
      }
      ++inside;
      if (!p.allFinite()) continue;  // grazing cutoff at the rim
      ++valid;
      // The mesh is inscribed in the sphere: depths are the analytic ones plus at most the
      // tessellation's sagitta (r (1 - cos(pi/48)) = 0.1 mm) along the normal, i.e. divided by
      // the cosine of the incidence angle along the ray (<= 85 deg: the grazing cutoff).
      const Eigen::Vector3d normal = (p.cast<double>() - c).normalized();
      const double cos_inc = std::abs(normal.dot(pixel_ray(k, i, j).normalized()));
      EXPECT_GE(p.z(), z - 1e-5) << "pixel " << i << "," << j << ": in front of the sphere";
      EXPECT_LE(p.z(), z + 1.1e-4 / std::max(cos_inc, 0.087)) << "pixel " << i << "," << j;
      error_sum += p.z() - z;
      // Back-projection is along the pixel's ray.
      EXPECT_NEAR(p.x(), (i - k.cx_px) / k.fx_px * p.z(), 1e-6);
      // Only the front hemisphere is seen: the outward normal faces the camera.
      EXPECT_LT((p.cast<double>() - c).dot(p.cast<double>()), 1e-6);
    }
  }
  // Silhouette area: a disc of angular radius asin(r/|c|), ~ pi (f r / |c|)^2 pixels.
  const double expected = M_PI * std::pow(k.fx_px * r / c.norm(), 2);
  EXPECT_NEAR(static_cast<double>(inside), expected, 0.03 * expected);
  EXPECT_GT(valid, 0.95 * inside);
  EXPECT_LT(error_sum / valid, 8e-5);  // on average within the facets' sagitta (quads split on a diagonal)
}

TEST(DepthCamera, SphereDepthsWithinNoise) {
  const double r = 0.05;
  const Eigen::Vector3d c(0.0, 0.0, 0.9);
  Scene s = empty_scene();
  s.objects.push_back(placed(make_sphere_mesh(r, 48, 96), c));
  Workspace ws;
  NoiseModel noise;  // defaults: Gaussian + quantisation + grazing dropout
  Rng rng = make_rng(2, 0, "t");
  const SensorFrame f = render(s, 0, noise, rng, ws);
  ASSERT_EQ(f.status, Status::ok);
  const CameraIntrinsics& k = *f.intrinsics;
  const double fb = k.fx_px * noise.baseline_m;
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  for (std::uint32_t j = 0; j < k.height_px; ++j) {
    for (std::uint32_t i = 0; i < k.width_px; ++i) {
      const Eigen::Vector3f& p = f.cloud_camera.points[j * k.width_px + i];
      const double z = sphere_depth(pixel_ray(k, i, j), c, r);
      if (std::isnan(z)) {
        EXPECT_FALSE(p.allFinite());
        continue;
      }
      if (!p.allFinite()) continue;
      const double sigma = noise.sigma_a_m + noise.sigma_b_per_m * z * z;
      const double step = z * z / fb * noise.disparity_step_px;  // depth step of one disparity step
      const double e = p.z() - z;
      EXPECT_LT(std::abs(e), 6 * sigma + step) << "pixel " << i << "," << j;
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  ASSERT_GT(n, 1000u);
  const double zc = c.z() - r;
  const double sigma = noise.sigma_a_m + noise.sigma_b_per_m * zc * zc;
  const double step = zc * zc / fb * noise.disparity_step_px;
  const double expected_rms = std::sqrt(sigma * sigma + step * step / 12.0);
  const double mean = sum / n, rms = std::sqrt(sum2 / n);
  EXPECT_LT(std::abs(mean), 0.2 * expected_rms);
  EXPECT_NEAR(rms, expected_rms, 0.25 * expected_rms);
}

TEST(DepthCamera, BoxFaceSeenHeadOnIsPlanarWithinNoise) {
  Scene s = empty_scene();
  // Box 0.3 x 0.2 x 0.1 m, front face at z = 0.7 m, facing the camera.
  s.objects.push_back(placed(make_box_mesh({0.3, 0.2, 0.1}), {0, 0, 0.75}));
  Workspace ws;
  NoiseModel noise;
  Rng rng = make_rng(3, 0, "t");
  const SensorFrame f = render(s, 0, noise, rng, ws);
  ASSERT_EQ(f.status, Status::ok);
  std::vector<Eigen::Vector3d> pts;
  for (const auto& p : f.cloud_camera.points) {
    if (p.allFinite()) pts.push_back(p.cast<double>());
  }
  // Pixels on the face: (0.3 / 0.7 * fx) x (0.2 / 0.7 * fy).
  const double expected = (0.3 / 0.7 * 570.3) * (0.2 / 0.7 * 570.3);
  EXPECT_NEAR(static_cast<double>(pts.size()), expected, 0.02 * expected);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= pts.size();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  cov /= pts.size();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d normal = es.eigenvectors().col(0);
  const double residual_rms = std::sqrt(es.eigenvalues()(0));
  const double z = 0.7, sigma = noise.sigma_a_m + noise.sigma_b_per_m * z * z;
  const double step = z * z / (570.3 * noise.baseline_m) * noise.disparity_step_px;
  EXPECT_NEAR(mean.z(), 0.7, 5e-4);
  EXPECT_GT(std::abs(normal.z()), std::cos(0.5 * M_PI / 180.0));
  EXPECT_LT(residual_rms, 1.3 * std::sqrt(sigma * sigma + step * step / 12.0));
  EXPECT_GT(residual_rms, 0.5 * sigma);  // the noise is really there
}

TEST(DepthCamera, ObjectBehindAnotherIsNotSeen) {
  Scene s = empty_scene();
  s.objects.push_back(placed(make_box_mesh({0.3, 0.3, 0.05}), {0, 0, 0.6}));   // occluder, front at 0.575
  s.objects.push_back(placed(make_sphere_mesh(0.05), {0.0, 0.0, 1.0}));         // fully behind it
  Workspace ws;
  Rng rng = make_rng(4, 0, "t");
  const SensorFrame f = render(s, 0, NoiseModel{}, rng, ws);
  ASSERT_EQ(f.status, Status::ok);
  std::size_t n = 0;
  for (const auto& p : f.cloud_camera.points) {
    if (!p.allFinite()) continue;
    ++n;
    EXPECT_LT(p.z(), 0.6) << "a point behind the occluder's front face was seen";
  }
  EXPECT_GT(n, 10000u);
  // Half-occluded: shift the sphere so it sticks out on the right; only its visible part shows.
  s.objects[1].T_world_object.translation() = Eigen::Vector3d(0.3, 0.0, 1.0);
  Rng rng2 = make_rng(4, 1, "t");
  const SensorFrame g = render(s, 0, ideal(), rng2, ws);
  const CameraIntrinsics& k = *g.intrinsics;
  std::size_t sphere_points = 0;
  for (std::uint32_t j = 0; j < k.height_px; ++j) {
    for (std::uint32_t i = 0; i < k.width_px; ++i) {
      const Eigen::Vector3f& p = g.cloud_camera.points[j * k.width_px + i];
      if (!p.allFinite() || p.z() < 0.8) continue;
      ++sphere_points;
      // Its ray must pass outside the occluder's front face (x > 0.15 at z = 0.575).
      EXPECT_GT((i - k.cx_px) / k.fx_px * 0.575, 0.15 - 1e-3);
    }
  }
  EXPECT_GT(sphere_points, 100u);
}

TEST(DepthCamera, TransparentPartYieldsNoPointsAndDoesNotOcclude) {
  Scene s = empty_scene();
  // Background wall at 1.2 m; an object whose left half is transparent (a "glass neck").
  s.objects.push_back(placed(make_box_mesh({1.0, 1.0, 0.02}), {0, 0, 1.21}));
  Mesh left = make_box_mesh({0.1, 0.1, 0.1}), right = make_box_mesh({0.1, 0.1, 0.1});
  SceneObject two;
  two.model.name = "jar";
  two.model.parts = {ObjectPart{"body", false}, ObjectPart{"neck", true}};
  for (auto& v : left.vertices_m) v.x() -= 0.05;
  for (auto& v : right.vertices_m) v.x() += 0.05;
  two.model.mesh_object = right;
  two.model.mesh_object.triangle_part.assign(right.triangles.size(), 0);
  const int base = static_cast<int>(right.vertices_m.size());
  for (const auto& v : left.vertices_m) two.model.mesh_object.vertices_m.push_back(v);
  for (const auto& t : left.triangles) {
    two.model.mesh_object.triangles.push_back(t + Eigen::Vector3i::Constant(base));
    two.model.mesh_object.triangle_part.push_back(1);
  }
  two.T_world_object.translation() = Eigen::Vector3d(0, 0, 0.7);
  s.objects.push_back(two);
  Workspace ws;
  Rng rng = make_rng(5, 0, "t");
  const SensorFrame f = render(s, 0, ideal(), rng, ws);
  ASSERT_EQ(f.status, Status::ok);
  EXPECT_EQ(f.diagnostics.values.at("triangles_transparent"), 12.0);
  std::size_t body = 0, wall_behind_neck = 0;
  for (const auto& p : f.cloud_camera.points) {
    if (!p.allFinite()) continue;
    const double x_at_object = p.x() / p.z() * 0.65;  // where the ray crosses the object's front
    const bool in_neck_silhouette = x_at_object > -0.1 + 1e-3 && x_at_object < -1e-3 && std::abs(p.y() / p.z() * 0.65) < 0.05 - 1e-3;
    if (p.z() < 1.0) {
      ++body;
      EXPECT_GT(p.x(), -1e-3) << "a point on the transparent part";
    } else if (in_neck_silhouette) {
      ++wall_behind_neck;
    }
  }
  EXPECT_GT(body, 5000u);
  EXPECT_GT(wall_behind_neck, 5000u);  // seen through the transparent part
}

bool same_bits(const PointCloud& a, const PointCloud& b) {
  return a.points.size() == b.points.size() &&
         std::memcmp(a.points.data(), b.points.data(), a.points.size() * sizeof(Eigen::Vector3f)) == 0;
}

TEST(DepthCamera, SameSeedSameCloudBitForBitOtherSeedOtherNoise) {
  Scene s = empty_scene();
  s.table = Table{};
  s.table->T_world_top.translation() = Eigen::Vector3d(0, 0.1, 0.9);
  s.table->T_world_top.linear() = Eigen::AngleAxisd(M_PI / 2 + 0.6, Eigen::Vector3d::UnitX()).toRotationMatrix();
  s.objects.push_back(placed(make_sphere_mesh(0.05), {0, 0, 0.8}));
  NoiseModel noise;
  noise.dropout_probability = 0.01;
  Workspace ws1, ws2;
  Rng a = make_rng(42, 3, "sensor"), b = make_rng(42, 3, "sensor"), c = make_rng(43, 3, "sensor");
  const SensorFrame fa = render(s, 0, noise, a, ws1);
  const SensorFrame fb = render(s, 0, noise, b, ws2);
  const SensorFrame fc = render(s, 0, noise, c, ws1);
  ASSERT_GT(fa.cloud_camera.count_finite(), 10000u);
  EXPECT_TRUE(same_bits(fa.cloud_camera, fb.cloud_camera));
  EXPECT_FALSE(same_bits(fa.cloud_camera, fc.cloud_camera));
  std::size_t differing = 0;
  for (std::size_t i = 0; i < fa.cloud_camera.size(); ++i) {
    const auto& p = fa.cloud_camera.points[i];
    const auto& q = fc.cloud_camera.points[i];
    if (p.allFinite() && q.allFinite() && p.z() != q.z()) ++differing;
  }
  EXPECT_GT(differing, fa.cloud_camera.count_finite() / 4);
}

TEST(DepthCamera, TableCrossingTheNearPlaneIsClippedNotWrapped) {
  // A camera 0.5 m above a 4 m table looking down at 40 degrees: the table extends behind the
  // camera. Every point must lie on the table plane (world z = 0).
  Scene s;
  s.table = Table{};
  s.table->size_m = {4.0, 4.0};
  CameraView cam;
  const Eigen::Vector3d z = Eigen::Vector3d(1, 0, -std::tan(40 * M_PI / 180)).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  cam.T_world_camera.linear().col(0) = x;
  cam.T_world_camera.linear().col(1) = z.cross(x);
  cam.T_world_camera.linear().col(2) = z;
  cam.T_world_camera.translation() = Eigen::Vector3d(0, 0, 0.5);
  s.cameras.push_back(cam);
  Workspace ws;
  Rng rng = make_rng(6, 0, "t");
  const SensorFrame f = render(s, 0, ideal(), rng, ws);
  ASSERT_EQ(f.status, Status::ok);
  std::size_t n = 0;
  for (const auto& p : f.cloud_camera.points) {
    if (!p.allFinite()) continue;
    ++n;
    const Eigen::Vector3d w = f.T_world_camera * p.cast<double>();
    ASSERT_NEAR(w.z(), 0.0, 1e-5);
  }
  EXPECT_GT(n, 100000u);
}

TEST(DepthCamera, QuantisedDepthsSitOnDisparitySteps) {
  Scene s = empty_scene();
  s.objects.push_back(placed(make_box_mesh({0.4, 0.4, 0.1}), {0, 0, 1.0}));
  NoiseModel noise;
  noise.sigma_a_m = 0.0;
  noise.sigma_b_per_m = 0.0;
  Workspace ws;
  Rng rng = make_rng(7, 0, "t");
  const SensorFrame f = render(s, 0, noise, rng, ws);
  const double fb = 570.3 * noise.baseline_m;
  std::size_t n = 0;
  for (const auto& p : f.cloud_camera.points) {
    if (!p.allFinite()) continue;
    ++n;
    const double steps = fb / p.z() / noise.disparity_step_px;
    EXPECT_NEAR(steps, std::round(steps), 1e-3);
    // Depth of the face is 0.95 m; the nearest step is within half a step (~1.6 mm at 0.95 m).
    EXPECT_NEAR(p.z(), 0.95, 0.5 * 0.95 * 0.95 / fb * noise.disparity_step_px + 1e-6);
  }
  EXPECT_GT(n, 10000u);
}

TEST(DepthCamera, RangeLimitsAndBadCameraIndex) {
  Scene s = empty_scene();
  s.objects.push_back(placed(make_box_mesh({0.2, 0.2, 0.02}), {0, 0, 0.2}));  // closer than 0.35 m
  Workspace ws;
  Rng rng = make_rng(8, 0, "t");
  const SensorFrame f = render(s, 0, ideal(), rng, ws);
  EXPECT_EQ(f.status, Status::ok);
  EXPECT_EQ(f.cloud_camera.count_finite(), 0u);
  const SensorFrame g = render(s, 3, ideal(), rng, ws);
  EXPECT_EQ(g.status, Status::invalid_input);
  EXPECT_NE(g.message.find("camera_index 3"), std::string::npos);
}

TEST(DepthCamera, GrazingSurfacesDropOut) {
  // A plane seen at 80 degrees incidence: inside the dropout ramp, so some but not all points survive;
  // at 89.5 degrees (every in-range ray beyond 88 degrees) none survive.
  for (double deg : {80.0, 89.5}) {
    Scene s = empty_scene();
    SceneObject plane = placed(make_box_mesh({6.0, 6.0, 0.001}), {0, 0, 1.0});  // far end beyond max range
    plane.T_world_object.linear() = Eigen::AngleAxisd(deg * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
    s.objects.push_back(plane);
    Workspace ws;
    Rng rng = make_rng(9, 0, "t");
    const SensorFrame f = render(s, 0, NoiseModel{}, rng, ws);
    const double hit = f.diagnostics.values.at("pixels_hit");
    const double valid = f.diagnostics.values.at("points_valid");
    ASSERT_GT(hit, 1000);
    if (deg < 85) {
      EXPECT_GT(valid, 0.05 * hit);
      EXPECT_LT(valid, 0.95 * hit);
    } else {
      EXPECT_EQ(valid, 0);
    }
  }
}

}  // namespace
}  // namespace graspbench::depth_camera
