#pragma once
/// \file convex_decomposition.hpp
/// Convex pieces of an object for physics, and the mass properties of their union.
///
/// Bullet simulates a compound of convex hulls 30-55x faster than the raw triangle mesh
/// (docs/physics_check.md), so every object is turned into convex pieces once and cached:
///  - a nearly convex mesh (mesh volume >= convex_volume_ratio x hull volume) is one hull;
///  - otherwise the mesh's bounding box is cut into a grid of cubic cells, and each cell's piece is
///    the hull of the mesh surface clipped to the cell plus the cell corners inside the mesh
///    (generalised winding number). Concavities coarser than a cell are kept; finer ones are
///    filled, which only ever makes the object slightly larger. Touching pieces then merge
///    greedily while their joint hull exceeds the solid it stands for by at most merge_tolerance
///    of the smaller part (so the excess is also within merge_tolerance of the total, cumulatively).

#include <graspbench/types.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <vector>

namespace graspbench::bullet_check {

struct DecompositionConfig {
  int cells_per_longest_axis = 4;   ///< grid resolution of the split of a concave mesh [-]
  double convex_volume_ratio = 0.9; ///< mesh/hull volume at or above which one hull is used [-]
  /// Hull vertices kept per piece (farthest-point subset; 0 keeps all). Collision cost grows
  /// with the vertex count; 48 vertices put a 2 cm cylinder's facets within 0.2 mm [-].
  int max_hull_vertices = 48;
  /// Touching pieces (grid cells, or an object's own convex pieces) merge while their joint hull
  /// adds at most this fraction of their volume (0: no merging) [-].
  double merge_tolerance = 0.05;
};

/// Convex pieces (hull vertices only) and the mass properties of their union at unit density.
struct ConvexDecomposition {
  std::vector<std::vector<Eigen::Vector3d>> pieces_object;  ///< hull vertices, object frame [m]
  double volume_m3 = 0.0;                                   ///< sum of the piece volumes
  Eigen::Vector3d com_object = Eigen::Vector3d::Zero();     ///< centre of mass, object frame [m]
  /// Inertia about the centre of mass per unit density, object axes [m^5].
  Eigen::Matrix3d inertia_per_density_com = Eigen::Matrix3d::Zero();
  bool split = false;  ///< true when the grid split was used (the mesh was not nearly convex)
};

/// Volume, centre and inertia (unit density) of the convex hull of `points`; false when the
/// points span no volume. `hull_vertices` (optional) receives the hull's vertices.
bool convex_hull_properties(const std::vector<Eigen::Vector3d>& points, double* volume_m3,
                            Eigen::Vector3d* centroid, Eigen::Matrix3d* second_moment_origin,
                            std::vector<Eigen::Vector3d>* hull_vertices);

/// Signed volume enclosed by a triangle mesh (positive for outward, counter-clockwise faces).
double mesh_volume(const Mesh& mesh);

/// Generalised winding number of `mesh` at `p`: ~1 inside a closed mesh, ~0 outside.
double winding_number(const Mesh& mesh, const Eigen::Vector3d& p);

/// Decomposes `mesh` (see the file comment). Throws graspbench::Error for an empty mesh.
ConvexDecomposition decompose_mesh(const Mesh& mesh, const DecompositionConfig& config);

/// Mass properties of given convex pieces (ObjectModel::convex_pieces_object), touching pieces
/// first merged like the grid cells (merge_tolerance, 0: none), each then reduced to
/// `max_hull_vertices`. Throws graspbench::Error when no piece spans a volume.
ConvexDecomposition from_pieces(const std::vector<std::vector<Eigen::Vector3d>>& pieces, int max_hull_vertices = 0,
                                double merge_tolerance = 0.0);

/// Farthest-point subset of `points` of at most `count` points (all when count <= 0 or fewer),
/// starting from the point farthest from their centroid; deterministic.
std::vector<Eigen::Vector3d> farthest_point_subset(const std::vector<Eigen::Vector3d>& points, int count);

/// The decomposition of `model` (its own pieces when it has them, else decompose_mesh), cached in
/// process by mesh content and config so each object is decomposed once. `was_cached`, when
/// given, is set to whether it came from the cache.
std::shared_ptr<const ConvexDecomposition> cached_decomposition(const ObjectModel& model,
                                                                const DecompositionConfig& config,
                                                                bool* was_cached = nullptr);

/// 64-bit FNV-1a hash of a mesh's vertices and triangles (the cache key).
std::uint64_t mesh_hash(const Mesh& mesh);

}  // namespace graspbench::bullet_check
