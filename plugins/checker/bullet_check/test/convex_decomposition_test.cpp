#include "bullet_checker.hpp"
#include "convex_decomposition.hpp"
#include "test_support.hpp"

#include <graspbench/error.hpp>
#include <graspbench/primitives.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace graspbench::bullet_check {
namespace {

using testing::cup_mesh;

TEST(ConvexDecomposition, BoxIsOneHullWithExactMassProperties) {
  const Eigen::Vector3d size(0.05, 0.08, 0.12);
  Mesh mesh = make_box_mesh(size);
  for (auto& v : mesh.vertices_m) v += Eigen::Vector3d(0.01, -0.02, 0.03);  // off-origin centre
  const ConvexDecomposition d = decompose_mesh(mesh, DecompositionConfig{});
  ASSERT_EQ(d.pieces_object.size(), 1u);
  EXPECT_FALSE(d.split);
  EXPECT_EQ(d.pieces_object[0].size(), 8u);
  EXPECT_NEAR(d.volume_m3, size.prod(), 1e-12);
  EXPECT_NEAR((d.com_object - Eigen::Vector3d(0.01, -0.02, 0.03)).norm(), 0.0, 1e-9);
  // Solid box about its centre: V/12 (b^2 + c^2) on the diagonal, no products of inertia.
  const double V = size.prod();
  EXPECT_NEAR(d.inertia_per_density_com(0, 0), V / 12 * (size.y() * size.y() + size.z() * size.z()), 1e-12);
  EXPECT_NEAR(d.inertia_per_density_com(1, 1), V / 12 * (size.x() * size.x() + size.z() * size.z()), 1e-12);
  EXPECT_NEAR(d.inertia_per_density_com(2, 2), V / 12 * (size.x() * size.x() + size.y() * size.y()), 1e-12);
  EXPECT_NEAR(d.inertia_per_density_com(0, 1), 0.0, 1e-13);
}

TEST(ConvexDecomposition, MeshVolumeOfCylinderIsPolygonAreaTimesHeight) {
  const int n = 48;
  const Mesh mesh = make_cylinder_mesh(0.03, 0.1, n);
  const double area = 0.5 * n * 0.03 * 0.03 * std::sin(2 * M_PI / n);
  EXPECT_NEAR(mesh_volume(mesh), area * 0.1, 1e-10);
  DecompositionConfig all_vertices;
  all_vertices.max_hull_vertices = 0;
  const ConvexDecomposition d = decompose_mesh(mesh, all_vertices);
  EXPECT_EQ(d.pieces_object.size(), 1u);
  EXPECT_EQ(d.pieces_object[0].size(), 2u * n);
  EXPECT_NEAR(d.volume_m3, area * 0.1, 1e-12);
}

TEST(ConvexDecomposition, HullReductionKeepsTheShapeWithinAFacet) {
  // 500 segments -> 1000 hull vertices, reduced to 48: 24 a ring, facets within r (1 - cos(pi/24)).
  const double r = 0.02;
  const Mesh mesh = make_cylinder_mesh(r, 0.1, 500);
  DecompositionConfig config;
  config.max_hull_vertices = 48;
  const ConvexDecomposition d = decompose_mesh(mesh, config);
  ASSERT_EQ(d.pieces_object.size(), 1u);
  EXPECT_EQ(d.pieces_object[0].size(), 48u);
  EXPECT_GT(d.volume_m3, 0.98 * mesh_volume(mesh));
  EXPECT_LE(d.volume_m3, mesh_volume(mesh) * (1 + 1e-9));
  // Every kept vertex is one of the mesh's (no new points).
  for (const auto& p : d.pieces_object[0]) EXPECT_NEAR(std::hypot(p.x(), p.y()), r, 1e-12);
  const auto subset = farthest_point_subset(mesh.vertices_m, 10);
  EXPECT_EQ(subset.size(), 10u);
  EXPECT_EQ(farthest_point_subset(mesh.vertices_m, 0).size(), mesh.vertices_m.size());
}

TEST(ConvexDecomposition, WindingNumberSeparatesInsideFromOutside) {
  const Mesh cup = cup_mesh(0.04, 0.006, 0.1, 0.008, 32, 4);
  EXPECT_NEAR(winding_number(cup, Eigen::Vector3d(0.037, 0, 0.05)), 1.0, 1e-6);  // in the wall
  EXPECT_NEAR(winding_number(cup, Eigen::Vector3d(0, 0, 0.004)), 1.0, 1e-6);     // in the base
  EXPECT_NEAR(winding_number(cup, Eigen::Vector3d(0, 0, 0.05)), 0.0, 1e-6);      // in the cavity
  EXPECT_NEAR(winding_number(cup, Eigen::Vector3d(0.2, 0, 0.05)), 0.0, 1e-6);    // beside it
}

TEST(ConvexDecomposition, ConcaveCupIsSplitAndKeepsItsCavity) {
  const Mesh cup = cup_mesh(0.04, 0.006, 0.1, 0.008, 32, 4);
  const double v_mesh = mesh_volume(cup);
  ASSERT_GT(v_mesh, 0.0);
  DecompositionConfig config;
  config.cells_per_longest_axis = 6;
  const ConvexDecomposition d = decompose_mesh(cup, config);
  EXPECT_TRUE(d.split);
  EXPECT_GT(d.pieces_object.size(), 8u);
  // The pieces over-approximate the walls within a cell, but must stay far below the solid
  // cylinder the single hull would be.
  const double v_hull = M_PI * 0.04 * 0.04 * 0.1;
  EXPECT_GE(d.volume_m3, 0.95 * v_mesh);
  EXPECT_LT(d.volume_m3, 0.6 * v_hull);
  // Symmetric about the axis: the centre of mass lies on it, below mid-height (heavy base).
  EXPECT_NEAR(d.com_object.x(), 0.0, 2e-3);
  EXPECT_NEAR(d.com_object.y(), 0.0, 2e-3);
  EXPECT_LT(d.com_object.z(), 0.05);
  // No piece reaches into the middle of the cavity.
  for (const auto& piece : d.pieces_object) {
    Eigen::Vector3d lo = piece[0], hi = piece[0];
    for (const auto& p : piece) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Eigen::Vector3d c(0, 0, 0.06);
    const bool contains = (c.array() > lo.array()).all() && (c.array() < hi.array()).all();
    EXPECT_FALSE(contains);
  }
}

TEST(ConvexDecomposition, GivenPiecesAreUsedAndCached) {
  ObjectModel model;
  model.mesh_object = make_box_mesh(Eigen::Vector3d(1, 1, 1));  // ignored: pieces win
  std::vector<Eigen::Vector3d> a, b;
  // 2 mm apart: touching pieces whose union is convex would merge (see the merging test).
  for (const auto& v : make_box_mesh(Eigen::Vector3d(0.02, 0.02, 0.02)).vertices_m) {
    a.push_back(v + Eigen::Vector3d(-0.011, 0, 0));
    b.push_back(v + Eigen::Vector3d(0.011, 0, 0));
  }
  model.convex_pieces_object = {a, b};
  const auto d1 = cached_decomposition(model, DecompositionConfig{});
  const auto d2 = cached_decomposition(model, DecompositionConfig{});
  EXPECT_EQ(d1.get(), d2.get());
  EXPECT_EQ(d1->pieces_object.size(), 2u);
  EXPECT_NEAR(d1->volume_m3, 2 * 8e-6, 1e-12);
  EXPECT_NEAR(d1->com_object.norm(), 0.0, 1e-9);
}

TEST(ConvexDecomposition, GivenTouchingPiecesMergeOnlyWhereTheirHullAddsLittle) {
  // An L of three 2 cm cubes: two in a row merge into one box (their hull adds nothing); the
  // third would fill the L's corner (+1/6 of the volume, above the 5 % tolerance), so it stays.
  auto cube_at = [](const Eigen::Vector3d& c) {
    std::vector<Eigen::Vector3d> p;
    for (const auto& v : make_box_mesh(Eigen::Vector3d::Constant(0.02)).vertices_m) p.push_back(v + c);
    return p;
  };
  const std::vector<std::vector<Eigen::Vector3d>> l_shape{
      cube_at({0, 0, 0}), cube_at({0.02, 0, 0}), cube_at({0, 0.02, 0})};
  const ConvexDecomposition merged = from_pieces(l_shape, 0, 0.05);
  ASSERT_EQ(merged.pieces_object.size(), 2u);
  EXPECT_NEAR(merged.volume_m3, 3 * 8e-6, 1e-12);
  const ConvexDecomposition kept = from_pieces(l_shape, 0, 0.0);
  EXPECT_EQ(kept.pieces_object.size(), 3u);
  EXPECT_NEAR((merged.com_object - kept.com_object).norm(), 0.0, 1e-9);
}

TEST(ConvexDecomposition, EmptyMeshThrows) {
  EXPECT_THROW(decompose_mesh(Mesh{}, DecompositionConfig{}), Error);
}

}  // namespace
}  // namespace graspbench::bullet_check

namespace graspbench::bullet_check {
namespace {

/// A ring sector [a0, a1] of radii r_in..r_out, thickness t along z, centred at `c` (8 corners).
std::vector<Eigen::Vector3d> ring_sector(const Eigen::Vector3d& c, double r_in, double r_out, double a0, double a1,
                                         double t) {
  std::vector<Eigen::Vector3d> p;
  for (double r : {r_in, r_out})
    for (double a : {a0, a1})
      for (double z : {-0.5 * t, 0.5 * t}) p.push_back(c + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z));
  return p;
}
double ring_sector_volume(double r_in, double r_out, double a0, double a1, double t) {
  // A quadrilateral prism (chords, not arcs): 0.5 (r_out^2 - r_in^2) sin(da) t.
  return 0.5 * (r_out * r_out - r_in * r_in) * std::sin(a1 - a0) * t;
}

/// True when p lies inside the convex hull of `v` (brute force over candidate faces).
bool inside_hull(const std::vector<Eigen::Vector3d>& v, const Eigen::Vector3d& p) {
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        Eigen::Vector3d nrm = (v[j] - v[i]).cross(v[k] - v[i]);
        if (nrm.norm() < 1e-12) continue;
        nrm.normalize();
        double lo = 0, hi = 0;
        for (const auto& w : v) {
          const double d = nrm.dot(w - v[i]);
          lo = std::min(lo, d);
          hi = std::max(hi, d);
        }
        if (lo < -1e-9 && hi > 1e-9) continue;  // not a face plane
        const double dp = nrm.dot(p - v[i]);
        if ((hi <= 1e-9 && dp > 1e-9) || (lo >= -1e-9 && dp < -1e-9)) return false;  // p beyond a face
      }
  return true;
}

/// A body (4 wedge-shaped pieces of a square column) and a handle of `segments` ring sectors
/// in the x-z plane beside it; the handle's opening must stay open and the merged hulls within
/// the tolerance of the solid, cumulatively.
void expect_handle_stays_open(double body_half_m, double body_h_m, double handle_r_in, double handle_r_out,
                              double handle_t, int segments) {
  std::vector<std::vector<Eigen::Vector3d>> pieces;
  double solid = 0;
  // Body: four boxes side by side, x in [-2 b, 0], y in [-b, b], z in [0, h].
  for (int i = 0; i < 4; ++i) {
    std::vector<Eigen::Vector3d> box;
    const double x0 = -2 * body_half_m + i * 0.5 * body_half_m, x1 = x0 + 0.5 * body_half_m;
    for (double x : {x0, x1})
      for (double y : {-body_half_m, body_half_m})
        for (double z : {0.0, body_h_m}) box.emplace_back(x, y, z);
    pieces.push_back(box);
    solid += 0.5 * body_half_m * 2 * body_half_m * body_h_m;
  }
  // Handle: a half ring on the body's +x face (x = 0), centre at height h/2, in the x-z plane.
  const Eigen::Vector3d c(0, 0, 0.5 * body_h_m);
  for (int s = 0; s < segments; ++s) {
    const double a0 = -M_PI / 2 + M_PI * s / segments, a1 = -M_PI / 2 + M_PI * (s + 1) / segments;
    auto sector = ring_sector(Eigen::Vector3d::Zero(), handle_r_in, handle_r_out, a0, a1, handle_t);
    for (auto& p : sector) p = c + Eigen::Vector3d(p.x(), p.z(), p.y());  // ring in the x-z plane
    pieces.push_back(sector);
    solid += ring_sector_volume(handle_r_in, handle_r_out, a0, a1, handle_t);
  }
  const ConvexDecomposition merged = from_pieces(pieces, 0, 0.05);
  EXPECT_LE(merged.volume_m3, 1.05 * solid) << "the merge bound holds cumulatively";
  EXPECT_GT(merged.pieces_object.size(), 1u);
  const Eigen::Vector3d hole = c + Eigen::Vector3d(0.5 * handle_r_in, 0, 0);
  for (const auto& piece : merged.pieces_object) EXPECT_FALSE(inside_hull(piece, hole)) << "the handle's opening is filled";
  // Without merging the opening is open too (the test geometry is right).
  for (const auto& piece : from_pieces(pieces, 0, 0.0).pieces_object) ASSERT_FALSE(inside_hull(piece, hole));
}

TEST(ConvexDecomposition, MugLikeHandleStaysOpenAndTheBoundIsCumulative) {
  // A mug: 82 mm body, 95 mm tall; handle opening 30 mm, 8 mm thick, 12 pieces.
  expect_handle_stays_open(0.041, 0.095, 0.015, 0.023, 0.012, 12);
}

TEST(ConvexDecomposition, PitcherLikeHandleStaysOpenBesideALargeBody) {
  // A pitcher: a 120 mm body 200 mm tall (its 5 % is far more than the opening's volume) and a
  // thick handle of 12 pieces around a 60 mm opening, as V-HACD gives.
  expect_handle_stays_open(0.06, 0.2, 0.03, 0.045, 0.025, 12);
}

TEST(ConvexDecomposition, PreparedSceneTargetIsDecomposedOnceAndCached) {
  // prepare_scene (the host's GraspChecker::prepare) leaves the target's decomposition in the
  // cache a forked trial inherits; an object nobody prepared is decomposed on first use.
  const CheckConfig config;
  Scene scene = testing::table_scene(make_object("prep_box", make_box_mesh(Eigen::Vector3d(0.031, 0.047, 0.083)), 0.2, 0.8),
                                     Eigen::Isometry3d::Identity());
  prepare_scene(config, scene);
  bool was_cached = false;
  (void)cached_decomposition(scene.objects[0].model, config.decomposition, &was_cached);
  EXPECT_TRUE(was_cached);
  const ObjectModel other = make_object("unprepared_box", make_box_mesh(Eigen::Vector3d(0.029, 0.043, 0.089)), 0.2, 0.8);
  (void)cached_decomposition(other, config.decomposition, &was_cached);
  EXPECT_FALSE(was_cached);
}

}  // namespace
}  // namespace graspbench::bullet_check
