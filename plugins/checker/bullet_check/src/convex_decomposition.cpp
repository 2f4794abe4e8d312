#include "convex_decomposition.hpp"

#include <graspbench/error.hpp>

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>

namespace graspbench::bullet_check {
namespace {

/// Second moment of the tetrahedron (0, a, b, c) about the origin: det(A)/120 * A S A^T with
/// S = [[2,1,1],[1,2,1],[1,1,2]] (the standard closed form for a linear simplex).
Eigen::Matrix3d tetra_second_moment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c, double det) {
  Eigen::Matrix3d A;
  A.col(0) = a;
  A.col(1) = b;
  A.col(2) = c;
  Eigen::Matrix3d S;
  S << 2, 1, 1, 1, 2, 1, 1, 1, 2;
  return det / 120.0 * (A * S * A.transpose());
}

using Polygon = std::vector<Eigen::Vector3d>;

/// Sutherland-Hodgman: keeps the part of `poly` with sign * (p[axis] - value) <= 0.
Polygon clip(const Polygon& poly, int axis, double value, double sign) {
  Polygon out;
  if (poly.empty()) return out;
  out.reserve(poly.size() + 2);
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector3d& p = poly[i];
    const Eigen::Vector3d& q = poly[(i + 1) % poly.size()];
    const double dp = sign * (p[axis] - value);
    const double dq = sign * (q[axis] - value);
    if (dp <= 0) out.push_back(p);
    if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0)) {
      const double t = dp / (dp - dq);
      out.push_back(p + t * (q - p));
    }
  }
  return out;
}

void accumulate(ConvexDecomposition* d, double volume, const Eigen::Vector3d& centroid,
                const Eigen::Matrix3d& second_moment_origin) {
  // Running sums: volume, first moment (stored in com until finish), second moment.
  d->volume_m3 += volume;
  d->com_object += volume * centroid;
  d->inertia_per_density_com += second_moment_origin;
}

/// Turns the sums of accumulate() into the centre and the inertia about it.
void finish(ConvexDecomposition* d) {
  throw_unless(d->volume_m3 > 0.0, "convex decomposition: the pieces span no volume");
  d->com_object /= d->volume_m3;
  const Eigen::Matrix3d C = d->inertia_per_density_com -
                            d->volume_m3 * d->com_object * d->com_object.transpose();
  d->inertia_per_density_com = C.trace() * Eigen::Matrix3d::Identity() - C;
}

}  // namespace

bool convex_hull_properties(const std::vector<Eigen::Vector3d>& points, double* volume_m3,
                            Eigen::Vector3d* centroid, Eigen::Matrix3d* second_moment_origin,
                            std::vector<Eigen::Vector3d>* hull_vertices) {
  if (points.size() < 4) return false;
  btConvexHullComputer hull;
  hull.compute(points.front().data(), static_cast<int>(sizeof(Eigen::Vector3d)),
               static_cast<int>(points.size()), 0.0, 0.0);
  if (hull.vertices.size() < 4 || hull.faces.size() < 4) return false;
  std::vector<Eigen::Vector3d> verts(static_cast<std::size_t>(hull.vertices.size()));
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  for (int i = 0; i < hull.vertices.size(); ++i) {
    // The hull computer works on quantised coordinates (errors ~1e-5 relative): snap each hull
    // vertex back to the input point it came from, so boxes and given pieces stay exact.
    const Eigen::Vector3d h(hull.vertices[i].x(), hull.vertices[i].y(), hull.vertices[i].z());
    double best = std::numeric_limits<double>::infinity();
    for (const auto& p : points) {
      const double d2 = (p - h).squaredNorm();
      if (d2 < best) {
        best = d2;
        verts[i] = p;
      }
    }
    ref += verts[i];
  }
  ref /= static_cast<double>(verts.size());
  // Fan-triangulate each face and sum the tetrahedra from `ref` (inside the hull).
  double vol = 0.0;
  Eigen::Vector3d m1 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d m2 = Eigen::Matrix3d::Zero();
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const int v0 = first->getSourceVertex();
    const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace();
    while (e->getTargetVertex() != v0) {
      const Eigen::Vector3d a = verts[v0] - ref;
      const Eigen::Vector3d b = verts[e->getSourceVertex()] - ref;
      const Eigen::Vector3d c = verts[e->getTargetVertex()] - ref;
      const double det = a.dot(b.cross(c));
      vol += det / 6.0;
      m1 += det / 24.0 * (a + b + c);
      m2 += tetra_second_moment(a, b, c, det);
      e = e->getNextEdgeOfFace();
    }
  }
  vol = std::abs(vol);
  if (!(vol > 0.0)) return false;
  // Faces are counter-clockwise seen from outside, so det > 0; take the sign out regardless.
  if (m2.trace() < 0) {
    m1 = -m1;
    m2 = -m2;
  }
  *volume_m3 = vol;
  *centroid = ref + m1 / vol;
  // Parallel-axis shift of the second moment from `ref` to the origin.
  *second_moment_origin = m2 + ref * m1.transpose() + m1 * ref.transpose() + vol * ref * ref.transpose();
  if (hull_vertices) *hull_vertices = std::move(verts);
  return true;
}

double mesh_volume(const Mesh& mesh) {
  double v = 0.0;
  for (const auto& t : mesh.triangles) {
    v += mesh.vertices_m[t[0]].dot(mesh.vertices_m[t[1]].cross(mesh.vertices_m[t[2]])) / 6.0;
  }
  return v;
}

double winding_number(const Mesh& mesh, const Eigen::Vector3d& p) {
  // Van Oosterom-Strackee solid angle of each triangle seen from p.
  double omega = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices_m[t[0]] - p;
    const Eigen::Vector3d b = mesh.vertices_m[t[1]] - p;
    const Eigen::Vector3d c = mesh.vertices_m[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    omega += 2.0 * std::atan2(num, den);
  }
  return omega / (4.0 * M_PI);
}

std::vector<Eigen::Vector3d> farthest_point_subset(const std::vector<Eigen::Vector3d>& points, int count) {
  if (count <= 0 || points.size() <= static_cast<std::size_t>(count)) return points;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  std::vector<double> dist(points.size());
  std::size_t next = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    dist[i] = (points[i] - centroid).squaredNorm();
    if (dist[i] > dist[next]) next = i;
  }
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>(count));
  std::fill(dist.begin(), dist.end(), std::numeric_limits<double>::infinity());
  while (out.size() < static_cast<std::size_t>(count)) {
    out.push_back(points[next]);
    std::size_t best = 0;
    double best_d = -1.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      dist[i] = std::min(dist[i], (points[i] - out.back()).squaredNorm());
      if (dist[i] > best_d) {
        best_d = dist[i];
        best = i;
      }
    }
    next = best;
  }
  return out;
}

namespace {
/// Hull of `points` reduced to `max_vertices`, with its properties; false when flat.
bool reduced_hull(const std::vector<Eigen::Vector3d>& points, int max_vertices, double* vol, Eigen::Vector3d* c,
                  Eigen::Matrix3d* m2, std::vector<Eigen::Vector3d>* verts) {
  if (!convex_hull_properties(points, vol, c, m2, verts)) return false;
  if (max_vertices <= 0 || verts->size() <= static_cast<std::size_t>(max_vertices)) return true;
  const std::vector<Eigen::Vector3d> subset = farthest_point_subset(*verts, max_vertices);
  return convex_hull_properties(subset, vol, c, m2, verts);
}
}  // namespace

namespace {
/// A convex piece during merging: hull vertices, volume and bounding box.
struct Piece {
  std::vector<Eigen::Vector3d> verts;
  double volume = 0.0;
  /// Volume of the original pieces merged into this one. The bound is on the hull against it,
  /// so merging is cumulative-safe: chained merges cannot each add `tolerance` and fill a handle.
  double solid_volume = 0.0;
  Eigen::Vector3d lo, hi;
  bool alive = true;
};

/// Hull of `points` as a Piece; false when it spans no volume.
bool make_piece(const std::vector<Eigen::Vector3d>& points, Piece* piece) {
  Eigen::Vector3d c;
  Eigen::Matrix3d m2;
  if (!convex_hull_properties(points, &piece->volume, &c, &m2, &piece->verts)) return false;
  piece->solid_volume = piece->volume;
  piece->lo = piece->hi = piece->verts.front();
  for (const auto& v : piece->verts) {
    piece->lo = piece->lo.cwiseMin(v);
    piece->hi = piece->hi.cwiseMax(v);
  }
  return true;
}

/// Greedy merging of touching pieces (bounding boxes within `touch_eps_m`) whose joint hull adds
/// at most `tolerance` of their volume (a solid base, a straight wall, a rim sliver on its wall
/// sector): fewer pieces are fewer piece pairs for the narrowphase and fewer contact manifolds.
/// The cheapest pair merges first; merged pieces keep competing. Deterministic (index order).
void merge_pieces(std::vector<Piece>* pieces_io, double tolerance, double touch_eps_m) {
  if (!(tolerance > 0)) return;
  std::vector<Piece>& pieces = *pieces_io;
  auto touching = [&](const Piece& a, const Piece& b) {
    return ((a.lo.array() <= b.hi.array() + touch_eps_m) && (b.lo.array() <= a.hi.array() + touch_eps_m)).all();
  };
  // Relative volume a merged hull adds; +inf when the pair may not merge.
  auto merge_cost = [&](const Piece& a, const Piece& b, Piece* merged) {
    if (!touching(a, b)) return std::numeric_limits<double>::infinity();
    std::vector<Eigen::Vector3d> pts = a.verts;
    pts.insert(pts.end(), b.verts.begin(), b.verts.end());
    if (!make_piece(pts, merged)) return std::numeric_limits<double>::infinity();
    merged->solid_volume = a.solid_volume + b.solid_volume;
    // The hull's excess over the solid it stands for, against the smaller part: joining two
    // parts of one convex region adds little of either, while closing a handle's opening adds
    // about the handle's own volume, however large the body it joins.
    return (merged->volume - merged->solid_volume) / std::min(a.solid_volume, b.solid_volume);
  };
  const std::size_t n = pieces.size();
  std::vector<std::vector<double>> cost(n, std::vector<double>(n, std::numeric_limits<double>::infinity()));
  Piece scratch;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) cost[i][j] = merge_cost(pieces[i], pieces[j], &scratch);
  for (;;) {
    std::size_t bi = 0, bj = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      if (!pieces[i].alive) continue;
      for (std::size_t j = i + 1; j < n; ++j) {
        if (pieces[j].alive && cost[i][j] < best) {
          best = cost[i][j];
          bi = i;
          bj = j;
        }
      }
    }
    if (!(best <= tolerance)) break;
    Piece merged;
    merge_cost(pieces[bi], pieces[bj], &merged);
    pieces[bi] = std::move(merged);
    pieces[bj].alive = false;
    for (std::size_t k = 0; k < n; ++k) {
      if (k == bi || !pieces[k].alive) continue;
      cost[std::min(bi, k)][std::max(bi, k)] = merge_cost(pieces[std::min(bi, k)], pieces[std::max(bi, k)], &scratch);
    }
  }
}
}  // namespace

ConvexDecomposition from_pieces(const std::vector<std::vector<Eigen::Vector3d>>& given, int max_hull_vertices,
                                double merge_tolerance) {
  std::vector<Piece> pieces;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& points : given) {
    Piece piece;
    if (!make_piece(points, &piece)) continue;
    lo = lo.cwiseMin(piece.lo);
    hi = hi.cwiseMax(piece.hi);
    pieces.push_back(std::move(piece));
  }
  // Touching within 0.1 % of the object's size, as for the grid cells.
  if (!pieces.empty()) merge_pieces(&pieces, merge_tolerance, 1e-3 * (hi - lo).maxCoeff());
  ConvexDecomposition d;
  for (const auto& piece : pieces) {
    if (!piece.alive) continue;
    double vol;
    Eigen::Vector3d c;
    Eigen::Matrix3d m2;
    std::vector<Eigen::Vector3d> verts;
    if (!reduced_hull(piece.verts, max_hull_vertices, &vol, &c, &m2, &verts)) continue;
    accumulate(&d, vol, c, m2);
    d.pieces_object.push_back(std::move(verts));
  }
  finish(&d);
  return d;
}

ConvexDecomposition decompose_mesh(const Mesh& mesh, const DecompositionConfig& config) {
  throw_unless(!mesh.vertices_m.empty() && !mesh.triangles.empty(),
               "convex decomposition: the object mesh is empty");
  throw_unless(config.cells_per_longest_axis >= 1, "convex decomposition: cells_per_longest_axis < 1");
  // Only vertices that triangles use count (loaders may leave stray vertices).
  std::vector<Eigen::Vector3d> used;
  used.reserve(mesh.vertices_m.size());
  {
    std::vector<char> seen(mesh.vertices_m.size(), 0);
    for (const auto& t : mesh.triangles) {
      for (int k = 0; k < 3; ++k) {
        throw_unless(t[k] >= 0 && static_cast<std::size_t>(t[k]) < mesh.vertices_m.size(),
                     "convex decomposition: triangle index out of range");
        if (!seen[t[k]]) {
          seen[t[k]] = 1;
          used.push_back(mesh.vertices_m[t[k]]);
        }
      }
    }
  }
  double hull_vol;
  Eigen::Vector3d hull_c;
  Eigen::Matrix3d hull_m2;
  std::vector<Eigen::Vector3d> hull_verts;
  throw_unless(convex_hull_properties(used, &hull_vol, &hull_c, &hull_m2, &hull_verts),
               "convex decomposition: the object mesh is flat (its hull has no volume)");
  const double vol = std::abs(mesh_volume(mesh));
  if (vol >= config.convex_volume_ratio * hull_vol || config.cells_per_longest_axis == 1) {
    ConvexDecomposition d;
    throw_unless(reduced_hull(hull_verts, config.max_hull_vertices, &hull_vol, &hull_c, &hull_m2, &hull_verts),
                 "convex decomposition: the reduced hull is flat");
    accumulate(&d, hull_vol, hull_c, hull_m2);
    d.pieces_object.push_back(std::move(hull_verts));
    finish(&d);
    return d;
  }

  // Grid split of the bounding box into cubic cells.
  Eigen::Vector3d lo = used.front(), hi = used.front();
  for (const auto& v : used) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double h = (hi - lo).maxCoeff() / config.cells_per_longest_axis;
  std::array<int, 3> n{};
  for (int a = 0; a < 3; ++a) n[a] = std::max(1, static_cast<int>(std::ceil((hi[a] - lo[a]) / h - 1e-9)));
  auto cell_index = [&](int i, int j, int k) { return (k * n[1] + j) * n[0] + i; };
  std::vector<std::vector<Eigen::Vector3d>> cell_points(static_cast<std::size_t>(n[0] * n[1] * n[2]));

  // Corners of the grid inside the mesh (winding number > 0.5) fill the solid part of each cell.
  auto corner = [&](int i, int j, int k) { return Eigen::Vector3d(lo.x() + i * h, lo.y() + j * h, lo.z() + k * h); };
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i) {
        const Eigen::Vector3d p = corner(i, j, k);
        if (winding_number(mesh, p) <= 0.5) continue;
        for (int dk = -1; dk <= 0; ++dk)
          for (int dj = -1; dj <= 0; ++dj)
            for (int di = -1; di <= 0; ++di) {
              const int ci = i + di, cj = j + dj, ck = k + dk;
              if (ci < 0 || cj < 0 || ck < 0 || ci >= n[0] || cj >= n[1] || ck >= n[2]) continue;
              cell_points[cell_index(ci, cj, ck)].push_back(p);
            }
      }

  // The surface clipped to each cell it crosses.
  auto to_cell = [&](double x, int a) {
    return std::clamp(static_cast<int>(std::floor((x - lo[a]) / h)), 0, n[a] - 1);
  };
  for (const auto& t : mesh.triangles) {
    const Polygon tri{mesh.vertices_m[t[0]], mesh.vertices_m[t[1]], mesh.vertices_m[t[2]]};
    Eigen::Vector3d tlo = tri[0].cwiseMin(tri[1]).cwiseMin(tri[2]);
    Eigen::Vector3d thi = tri[0].cwiseMax(tri[1]).cwiseMax(tri[2]);
    for (int k = to_cell(tlo.z(), 2); k <= to_cell(thi.z(), 2); ++k)
      for (int j = to_cell(tlo.y(), 1); j <= to_cell(thi.y(), 1); ++j)
        for (int i = to_cell(tlo.x(), 0); i <= to_cell(thi.x(), 0); ++i) {
          const Eigen::Vector3d c0 = corner(i, j, k);
          Polygon poly = tri;
          for (int a = 0; a < 3 && !poly.empty(); ++a) {
            // Outer cells extend to infinity so no sliver of the surface is lost to rounding.
            if ((a == 0 ? i : a == 1 ? j : k) > 0) poly = clip(poly, a, c0[a], -1.0);
            if ((a == 0 ? i : a == 1 ? j : k) < n[a] - 1) poly = clip(poly, a, c0[a] + h, +1.0);
          }
          auto& dst = cell_points[cell_index(i, j, k)];
          dst.insert(dst.end(), poly.begin(), poly.end());
        }
  }

  // Cell pieces: hulls of the clipped surface plus the inside corners.
  std::vector<Piece> pieces;
  const double min_volume = 1e-6 * h * h * h;
  for (auto& pts : cell_points) {
    Piece piece;
    if (!make_piece(pts, &piece) || piece.volume < min_volume) continue;
    pieces.push_back(std::move(piece));
  }

  merge_pieces(&pieces, config.merge_tolerance, 1e-3 * h);

  ConvexDecomposition d;
  d.split = true;
  for (const auto& piece : pieces) {
    if (!piece.alive) continue;
    double v;
    Eigen::Vector3d c;
    Eigen::Matrix3d m2;
    std::vector<Eigen::Vector3d> verts;
    if (!reduced_hull(piece.verts, config.max_hull_vertices, &v, &c, &m2, &verts) || v < min_volume) continue;
    accumulate(&d, v, c, m2);
    d.pieces_object.push_back(std::move(verts));
  }
  finish(&d);
  return d;
}

std::uint64_t mesh_hash(const Mesh& mesh) {
  std::uint64_t h = 1469598103934665603ULL;
  auto bytes = [&h](const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      h ^= p[i];
      h *= 1099511628211ULL;
    }
  };
  const std::size_t nv = mesh.vertices_m.size(), nt = mesh.triangles.size();
  bytes(&nv, sizeof nv);
  bytes(&nt, sizeof nt);
  for (const auto& v : mesh.vertices_m) bytes(v.data(), 3 * sizeof(double));
  for (const auto& t : mesh.triangles) bytes(t.data(), 3 * sizeof(int));
  return h;
}

std::shared_ptr<const ConvexDecomposition> cached_decomposition(const ObjectModel& model,
                                                                const DecompositionConfig& config,
                                                                bool* was_cached) {
  if (was_cached) *was_cached = false;
  // Key: content of whatever the decomposition is computed from, plus the config.
  std::uint64_t key;
  if (!model.convex_pieces_object.empty()) {
    Mesh pieces;
    for (const auto& piece : model.convex_pieces_object) {
      pieces.vertices_m.insert(pieces.vertices_m.end(), piece.begin(), piece.end());
      pieces.triangles.emplace_back(static_cast<int>(piece.size()), 0, 0);  // piece boundaries
    }
    key = mesh_hash(pieces) ^ 0x9e3779b97f4a7c15ULL;
    key ^= static_cast<std::uint64_t>(config.max_hull_vertices) * 0x94d049bb133111ebULL;
    std::uint64_t merge_bits;
    std::memcpy(&merge_bits, &config.merge_tolerance, sizeof merge_bits);
    key ^= merge_bits * 0xbf58476d1ce4e5b9ULL;
  } else {
    key = mesh_hash(model.mesh_object);
    key ^= static_cast<std::uint64_t>(config.cells_per_longest_axis) * 0xff51afd7ed558ccdULL;
    key ^= static_cast<std::uint64_t>(config.max_hull_vertices) * 0x94d049bb133111ebULL;
    std::uint64_t merge_bits;
    std::memcpy(&merge_bits, &config.merge_tolerance, sizeof merge_bits);
    key ^= merge_bits * 0xbf58476d1ce4e5b9ULL;
    std::uint64_t ratio_bits;
    std::memcpy(&ratio_bits, &config.convex_volume_ratio, sizeof ratio_bits);
    key ^= ratio_bits * 0xc4ceb9fe1a85ec53ULL;
  }
  static std::mutex mutex;
  static std::map<std::uint64_t, std::shared_ptr<const ConvexDecomposition>> cache;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(key);
    if (it != cache.end()) {
      if (was_cached) *was_cached = true;
      return it->second;
    }
  }
  auto d = std::make_shared<const ConvexDecomposition>(
      model.convex_pieces_object.empty() ? decompose_mesh(model.mesh_object, config)
                                         : from_pieces(model.convex_pieces_object, config.max_hull_vertices,
                                                       config.merge_tolerance));
  std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() >= 256) cache.clear();  // bound memory over long experiments
  cache.emplace(key, d);
  return d;
}

}  // namespace graspbench::bullet_check
