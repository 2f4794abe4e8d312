#pragma once
/// \file mesh.hpp
/// Meshes and objects. Any OBJ / STL / PLY / DAE loads through assimp; objects are described by
/// a small metadata file (objects/<name>/object.yaml, see docs/objects.md).

#include <graspbench/types.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace graspbench {

struct MeshCheck {
  bool closed = false;          ///< every edge shared by exactly two triangles
  std::size_t boundary_edges = 0;
  std::size_t degenerate_triangles = 0;
  Eigen::Vector3d min_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_m = Eigen::Vector3d::Zero();
};

/// Loads a mesh, multiplying coordinates by `scale_to_m` (e.g. 0.001 for a file in mm).
/// Throws Error naming the file when it cannot be read or holds no triangles.
Mesh load_mesh(const std::filesystem::path& file, double scale_to_m = 1.0);

/// Edge and extent statistics of a mesh.
MeshCheck check_mesh(const Mesh& mesh);

/// The 3-D convex hull of `points` by Qhull (libqhull_r): outward-oriented triangles (indices
/// into `points`; (b - a) x (c - a) points out). Empty when the points span no volume.
std::vector<Eigen::Vector3i> convex_hull_triangles(const std::vector<Eigen::Vector3d>& points);

/// Loads an object from its metadata YAML, or from a bare mesh file (defaults for physics).
/// An open mesh is a warning (printed once to stderr), not an error.
ObjectModel load_object(const std::filesystem::path& file);

}  // namespace graspbench
