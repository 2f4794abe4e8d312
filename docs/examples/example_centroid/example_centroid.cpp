// example_centroid: the smallest useful grasp synthesiser, as a template for your own.
// It approaches the object's centroid along the camera's line of sight and closes across the
// object's thinnest horizontal-ish extent (principal axes of the visible points).
#include <graspbench/grasp_synthesizer.hpp>

#include <Eigen/Eigenvalues>

namespace {

using namespace graspbench;

/// Every number the plugin reads, with its default; the rest of each declaration is in describe().
struct Config {
  double standoff_m = 0.0;
};

// Each parameter declared once: the descriptor's list, the YAML check and `graspbench plugins`
// come from here, and so does the read of the YAML into a Config (create_from_params).
void describe(ParamVisitor& v, Config& c) {
  v.real("standoff_m", c.standoff_m, "m", -0.1, 0.1,
         "Grasp centre offset from the centroid towards the camera (positive = nearer).");
}

class ExampleCentroid final : public GraspSynthesizer {
 public:
  explicit ExampleCentroid(const Config& c) : standoff_m_(c.standoff_m) {}

  GraspResult synthesize(const GraspRequest& request, Rng& /*rng: this algorithm draws nothing*/) override {
    GraspResult result;
    if (!request.object_cloud_camera || !request.gripper) {
      result.status = Status::invalid_input;
      result.message = "no cloud or no gripper in the request";
      return result;
    }
    // Points in the world frame; NaNs skipped.
    std::vector<Eigen::Vector3d> points;
    for (const auto& p : request.object_cloud_camera->points)
      if (p.allFinite()) points.push_back(request.T_world_camera * p.cast<double>());
    if (points.size() < 10) {
      result.status = Status::invalid_input;
      result.message = "fewer than 10 finite points (" + std::to_string(points.size()) + ")";
      return result;
    }
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& p : points) centroid += p;
    centroid /= static_cast<double>(points.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const auto& p : points) covariance += (p - centroid) * (p - centroid).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);

    // Grasp frame (types.hpp): z = approach, y = closing, x = y × z.
    const Eigen::Vector3d z = (centroid - request.T_world_camera.translation()).normalized();
    Eigen::Vector3d y = eig.eigenvectors().col(0);  // least spread: the thinnest direction
    y = (y - y.dot(z) * z);
    if (y.norm() < 1e-6) y = z.unitOrthogonal();
    y.normalize();
    Grasp grasp;
    grasp.T_world_grasp.linear() << y.cross(z), y, z;
    grasp.T_world_grasp.translation() = centroid - standoff_m_ * z;
    grasp.opening_width_m = request.gripper->max_opening_m;  // open fully, then close
    grasp.score = 1.0;
    grasp.synthesizer = "example_centroid";
    result.grasps.push_back(grasp);
    return result;
  }

 private:
  double standoff_m_;
};

PluginDescriptor make_descriptor() {
  return describe_plugin(PluginKind::grasp_synthesizer, "example_centroid",
                         "Example plugin: approach the centroid along the view ray, close across the thinnest axis",
                         describe, &create_from_params<ExampleCentroid, Config, describe>);
}

}  // namespace

GRASPBENCH_EXPORT_PLUGIN(make_descriptor)
