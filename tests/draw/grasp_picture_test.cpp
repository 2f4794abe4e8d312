// The grasp picture: a synthetic tilted patch and one grasp of known pose; the PNG is read back
// and the grasp's colour is looked for where an independent pinhole projection puts it.
#include <graspbench/cloud_io.hpp>
#include <graspbench/error.hpp>
#include <graspbench/grasp_io.hpp>
#include <graspbench/grasp_picture.hpp>
#include <graspbench/scene.hpp>

#include <cairo.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>

namespace graspbench {
namespace {

struct Png {
  std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface{nullptr, cairo_surface_destroy};
  int width() const { return cairo_image_surface_get_width(surface.get()); }
  int height() const { return cairo_image_surface_get_height(surface.get()); }
  /// RGB in 0..1 (the picture is opaque, so premultiplication does not matter).
  Eigen::Vector3d rgb(double x, double y) const {
    const int xi = int(std::lround(x)), yi = int(std::lround(y));
    EXPECT_TRUE(xi >= 0 && yi >= 0 && xi < width() && yi < height()) << x << "," << y;
    const unsigned char* data = cairo_image_surface_get_data(surface.get());
    const int stride = cairo_image_surface_get_stride(surface.get());
    const std::uint32_t p = *reinterpret_cast<const std::uint32_t*>(data + yi * stride + 4 * xi);
    return {((p >> 16) & 0xff) / 255.0, ((p >> 8) & 0xff) / 255.0, (p & 0xff) / 255.0};
  }
};

Png read_png(const std::filesystem::path& file) {
  Png png;
  png.surface.reset(cairo_image_surface_create_from_png(file.string().c_str()));
  EXPECT_EQ(cairo_surface_status(png.surface.get()), CAIRO_STATUS_SUCCESS) << file;
  cairo_surface_flush(png.surface.get());
  return png;
}

/// A 20 x 12 cm patch, 2 mm grid, tilted in depth (0.78 m at the left, 0.82 m at the right).
PointCloud patch() {
  PointCloud c;
  for (int j = 0; j <= 60; ++j)
    for (int i = 0; i <= 100; ++i) {
      const float x = -0.10f + 0.002f * float(i), y = -0.06f + 0.002f * float(j);
      c.points.emplace_back(x, y, 0.80f + 0.2f * x);
    }
  c.width = std::uint32_t(c.points.size());
  return c;
}

/// Centre in the lower-right quarter of the patch (+x right, +y down), approaching along +x,
/// closing along +y; everything drawn stays inside the patch's outline.
Grasp grasp() {
  Grasp g;
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(0, 0, -1);  // x_G = y_G x z_G
  R.col(1) = Eigen::Vector3d(0, 1, 0);   // closing
  R.col(2) = Eigen::Vector3d(1, 0, 0);   // approach
  g.T_world_grasp.linear() = R;
  g.T_world_grasp.translation() = Eigen::Vector3d(0.04, 0.02, 0.808);
  g.opening_width_m = 0.06;
  g.score = 2.5;
  return g;
}

/// Pinhole projection written out here, not taken from the code under test.
Eigen::Vector2d pinhole(const CameraIntrinsics& k, const Eigen::Vector3d& p) {
  return {k.fx_px * p.x() / p.z() + k.cx_px, k.fy_px * p.y() / p.z() + k.cy_px};
}

Eigen::Vector2d to_picture(const GraspPictureView& v, const Eigen::Vector3d& p) {
  return v.centre_picture_px + v.scale * (pinhole(v.intrinsics, p) - v.centre_image_px);
}

void expect_colour(const Eigen::Vector3d& got, const Eigen::Vector3d& want, const char* what) {
  EXPECT_LT((got - want).cwiseAbs().maxCoeff(), 0.08) << what << ": got " << got.transpose() << " want "
                                                      << want.transpose();
}

std::filesystem::path temp_png(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("graspbench_draw_" + name + ".png");
}

TEST(GraspPicture, GraspIsDrawnWhereThePinholeProjectsIt) {
  const CameraIntrinsics k;  // Xtion 640x480, f = 570.3
  const PointCloud cloud = patch();
  const Grasp g = grasp();
  GraspPictureOptions o;
  o.width_px = 400;
  o.height_px = 300;
  o.top_n = 1;
  const auto file = temp_png("one");
  std::filesystem::remove(file);
  const GraspPictureView v = draw_grasp_picture(cloud, {g}, nullptr, k, o, file);
  ASSERT_TRUE(std::filesystem::exists(file));
  const Png png = read_png(file);
  EXPECT_EQ(png.width(), 400);
  EXPECT_EQ(png.height(), 300);

  // The view is a zoom + shift of the image plane onto the patch (fitted to its bounding box,
  // which contains the grasp): the patch's projected box centre sits at the drawing area's centre.
  // A plane quad projects to a quad, so its corners bound the projected patch.
  Eigen::Vector2d box_lo(INFINITY, INFINITY), box_hi(-INFINITY, -INFINITY);
  for (double x : {-0.10, 0.10})
    for (double y : {-0.06, 0.06}) {
      const Eigen::Vector2d q = pinhole(k, {x, y, 0.80 + 0.2 * x});
      box_lo = box_lo.cwiseMin(q);
      box_hi = box_hi.cwiseMax(q);
    }
  EXPECT_NEAR(v.centre_image_px.x(), 0.5 * (box_lo.x() + box_hi.x()), 0.5);
  EXPECT_NEAR(v.centre_image_px.y(), 0.5 * (box_lo.y() + box_hi.y()), 0.5);
  EXPECT_NEAR(v.centre_picture_px.x(), 200, 1e-9);
  EXPECT_GT(v.scale, 0.5);  // zoomed in: the patch spans ~145 image px, the picture 400

  const Eigen::Vector3d red = grasp_picture_colour(0);
  const Eigen::Vector3d centre = g.T_world_grasp.translation();
  const Eigen::Vector3d approach = g.T_world_grasp.linear().col(2), closing = g.T_world_grasp.linear().col(1);
  const Eigen::Vector2d c = to_picture(v, centre);
  // Lower right of the drawing area, as +x right / +y down demands.
  EXPECT_GT(c.x(), v.centre_picture_px.x() + 20);
  EXPECT_GT(c.y(), v.centre_picture_px.y() + 10);
  expect_colour(png.rgb(c.x(), c.y()), red, "grasp centre");
  // The approach arrow's shaft, a third of the way from the centre back to its tail (-z_G).
  const Eigen::Vector2d shaft = to_picture(v, centre - 0.02 * approach);
  EXPECT_LT(shaft.x(), c.x() - 10);  // the arrow comes from the left: approach is +x
  expect_colour(png.rgb(shaft.x(), shaft.y()), red, "approach arrow");
  // Both fingers at +-opening/2 along y_G.
  for (double s : {-1.0, 1.0}) {
    const Eigen::Vector2d f = to_picture(v, centre + s * 0.5 * g.opening_width_m * closing);
    expect_colour(png.rgb(f.x(), f.y()), red, "finger");
  }
  // Cloud elsewhere: the depth ramp (blue), not the grasp colour and not the background.
  const Eigen::Vector2d far_point = to_picture(v, {-0.08, -0.04, 0.784});
  const Eigen::Vector3d blue = png.rgb(far_point.x(), far_point.y());
  EXPECT_GT(blue.z(), blue.x() + 0.15) << blue.transpose();
  // A corner far from everything is background.
  expect_colour(png.rgb(397, 297), grasp_picture_background(), "corner");
  expect_colour(png.rgb(3, 297), grasp_picture_background(), "corner");
  std::filesystem::remove(file);
}

TEST(GraspPicture, CShapeOutlineOfAnUnderActuatedGripper) {
  const CameraIntrinsics k;
  GripperModel gripper;
  gripper.type = GripperType::under_actuated;
  gripper.max_opening_m = 0.06;      // r1 = 0.03: the fingers' inner faces
  gripper.finger_thickness_m = 0.02;  // r2 = 0.05: their outer faces
  const Grasp g = grasp();
  GraspPictureOptions o;
  o.width_px = 400;
  o.top_n = 1;
  const auto plain = temp_png("plain"), with_c = temp_png("cshape");
  const GraspPictureView v0 = draw_grasp_picture(patch(), {g}, nullptr, k, o, plain);
  const GraspPictureView v1 = draw_grasp_picture(patch(), {g}, &gripper, k, o, with_c);
  EXPECT_EQ(read_png(with_c).height(), 300);  // default height: width x 480/640
  // A point inside the C (between r1 and r2, behind the centre and below it) is tinted red; the
  // gap in front of the centre (+z_G, the object side) is not.
  const Eigen::Vector3d centre = g.T_world_grasp.translation();
  const Eigen::Vector3d y = g.T_world_grasp.linear().col(1), z = g.T_world_grasp.linear().col(2);
  const Eigen::Vector3d in_c = centre + 0.04 * (std::sin(-2.2) * y + std::cos(-2.2) * z);
  const Eigen::Vector3d in_gap = centre + 0.04 * z + 0.008 * y;
  const Eigen::Vector2d a0 = to_picture(v0, in_c), a1 = to_picture(v1, in_c);
  const Eigen::Vector3d before = read_png(plain).rgb(a0.x(), a0.y()), after = read_png(with_c).rgb(a1.x(), a1.y());
  EXPECT_GT(after.x(), before.x() + 0.08) << before.transpose() << " -> " << after.transpose();
  const Eigen::Vector2d b0 = to_picture(v0, in_gap), b1 = to_picture(v1, in_gap);
  const Eigen::Vector3d gap0 = read_png(plain).rgb(b0.x(), b0.y()), gap1 = read_png(with_c).rgb(b1.x(), b1.y());
  EXPECT_LT(gap1.x(), gap1.z()) << "the gap shows the cloud: " << gap1.transpose() << " (plain " << gap0.transpose() << ")";
  std::filesystem::remove(plain);
  std::filesystem::remove(with_c);
}

TEST(GraspPicture, CloudWithNothingInFrontOfTheCameraIsAnError) {
  PointCloud behind;
  behind.points = {Eigen::Vector3f(0, 0, -1), Eigen::Vector3f(NAN, NAN, NAN)};
  behind.width = 2;
  EXPECT_THROW(draw_grasp_picture(behind, {}, nullptr, CameraIntrinsics{}, {}, temp_png("none")), Error);
}

// `graspbench draw` on a grasps.json whose world frame is not the camera's: the command must
// bring cloud and grasps into the camera frame, giving the picture of the camera-frame inputs.
TEST(DrawCommand, WorldFrameGraspsFileDrawsLikeTheCameraFrameInputs) {
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  T_world_camera.linear() = Eigen::AngleAxisd(2.0, Eigen::Vector3d(0.3, -1.0, 0.5).normalized()).toRotationMatrix();
  T_world_camera.translation() = Eigen::Vector3d(0.4, -0.2, 1.1);
  const PointCloud cloud_camera = patch();
  const Grasp g_camera = grasp();
  const auto dir = std::filesystem::temp_directory_path();
  const auto cloud_file = dir / "graspbench_draw_world.pcd", json = dir / "graspbench_draw_world.json";
  write_cloud(cloud_file, transform_cloud(cloud_camera, T_world_camera, "world"));
  GraspFile file;
  file.synthesizer = "test";
  file.T_world_camera = T_world_camera;
  file.cloud_file = cloud_file;
  file.cloud_points = cloud_camera.size();
  file.result.status = Status::ok;
  Grasp g_world = g_camera;
  g_world.T_world_grasp = T_world_camera * g_camera.T_world_grasp;
  file.result.grasps = {g_world};
  write_grasp_file(json, file);

  const auto from_cli = temp_png("cli"), direct = temp_png("direct");
  const std::string cmd = std::string(GRASPBENCH_BINARY_DIR) + "/bin/graspbench draw --grasps " + json.string() +
                          " --out " + from_cli.string() + " --top 1 --width 400 --height 300 --intrinsics " +
                          GRASPBENCH_SOURCE_DIR + "/configs/cameras/xtion_pro_live.yaml > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  GraspPictureOptions o;
  o.width_px = 400;
  o.height_px = 300;
  o.top_n = 1;
  o.title = "same legend height";
  const CameraIntrinsics k = load_camera_intrinsics(std::string(GRASPBENCH_SOURCE_DIR) + "/configs/cameras/xtion_pro_live.yaml");
  const GraspPictureView v = draw_grasp_picture(cloud_camera, {g_camera}, nullptr, k, o, direct);
  const Png a = read_png(from_cli), b = read_png(direct);
  ASSERT_EQ(a.width(), 400);
  ASSERT_EQ(a.height(), 300);
  const Eigen::Vector2d c = to_picture(v, g_camera.T_world_grasp.translation());
  expect_colour(a.rgb(c.x(), c.y()), grasp_picture_colour(0), "grasp centre drawn by the command");
  // Below the legend (whose title names the files) the pictures agree up to float rounding of the
  // round trip through the world frame.
  int differ = 0, total = 0;
  for (int y = int(v.centre_picture_px.y() - 0.3 * 300); y < 300; ++y)
    for (int x = 0; x < 400; ++x, ++total)
      if ((a.rgb(x, y) - b.rgb(x, y)).cwiseAbs().maxCoeff() > 0.05) ++differ;
  EXPECT_LT(differ, total / 100) << differ << " of " << total << " pixels differ";
  for (const auto& f : {cloud_file, json, from_cli, direct}) std::filesystem::remove(f);
}

}  // namespace
}  // namespace graspbench
