#pragma once
/// \file table_contact.hpp
/// Contacts of convex hulls with the table's top face found as against a half-space.
///
/// Bullet finds a hull-box contact with GJK (for the normal and the distance) and then clips the
/// hull's face against the box's. A hull that lies over the table's top face, away from its edges
/// by more than it could penetrate, has the top face as the box's nearest feature whatever its
/// pose: the normal is the top's normal and the distance is that of the hull's lowest vertex. So
/// these pairs need one pass over the hull's vertices, not GJK; the clipping (the contact patch)
/// runs as Bullet runs it, with that normal. Anywhere else (near an edge, deep in the box, a hull
/// without polyhedral features) Bullet's own algorithm runs (docs/physics_check.md, "Speed work
/// (session 4): the table as a half-space").

#include <btBulletCollisionCommon.h>

#include <memory>

namespace graspbench::bullet_check {

/// Tests counted by path, summed over the steps (each is one hull-table test of a step).
struct TableContactCounts {
  long half_space = 0;  ///< tests that took the half-space path (no GJK)
  long bullet = 0;      ///< tests near an edge or below the top, by Bullet's own algorithm
};

/// Routes a dispatcher's box-hull pairs with the table through the half-space test; every other
/// box-hull pair, and the table's where the half-space does not apply, goes to `box_hull` or
/// `hull_box` (the algorithms the dispatcher had for them).
class TableContact {
 public:
  /// `edge_guard_m`: how far inside the top face's edges (and how little below its plane) every
  /// vertex of a hull must be for the half-space path; it must exceed any penetration depth.
  TableContact(btCollisionDispatcher& dispatcher, btCollisionAlgorithmCreateFunc* box_hull,
               btCollisionAlgorithmCreateFunc* hull_box, double edge_guard_m);
  ~TableContact();
  TableContact(const TableContact&) = delete;
  TableContact& operator=(const TableContact&) = delete;

  /// The table: a box with polyhedral features whose local +z face is the top.
  void set_table(const btCollisionObject* table);
  const TableContactCounts& counts() const;

  struct CreateFunc;

 private:
  std::unique_ptr<CreateFunc> create_;
};

}  // namespace graspbench::bullet_check
