// Box-hull pairs proved apart (separated_pairs.hpp): the separation is a lower bound on the true
// distance (known gaps by geometry; random poses against GJK's distance). That skipping the
// pairs it proves apart leaves whole checks the same bit for bit is in same_check_test.cpp.
#include "separated_pairs.hpp"

#include <graspbench/rng.hpp>

#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <gtest/gtest.h>

#include <cmath>

namespace graspbench::bullet_check {
namespace {

constexpr btScalar kMargin = 0.001;  // the checker's collision margin [m]

/// A 20 mm cube of 8 points centred on the hull's origin.
btConvexHullShape cube_hull() {
  btConvexHullShape hull;
  for (int i = 0; i < 8; ++i)
    hull.addPoint(btVector3(i & 1 ? 0.01 : -0.01, i & 2 ? 0.01 : -0.01, i & 4 ? 0.01 : -0.01), false);
  hull.recalcLocalAabb();
  return hull;
}

btTransform pose(const btQuaternion& q, const btVector3& origin) { return btTransform(q, origin); }

TEST(SeparatedPairs, FaceToFaceGapIsExact) {
  // Box 40 x 10 x 10 mm at the origin, the cube's centre 50 mm along x: the faces are
  // 50 - 10 - 20 mm apart, less the hull's 1 mm margin.
  const btConvexHullShape hull = cube_hull();
  const btScalar gap = box_hull_separation_m(btVector3(0.02, 0.005, 0.005), hull_points(hull), kMargin,
                                             pose(btQuaternion::getIdentity(), btVector3(0.05, 0, 0)));
  EXPECT_NEAR(gap, 0.019, 1e-6);
}

TEST(SeparatedPairs, CornerTowardsTheFaceGivesTheCornersGap) {
  // The cube turned 45 deg about z points an edge at the box's +x face: that edge is at
  // 50 - 10 sqrt(2) mm, so the gap is 50 - 10 sqrt(2) - 20 - 1 mm (the box's face separates).
  const btConvexHullShape hull = cube_hull();
  const btScalar gap = box_hull_separation_m(btVector3(0.02, 0.005, 0.005), hull_points(hull), kMargin,
                                             pose(btQuaternion(btVector3(0, 0, 1), SIMD_PI / 4), btVector3(0.05, 0, 0)));
  EXPECT_NEAR(gap, 0.05 - 0.01 * std::sqrt(2.0) - 0.021, 1e-6);
}

TEST(SeparatedPairs, OverlapIsNotSeparated) {
  const btConvexHullShape hull = cube_hull();
  EXPECT_LE(box_hull_separation_m(btVector3(0.02, 0.005, 0.005), hull_points(hull), kMargin,
                                  pose(btQuaternion(btVector3(1, 1, 0), 0.3), btVector3(0.025, 0.004, 0))),
            0);
}

/// A thin wall piece like the shipped mug's: 8 points, 4 mm thick at radius 37-41 mm, 60 mm high.
btConvexHullShape wall_piece() {
  btConvexHullShape piece;
  for (int i = 0; i < 8; ++i) {
    const double a = (i & 1 ? 0.2 : -0.2), r = (i & 2 ? 0.041 : 0.037), z = (i & 4 ? 0.03 : -0.03);
    piece.addPoint(btVector3(btScalar(r * std::cos(a)), btScalar(r * std::sin(a)), btScalar(z)), false);
  }
  piece.setMargin(kMargin);
  piece.recalcLocalAabb();
  return piece;
}

btQuaternion random_rotation(Rng& rng) {
  const btVector3 axis(btScalar(standard_normal(rng)), btScalar(standard_normal(rng)), btScalar(standard_normal(rng)));
  return btQuaternion(axis.normalized(), btScalar(uniform_real(rng, 0, SIMD_2_PI)));
}

/// GJK's distance between the box (its outer faces) and the margin-grown hull [m].
double gjk_distance_m(const btBoxShape& box, const btConvexHullShape& hull, const btTransform& T_box_hull) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(&box, &hull, &simplex, &epa);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = btTransform::getIdentity();
  input.m_transformB = T_box_hull;
  btPointCollector result;
  gjk.getClosestPoints(input, result, nullptr);
  EXPECT_TRUE(result.m_hasResult);
  return result.m_distance;
}

TEST(SeparatedPairs, SeparationNeverExceedsTheDistance) {
  // Random poses of a thin wall piece (8 points, like the mug's) around a finger box: the bound
  // must never exceed GJK's distance, and it must prove most clearly separated pairs apart.
  btBoxShape box(btVector3(0.011, 0.004, 0.02));  // half extents with the margin
  box.setMargin(kMargin);
  const btConvexHullShape piece = wall_piece();
  const HullPoints points = hull_points(piece);
  Rng rng(7);
  int far = 0, proved = 0;
  for (int i = 0; i < 2000; ++i) {
    const btQuaternion q = random_rotation(rng);
    const btVector3 origin(btScalar(uniform_real(rng, -0.1, 0.1)), btScalar(uniform_real(rng, -0.1, 0.1)),
                           btScalar(uniform_real(rng, -0.1, 0.1)));
    const btTransform T_box_hull = pose(q, origin);
    const double bound = box_hull_separation_m(box.getHalfExtentsWithMargin(), points, kMargin, T_box_hull);
    const double distance = gjk_distance_m(box, piece, T_box_hull);
    EXPECT_LE(bound, distance + 1e-5) << "pose " << i;
    EXPECT_EQ(box_hull_apart(box.getHalfExtentsWithMargin(), points, kMargin, T_box_hull, 0.002), bound > 0.002)
        << "pose " << i;
    if (distance > 0.01) {
      ++far;
      if (bound > 0.002) ++proved;
    }
  }
  ASSERT_GT(far, 200);
  EXPECT_GT(proved, far / 2);
}

TEST(SeparatedPairs, PairsProvedApartGetNoPointFromBullet) {
  // Bullet's own box-hull algorithm on random poses near contact (both shapes polyhedral, as the
  // checker builds them): wherever the bound proves the pair apart by the manifold's breaking
  // threshold, measuring the box to the hull's points without the hull's margin as
  // btConvexConvexAlgorithm does, Bullet adds no point. Many of those poses are within the
  // hull's margin, where the margin-grown bound would not have proved them apart.
  btBoxShape box(btVector3(0.011, 0.004, 0.02));
  box.setMargin(kMargin);
  box.initializePolyhedralFeatures();
  btConvexHullShape piece = wall_piece();
  piece.initializePolyhedralFeatures();
  const HullPoints points = hull_points(piece);

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btCollisionWorld world(&dispatcher, &broadphase, &config);
  btCollisionObject box_object, piece_object;
  box_object.setCollisionShape(&box);
  piece_object.setCollisionShape(&piece);
  world.addCollisionObject(&box_object);
  world.addCollisionObject(&piece_object);

  Rng rng(3);
  int tested = 0, proved = 0, proved_within_margin = 0;
  for (int i = 0; i < 6000; ++i) {
    const btQuaternion q = random_rotation(rng);
    // The piece's centre (0.039, 0, 0) placed near the box's +y face, within a few millimetres.
    const btVector3 offset(btScalar(uniform_real(rng, -0.02, 0.02)), btScalar(uniform_real(rng, 0.02, 0.06)),
                           btScalar(uniform_real(rng, -0.03, 0.03)));
    const btTransform T_box_hull(q, offset - btMatrix3x3(q) * btVector3(btScalar(0.039), 0, 0));
    box_object.setWorldTransform(btTransform::getIdentity());
    piece_object.setWorldTransform(T_box_hull);
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) dispatcher.getManifoldByIndexInternal(m)->clearManifold();
    world.performDiscreteCollisionDetection();
    if (dispatcher.getNumManifolds() == 0) continue;  // bounding boxes apart: Bullet tests nothing
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(0);
    const btScalar threshold = manifold->getContactBreakingThreshold();
    ++tested;
    if (!box_hull_apart(box.getHalfExtentsWithMargin(), points, 0, T_box_hull, threshold)) continue;
    ++proved;
    EXPECT_EQ(manifold->getNumContacts(), 0) << "pose " << i;
    if (!box_hull_apart(box.getHalfExtentsWithMargin(), points, kMargin, T_box_hull, threshold)) ++proved_within_margin;
  }
  ASSERT_GT(tested, 2000);
  EXPECT_GT(proved, tested / 4);
  EXPECT_GT(proved_within_margin, 50) << proved << " proved of " << tested;
  world.removeCollisionObject(&piece_object);
  world.removeCollisionObject(&box_object);
}

}  // namespace
}  // namespace graspbench::bullet_check
