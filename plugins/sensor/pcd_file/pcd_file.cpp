// pcd_file sensor: replays one recorded single-view cloud (PCD or PLY, organized or not, NaNs
// kept), read once when the plugin is created so a missing or corrupt file fails before any trial.
#include <graspbench/cloud_io.hpp>
#include <graspbench/config.hpp>
#include <graspbench/error.hpp>
#include <graspbench/sensor.hpp>

namespace graspbench::pcd_file {
namespace {

Eigen::Isometry3d pose_from(const std::vector<double>& xyz_m, const std::vector<double>& rpy_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(xyz_m[0], xyz_m[1], xyz_m[2]);
  T.linear() = rotation_from_rpy(Eigen::Vector3d(rpy_rad[0], rpy_rad[1], rpy_rad[2]));
  return T;
}

struct Config {
  std::string path;
  std::vector<double> T_world_camera_xyz_m = {0, 0, 0};
  std::vector<double> T_world_camera_rpy_rad = {0, 0, 0};
  std::string cloud_frame = "camera";
};

void describe(ParamVisitor& v, Config& c) {
  v.text("path", c.path, {},
         "Cloud file (.pcd or .ply); relative paths are looked up in the working folder, then the data roots.");
  v.list("T_world_camera_xyz_m", c.T_world_camera_xyz_m, "m", "Camera position in the world frame.");
  v.list("T_world_camera_rpy_rad", c.T_world_camera_rpy_rad, "rad",
         "Camera orientation in the world (roll, pitch, yaw; URDF order).");
  v.text("cloud_frame", c.cloud_frame, {"camera", "world"},
         "Frame the file's points are in; world clouds are moved into the camera frame.");
}

class PcdFileSensor final : public Sensor {
 public:
  explicit PcdFileSensor(const Config& c) {
    const auto& xyz = c.T_world_camera_xyz_m;
    const auto& rpy = c.T_world_camera_rpy_rad;
    if (xyz.size() != 3 || rpy.size() != 3) throw Error("T_world_camera_xyz_m and T_world_camera_rpy_rad need 3 values each");
    T_world_camera_ = pose_from(xyz, rpy);
    if (c.path.empty()) return;  // capture() explains that no file was given
    const auto file = resolve_data_path(c.path, {});
    cloud_ = read_cloud(file);
    if (cloud_.count_finite() == 0) throw Error(file.string() + ": the cloud has no finite point");
    if (c.cloud_frame == "world") {
      cloud_ = transform_cloud(cloud_, T_world_camera_.inverse(), "camera");
    }
    cloud_.frame = "camera";
    loaded_ = true;
  }

  SensorFrame capture(const SensorRequest&, Rng&) override {
    SensorFrame frame;
    if (!loaded_) {
      frame.status = Status::invalid_input;
      frame.message = "pcd_file: no cloud file given (set the parameter 'path')";
      return frame;
    }
    frame.cloud_camera = cloud_;
    frame.T_world_camera = T_world_camera_;
    return frame;
  }

 private:
  PointCloud cloud_;
  Eigen::Isometry3d T_world_camera_ = Eigen::Isometry3d::Identity();
  bool loaded_ = false;
};

PluginDescriptor make_descriptor() {
  return describe_plugin(PluginKind::sensor, "pcd_file",
                         "Replays a recorded cloud (PCD or PLY, organized or not) with its camera pose", describe,
                         &create_from_params<PcdFileSensor, Config, describe>);
}

}  // namespace
}  // namespace graspbench::pcd_file

GRASPBENCH_EXPORT_PLUGIN(graspbench::pcd_file::make_descriptor)
