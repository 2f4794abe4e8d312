#pragma once
/// \file separated_pairs.hpp
/// Box-hull pairs proved apart without GJK.
///
/// Bullet runs GJK on every box-hull pair whose world bounding boxes overlap, and a finger box
/// beside a curved object overlaps the boxes of many convex pieces it is centimetres from.
/// btConvexConvexAlgorithm adds a contact point only when the pair comes within the manifold's
/// breaking threshold, measured from the box to the hull's points when both shapes have
/// polyhedral features (the hull's margin left out; the face clipping only below 0), and between
/// the margin-grown shapes otherwise. A separating axis is a lower bound on that distance: when
/// the box's three face axes, or the piece's bounding-box axes, already separate the pair by
/// more than the threshold, GJK would add nothing, so it is not run. The first test of a pair
/// and any pair whose manifold still holds points run as Bullet runs them, so manifolds are made
/// and refreshed exactly as before: the contacts, and so the whole simulation, are the same bit
/// for bit (docs/physics_check.md, "Speed work (session 5): separated pairs").

#include <btBulletCollisionCommon.h>

#include <memory>

namespace graspbench::bullet_check {

/// Box-hull tests counted by path, summed over the steps.
struct SeparatedPairCounts {
  long skipped = 0;   ///< proved apart by a separating axis: GJK not run
  long held = 0;      ///< run by Bullet: the pair's first test, or its manifold holds points
  long unproved = 0;  ///< run by Bullet: the axes did not prove the pair apart
};

/// A convex hull's points [m, hull frame] and their bounding box.
struct HullPoints {
  const btVector3* points = nullptr;
  int count = 0;
  btVector3 lo{0, 0, 0}, hi{0, 0, 0};  ///< bounding box of the points (no margin)
};
HullPoints hull_points(const btConvexHullShape& hull);

/// Lower bound [m] on the distance between a box (half extents `half_extents_m`, its outer faces,
/// margin included) and a convex hull (its points grown by `hull_margin_m`): the largest gap along
/// the box's face axes and along the hull's bounding-box axes. 0 or less when those axes do not
/// separate them. T_box_hull: the hull's frame in the box's.
btScalar box_hull_separation_m(const btVector3& half_extents_m, const HullPoints& hull, btScalar hull_margin_m,
                               const btTransform& T_box_hull);

/// box_hull_separation_m(...) > gap_m, trying the cheapest axes first and stopping at the first
/// that separates.
bool box_hull_apart(const btVector3& half_extents_m, const HullPoints& hull, btScalar hull_margin_m,
                    const btTransform& T_box_hull, btScalar gap_m);

/// Wraps a dispatcher's box-hull algorithms with the separating-axis test above.
class SeparatedPairs {
 public:
  /// Takes the configuration's box-hull and hull-box create functions and registers its own.
  SeparatedPairs(btCollisionDispatcher& dispatcher, btCollisionConfiguration& config);
  ~SeparatedPairs();
  SeparatedPairs(const SeparatedPairs&) = delete;
  SeparatedPairs& operator=(const SeparatedPairs&) = delete;

  /// The create functions registered, for a further wrapper to fall back on.
  btCollisionAlgorithmCreateFunc* box_hull() const;
  btCollisionAlgorithmCreateFunc* hull_box() const;
  const SeparatedPairCounts& counts() const;

  struct CreateFunc;

 private:
  std::unique_ptr<CreateFunc> box_hull_, hull_box_;
  std::unique_ptr<SeparatedPairCounts> counts_;
};

}  // namespace graspbench::bullet_check
