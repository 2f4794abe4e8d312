#pragma once
/// \file gripper_geometry.hpp
/// The open gripper as boxes in the grasp frame G (docs/physics_check.md, "Gripper models"): one
/// definition of the finger widths, the pads' open position, the hinges and the link boxes for
/// every checker (bullet_check builds its multibody from it, wrench_check closes it
/// kinematically), since plugins never include each other.
///
/// Palm: a box of palm_size_m whose face is palm_offset_m behind the grasp centre (along -z_G).
/// Side 0 is the +y_G finger, side 1 the -y_G one. A three-finger hand is modelled in its
/// cylindrical mode as two opposing sides: the pair on side 0, the single finger (half as wide)
/// on side 1.

#include <graspbench/types.hpp>

#include <string>
#include <vector>

namespace graspbench {

/// Finger width along x_G on `side` [m]: width_m, or when 0 the palm's x extent (a parallel
/// jaw's pads at most 2 cm); half of it for a three-finger hand's single finger (side 1).
double finger_width_m(const GripperModel& gripper, int side);

/// |y_G| of a parallel jaw's pad faces before closing [m]: half the grasp's opening_width_m, capped
/// at max_opening_m; half max_opening_m when the opening is 0 (not given).
double open_pad_face_m(const GripperModel& gripper, double opening_width_m);

/// Under-actuated: the proximal hinge of `side` in G [m]: at the palm face, |y_G| = max_opening_m
/// / 2 + finger_thickness_m / 2 (the finger's mid-plane when open); the phalanges hang straight
/// along +z_G from it.
Eigen::Vector3d proximal_hinge_G(const GripperModel& gripper, int side);

/// One axis-aligned box of the open gripper in G.
struct GripperBox {
  std::string name;  ///< palm, finger_link_<i> (side 0 first; pad, or proximal then distal)
  Eigen::Vector3d centre_G = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();    ///< full edge lengths along x_G, y_G, z_G
};

/// The palm, then the links of side 0 and side 1, open: pads at open_pad_face_m(opening_width_m),
/// or straight phalanges from the proximal hinges. No collision margin.
std::vector<GripperBox> open_gripper_boxes_G(const GripperModel& gripper, double opening_width_m);

}  // namespace graspbench
