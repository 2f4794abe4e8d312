// Plugin entry of the simulated depth camera; the renderer lives in depth_camera_core.
#include <depth_camera/depth_camera.hpp>

#include <graspbench/plugin.hpp>
#include <graspbench/sensor.hpp>

#include <exception>

namespace {

using namespace graspbench;

class DepthCameraSensor final : public Sensor {
 public:
  explicit DepthCameraSensor(const ParamSet& params) : noise_(depth_camera::noise_from_params(params)) {}

  SensorFrame capture(const SensorRequest& request, Rng& rng) override {
    SensorFrame frame;
    if (request.scene == nullptr) {
      frame.status = Status::invalid_input;
      frame.message = "depth_camera: the request has no scene; give the experiment `scenes:` to render";
      return frame;
    }
    try {
      return depth_camera::render(*request.scene, request.camera_index, noise_, rng, workspace_);
    } catch (const std::exception& e) {
      frame.status = Status::error;
      frame.message = std::string("depth_camera: ") + e.what();
    } catch (...) {
      frame.status = Status::error;
      frame.message = "depth_camera: unknown exception";
    }
    return frame;
  }

 private:
  depth_camera::NoiseModel noise_;
  depth_camera::Workspace workspace_;  // z-buffer reused across captures
};

Plugin* create(const ParamSet& params) { return new DepthCameraSensor(params); }

PluginDescriptor make_descriptor() {
  return describe_plugin(
      PluginKind::sensor, "depth_camera",
      "simulated structured-light depth camera (Xtion Pro Live-like): z-buffer render of the scene + seeded noise",
      depth_camera::param_specs(), &create);
}

}  // namespace

GRASPBENCH_EXPORT_PLUGIN(make_descriptor)
