// The one 3-D convex hull of graspbench (resting poses of objects, the generator's convex pieces).
#include <graspbench/mesh.hpp>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cstdio>
#include <memory>

namespace graspbench {

namespace {
/// Qhull's reentrant state, freed however the hull ends.
struct QhullRun {
  qhT qh{};
  std::FILE* errors = nullptr;
  QhullRun() {
    errors = std::fopen("/dev/null", "w");  // degenerate inputs are an empty result, not console noise
    qh_zero(&qh, errors ? errors : stderr);
  }
  ~QhullRun() {
    qh_freeqhull(&qh, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(&qh, &curlong, &totlong);
    if (errors) std::fclose(errors);
  }
  QhullRun(const QhullRun&) = delete;
  QhullRun& operator=(const QhullRun&) = delete;
};
}  // namespace

// Qhull rather than a hand-written hull: robust on the coplanar and near-degenerate point sets
// meshes are full of. Called directly (libqhull_r), not through PCL's ConvexHull, whose library
// would load VTK into every graspbench process. "Qt": triangulated output.
std::vector<Eigen::Vector3i> convex_hull_triangles(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) return {};
  std::vector<coordT> coords;
  coords.reserve(points.size() * 3);
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  QhullRun run;
  qhT* qh = &run.qh;
  char command[] = "qhull Qt";
  if (qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, command, nullptr,
                   run.errors ? run.errors : stderr) != 0) {
    return {};
  }
  std::vector<Eigen::Vector3i> facets;
  Eigen::Vector3d inside = Eigen::Vector3d::Zero();
  int hull_vertices = 0;
  vertexT* vertex = nullptr;
  vertexT** vertexp = nullptr;
  FORALLvertices {
    inside += points[std::size_t(qh_pointid(qh, vertex->point))];
    ++hull_vertices;
  }
  if (hull_vertices == 0) return {};
  inside /= double(hull_vertices);
  facetT* facet = nullptr;
  FORALLfacets {
    if (qh_setsize(qh, facet->vertices) != 3) continue;
    Eigen::Vector3i t;
    int k = 0;
    FOREACHvertex_(facet->vertices) t[k++] = qh_pointid(qh, vertex->point);
    const Eigen::Vector3d &a = points[std::size_t(t[0])], &b = points[std::size_t(t[1])], &c = points[std::size_t(t[2])];
    if ((b - a).cross(c - a).dot(a - inside) < 0) std::swap(t[1], t[2]);  // Qhull's vertex order is not an orientation
    facets.push_back(t);
  }
  return facets;
}

}  // namespace graspbench
