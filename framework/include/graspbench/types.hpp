#pragma once
/// \file types.hpp
/// Core value types shared by the host and every plugin.
///
/// Conventions (see docs/architecture.md):
///  - Lengths are metres, angles radians, masses kilograms, times seconds.
///  - Poses are Eigen::Isometry3d named T_<to>_<from>: p_to = T_to_from * p_from.
///  - The camera frame is the optical frame: +z forward along the view, +x right, +y down.
///  - The world frame has +z up; the table top is a horizontal plane.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace graspbench {

using JointVector = Eigen::VectorXd;  ///< joint positions [rad] (or [m] for prismatic joints)

/// A point cloud, organized (height > 1, row-major pixels) or not (height == 1).
/// Invalid points of an organized cloud are NaN in all three coordinates.
struct PointCloud {
  std::vector<Eigen::Vector3f> points;   ///< positions in `frame` [m]
  std::vector<Eigen::Vector3f> normals;  ///< empty, or one unit normal per point (in `frame`)
  std::uint32_t width = 0;               ///< points per row (== size() when unorganized)
  std::uint32_t height = 1;              ///< rows; 1 when unorganized
  std::string frame = "camera";          ///< name of the frame the points are expressed in

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool organized() const { return height > 1; }
  bool has_normals() const { return !normals.empty() && normals.size() == points.size(); }
  /// Number of points whose three coordinates are finite.
  std::size_t count_finite() const;
};

/// Pinhole intrinsics of a depth camera (pixels) and its valid range (metres along +z).
struct CameraIntrinsics {
  std::uint32_t width_px = 640;
  std::uint32_t height_px = 480;
  double fx_px = 570.3;
  double fy_px = 570.3;
  double cx_px = 319.5;
  double cy_px = 239.5;
  double min_range_m = 0.35;
  double max_range_m = 3.5;
};

/// A triangle mesh [m] in its own frame.
struct Mesh {
  std::vector<Eigen::Vector3d> vertices_m;
  std::vector<Eigen::Vector3i> triangles;  ///< vertex indices, counter-clockwise seen from outside
  /// Per triangle: index into ObjectModel::parts (empty means part 0 for all).
  std::vector<int> triangle_part;
};

/// One named part of an object. Transparent parts are invisible to depth sensors
/// (the paper's coffee jar has a transparent neck) but are solid for physics.
struct ObjectPart {
  std::string name;
  bool transparent_to_depth = false;
};

/// A rigid object: geometry in the object frame (origin at the mesh's own origin) and physics.
struct ObjectModel {
  std::string name;
  std::string source_file;  ///< metadata or mesh file it came from (for messages)
  Mesh mesh_object;         ///< all parts merged, in the object frame
  std::vector<ObjectPart> parts{ObjectPart{"body", false}};
  double mass_kg = 0.1;
  double friction = 0.8;  ///< Coulomb coefficient against a coefficient-1 surface
  /// Optional convex decomposition for physics (each piece a convex vertex set, object frame).
  std::vector<std::vector<Eigen::Vector3d>> convex_pieces_object;
};

/// An object placed in the world.
struct SceneObject {
  ObjectModel model;
  Eigen::Isometry3d T_world_object = Eigen::Isometry3d::Identity();
};

/// A static obstacle: an oriented box, or a mesh when `mesh` is set.
struct Obstacle {
  std::string name;
  Eigen::Isometry3d T_world_obstacle = Eigen::Isometry3d::Identity();  ///< box centre / mesh origin
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();                ///< full edge lengths
  std::optional<Mesh> mesh;
};

/// The table: a box whose top face is the support plane.
struct Table {
  Eigen::Isometry3d T_world_top = Eigen::Isometry3d::Identity();  ///< centre of the top face, z up
  Eigen::Vector2d size_m{1.2, 0.8};                               ///< extent along table x, y
  double thickness_m = 0.04;
  double friction = 0.8;
};

/// A camera placed in the world.
struct CameraView {
  std::string name = "camera";
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  CameraIntrinsics intrinsics;
};

/// Everything a trial's world contains.
struct Scene {
  std::string name;
  std::string source_file;
  std::optional<Table> table;
  std::vector<SceneObject> objects;
  std::vector<Obstacle> obstacles;
  std::vector<CameraView> cameras;
  int target_object = 0;  ///< index into objects of the object to grasp
  /// Robot base pose, when the scene places a robot.
  Eigen::Isometry3d T_world_robot_base = Eigen::Isometry3d::Identity();
};

enum class GripperType { under_actuated, parallel_jaw };

/// A gripper, read from configs/grippers/*.yaml (see docs/grippers.md).
///
/// Grasp frame G (origin at the grasp centre): +z_G is the approach direction (from the palm
/// towards the object), +y_G the closing direction (fingers close along ±y_G towards y = 0),
/// x_G = y_G × z_G runs along the finger width. Where the grasp centre sits for each type:
/// docs/writing_plugins.md ("The grasp frame G").
struct GripperModel {
  std::string name;
  std::string source_file;
  GripperType type = GripperType::under_actuated;
  std::string provenance;  ///< where the dimensions come from

  // Fingers (both types).
  int finger_count = 2;
  double width_m = 0.0;                  ///< finger (pad) width along x_G
  double finger_thickness_m = 0.01;      ///< along the closing direction
  double proximal_length_m = 0.0;        ///< under-actuated: proximal phalanx
  double distal_length_m = 0.0;          ///< under-actuated: distal phalanx
  /// Largest distance between the fingers' inner faces across y_G: a parallel jaw's stroke; an
  /// under-actuated hand's one open pose (fingers straight along +z_G).
  double max_opening_m = 0.0;
  double finger_depth_m = 0.0;           ///< parallel jaw: pad length along the approach
  double max_grip_force_n = 40.0;        ///< force (parallel) or equivalent tip force limit

  // Palm / body behind the fingers, a box in the grasp frame.
  Eigen::Vector3d palm_size_m{0.08, 0.08, 0.05};
  double palm_offset_m = 0.0;  ///< distance from the grasp centre back (along -z_G) to the palm face
  double mass_kg = 0.5;

  /// Mount: pose of the grasp frame in the robot's tool flange frame when the grasp is at
  /// its nominal centre (z along the flange's z).
  Eigen::Isometry3d T_flange_grasp = Eigen::Isometry3d::Identity();

  /// The gripper file's `plugins:` mapping (plugin name -> that plugin's own mapping, e.g. the
  /// C-shape radii of `plugins: {cshape: {...}}`), passed through unread: the framework checks
  /// only that each entry is a mapping. A plugin reads its entry strictly with plugin_section()
  /// (gripper.hpp). Null when the file has none.
  std::shared_ptr<const YAML::Node> plugin_sections;
};

/// One grasp proposed by a synthesiser.
struct Grasp {
  Eigen::Isometry3d T_world_grasp = Eigen::Isometry3d::Identity();  ///< grasp frame G (see GripperModel)
  double score = 0.0;             ///< synthesiser-specific; larger is better
  double opening_width_m = 0.0;   ///< finger opening to use before closing
  std::string synthesizer;        ///< plugin name that produced it
  std::string gripper;            ///< gripper name it was computed for
  /// Named metrics (e.g. "sigma_rad", "variance_m", "normal_index"); units in the key suffix.
  std::map<std::string, double> metrics;

  Eigen::Vector3d approach_axis_world() const { return T_world_grasp.linear().col(2); }
  Eigen::Vector3d closing_axis_world() const { return T_world_grasp.linear().col(1); }
  Eigen::Vector3d centre_world() const { return T_world_grasp.translation(); }
};

/// Joint limits of one joint.
struct JointLimit {
  double lower = -M_PI;          ///< [rad] or [m]
  double upper = M_PI;           ///< [rad] or [m]
  double max_velocity = 3.14;    ///< [rad/s] or [m/s]
};

/// A path through joint space, optionally time-parameterised.
struct Trajectory {
  std::vector<JointVector> waypoints;  ///< joint positions
  std::vector<double> times_s;         ///< empty, or one time per waypoint from the start
  /// Joint-space length: sum of Euclidean distances between consecutive waypoints [rad].
  double length() const;
};

}  // namespace graspbench
