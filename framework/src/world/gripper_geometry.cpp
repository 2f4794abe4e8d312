#include <graspbench/gripper_geometry.hpp>

#include <algorithm>

namespace graspbench {

double finger_width_m(const GripperModel& g, int side) {
  const double width = g.width_m > 0                          ? g.width_m
                       : g.type == GripperType::parallel_jaw ? std::min(0.02, g.palm_size_m.x())
                                                              : g.palm_size_m.x();
  return g.finger_count == 3 && side == 1 ? 0.5 * width : width;
}

double open_pad_face_m(const GripperModel& g, double opening_width_m) {
  return 0.5 * (opening_width_m > 0 ? std::min(opening_width_m, g.max_opening_m) : g.max_opening_m);
}

Eigen::Vector3d proximal_hinge_G(const GripperModel& g, int side) {
  const double s = side == 0 ? 1.0 : -1.0;
  return {0, s * (0.5 * g.max_opening_m + 0.5 * g.finger_thickness_m), -g.palm_offset_m};
}

std::vector<GripperBox> open_gripper_boxes_G(const GripperModel& g, double opening_width_m) {
  std::vector<GripperBox> boxes;
  boxes.push_back({"palm", Eigen::Vector3d(0, 0, -g.palm_offset_m - 0.5 * g.palm_size_m.z()), g.palm_size_m});
  const double t = g.finger_thickness_m;
  auto link = [&boxes](const Eigen::Vector3d& centre, const Eigen::Vector3d& size) {
    boxes.push_back({"finger_link_" + std::to_string(boxes.size() - 1), centre, size});
  };
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0, w = finger_width_m(g, side);
    if (g.type == GripperType::parallel_jaw) {
      const double face = open_pad_face_m(g, opening_width_m);
      link({0, s * (face + 0.5 * t), -g.palm_offset_m + 0.5 * g.finger_depth_m}, {w, t, g.finger_depth_m});
    } else {
      const Eigen::Vector3d hinge = proximal_hinge_G(g, side);
      link(hinge + Eigen::Vector3d(0, 0, 0.5 * g.proximal_length_m), {w, t, g.proximal_length_m});
      link(hinge + Eigen::Vector3d(0, 0, g.proximal_length_m + 0.5 * g.distal_length_m), {w, t, g.distal_length_m});
    }
  }
  return boxes;
}

}  // namespace graspbench
