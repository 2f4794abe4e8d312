// A grasp synthesiser that fails on purpose, to test that the runner survives it:
// mode segfault | abort | hang | throw | ok (ok returns one grasp at the cloud's centroid), and
// results the host must refuse: ok_empty (ok, no grasp), nan_pose, skewed_rotation,
// negative_opening.
#include <graspbench/grasp_synthesizer.hpp>
#include <graspbench/rng.hpp>

#include <cmath>

#include <csignal>
#include <stdexcept>
#include <thread>

namespace {

class Misbehaving final : public graspbench::GraspSynthesizer {
 public:
  explicit Misbehaving(std::string mode) : mode_(std::move(mode)) {}
  graspbench::GraspResult synthesize(const graspbench::GraspRequest& request, graspbench::Rng& rng) override {
    if (mode_ == "segfault") std::raise(SIGSEGV);
    if (mode_ == "abort") std::abort();
    if (mode_ == "hang") std::this_thread::sleep_for(std::chrono::hours(1));
    if (mode_ == "throw") throw std::runtime_error("misbehaving_synthesizer was told to throw");
    graspbench::GraspResult result;
    if (mode_ == "ok_empty") return result;
    if (!request.object_cloud_camera || request.object_cloud_camera->count_finite() == 0) {
      result.status = graspbench::Status::invalid_input;
      result.message = "empty cloud";
      return result;
    }
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    int n = 0;
    for (const auto& p : request.object_cloud_camera->points)
      if (p.allFinite()) centroid += p.cast<double>(), ++n;
    graspbench::Grasp g;
    g.T_world_grasp.translation() = request.T_world_camera * (centroid / n);
    g.score = graspbench::uniform01(rng);  // seeded: same seed, same score
    g.opening_width_m = 0.05;
    if (mode_ == "nan_pose") g.T_world_grasp.translation().x() = std::nan("");
    if (mode_ == "skewed_rotation") g.T_world_grasp.linear()(0, 1) = 0.3;
    if (mode_ == "negative_opening") g.opening_width_m = -0.01;
    result.grasps.push_back(g);
    return result;
  }

 private:
  std::string mode_;
};

struct Config {
  std::string mode = "ok";
};

void describe(graspbench::ParamVisitor& v, Config& c) {
  v.text("mode", c.mode, {"ok", "segfault", "abort", "hang", "throw", "ok_empty", "nan_pose", "skewed_rotation", "negative_opening"}, "How to misbehave.");
}

graspbench::Plugin* create(const graspbench::ParamSet& p) {
  return new Misbehaving(graspbench::read_config(describe, p).mode);
}

graspbench::PluginDescriptor make_descriptor() {
  return graspbench::describe_plugin(graspbench::PluginKind::grasp_synthesizer, "misbehaving_synthesizer",
                                     "Test plugin that segfaults, aborts, hangs or throws on demand", describe,
                                     &create);
}

}  // namespace

GRASPBENCH_EXPORT_PLUGIN(make_descriptor)
