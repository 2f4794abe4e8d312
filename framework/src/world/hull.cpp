// The one 3-D convex hull of graspbench (resting poses of objects, the generator's convex pieces).
#include <graspbench/mesh.hpp>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/convex_hull.h>

namespace graspbench {

// Qhull (through PCL's ConvexHull) rather than a hand-written hull: robust on the coplanar and
// near-degenerate point sets meshes are full of.
std::vector<Eigen::Vector3i> convex_hull_triangles(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) return {};
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : points) cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  pcl::ConvexHull<pcl::PointXYZ> qhull;
  qhull.setInputCloud(cloud);
  qhull.setDimension(3);
  pcl::PointCloud<pcl::PointXYZ> hull_points;
  std::vector<pcl::Vertices> facets;  // triangles (Qhull's Qt), indices into hull_points
  qhull.reconstruct(hull_points, facets);
  pcl::PointIndices to_input;  // hull_points[i] is points[to_input.indices[i]]
  qhull.getHullPointIndices(to_input);
  if (facets.empty() || to_input.indices.size() != hull_points.size()) return {};
  Eigen::Vector3d inside = Eigen::Vector3d::Zero();
  for (int i : to_input.indices) inside += points[std::size_t(i)];
  inside /= double(to_input.indices.size());
  std::vector<Eigen::Vector3i> out;
  for (const auto& f : facets) {
    if (f.vertices.size() != 3) continue;
    Eigen::Vector3i t(to_input.indices[f.vertices[0]], to_input.indices[f.vertices[1]], to_input.indices[f.vertices[2]]);
    const Eigen::Vector3d &a = points[std::size_t(t[0])], &b = points[std::size_t(t[1])], &c = points[std::size_t(t[2])];
    if ((b - a).cross(c - a).dot(a - inside) < 0) std::swap(t[1], t[2]);  // Qhull does not orient them
    out.push_back(t);
  }
  return out;
}

}  // namespace graspbench
