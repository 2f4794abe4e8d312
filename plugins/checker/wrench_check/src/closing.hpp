#pragma once
/// \file closing.hpp
/// Kinematic closing of a gripper model on a triangle mesh that does not move (docs/
/// physics_check.md, "Analytic judge"). Every finger link is a box that is a prism along x_G, and
/// every finger motion (pad translation along y_G, hinge rotation about x_G) stays in the y-z
/// plane, so a link first touches the mesh where its y-z rectangle first touches the projection
/// of the mesh's slab |x| <= width / 2: a vertex entering the rectangle, or a rectangle corner
/// crossing an edge. Both are solved in closed form.

#include "gws.hpp"

#include <graspbench/gripper_geometry.hpp>
#include <graspbench/types.hpp>

#include <memory>
#include <vector>

namespace graspbench::wrench_check {

/// Mesh facts that do not depend on the pose: edges, normals, centre of mass (object frame).
struct MeshFacts {
  std::vector<Eigen::Vector3d> vertex_normals;    ///< area-weighted, unit
  std::vector<Eigen::Vector3d> triangle_normals;  ///< unit
  std::vector<std::array<int, 2>> edges;          ///< unique vertex pairs
  std::vector<Eigen::Vector3d> edge_normals;      ///< mean of the adjacent triangles' normals, unit
  Eigen::Vector3d centre_of_mass_m = Eigen::Vector3d::Zero();  ///< solid of uniform density
  double max_radius_m = 0.0;  ///< largest vertex distance from the centre of mass (GraspIt!'s scale)
};

/// Built once per mesh content and cached in process (bounded).
std::shared_ptr<const MeshFacts> cached_mesh_facts(const Mesh& mesh);
MeshFacts mesh_facts(const Mesh& mesh);

struct ClosingConfig {
  double patch_tolerance_m = 0.001;     ///< features this close behind the first touch join its patch [m]
  double proximal_max_angle_rad = 1.6;  ///< proximal hinge travel [rad]
  double distal_max_angle_rad = 1.6;    ///< distal hinge travel relative to the proximal [rad]
  double min_pad_gap_m = 0.0005;        ///< a parallel pad stops this far from the closing plane [m]
  /// One actuator turns both under-actuated fingers alike (bullet_check's couple_fingers): the
  /// gripper is shifted along y_G until both touch at the same proximal angle.
  bool couple_fingers = true;
};

struct ClosingResult {
  std::vector<Contact> contacts;  ///< in the grasp frame
  /// Final joint positions per side: pad face |y| [m], or proximal, distal [rad].
  std::vector<std::vector<double>> joints;
  double shift_m = 0.0;  ///< coupled fingers: gripper shift along y_G that centres the object [m]
};

/// Closes `gripper` (open as in bullet_check) on the mesh whose vertices are given in the grasp
/// frame G (normals rotated into G too).
ClosingResult close_gripper(const GripperModel& gripper, const Grasp& grasp, const std::vector<Eigen::Vector3d>& vertices_G,
                            const Mesh& mesh, const MeshFacts& facts, const Eigen::Matrix3d& R_G_object,
                            const ClosingConfig& config);

/// An axis-aligned box in the grasp frame.
struct BoxG {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
};

/// Palm and open finger boxes in G (graspbench/gripper_geometry.hpp, bullet_check's model),
/// before closing. The first box is the palm.
std::vector<BoxG> open_gripper_boxes(const GripperModel& gripper, const Grasp& grasp);

/// Separating-axis test of a box and a triangle (Akenine-Moeller); touching counts.
bool box_overlaps_triangle(const BoxG& box, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace graspbench::wrench_check
