#include "closing.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>

namespace graspbench::wrench_check {

namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
/// Counter-clockwise angle from a to b in [0, 2 pi).
double ccw_angle(const Vec2& a, const Vec2& b) {
  double t = std::atan2(cross2(a, b), a.dot(b));
  return t < 0 ? t + 2 * M_PI : t;
}
Vec2 rotate(const Vec2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// Parameters t in [0, 1] where |a + t (b - a)| = r (0, 1 or 2 roots).
int circle_segment(const Vec2& a, const Vec2& b, double r, double t_out[2]) {
  const Vec2 d = b - a;
  const double A = d.squaredNorm(), B = 2 * a.dot(d), C = a.squaredNorm() - r * r;
  if (A <= 0) return 0;
  const double disc = B * B - 4 * A * C;
  if (disc < 0) return 0;
  const double sq = std::sqrt(disc);
  int n = 0;
  for (double t : {(-B - sq) / (2 * A), (-B + sq) / (2 * A)}) {
    if (t >= 0 && t <= 1) t_out[n++] = t;
  }
  return n;
}

// ---- The slab section: the mesh within |x| <= half width, projected to (side * y, z). ----------

struct Point2 {
  Vec2 p;
  Vec3 p3, n3;  // grasp frame
};
struct Segment2 {
  Vec2 a, b;
  Vec3 a3, b3, n3;
};
struct Section {
  std::vector<Point2> points;
  std::vector<Segment2> segments;
};

Vec2 project(const Vec3& p, double side) { return {side * p.y(), p.z()}; }

Section slab_section(const std::vector<Vec3>& V, const Mesh& mesh, const MeshFacts& facts,
                     const Eigen::Matrix3d& R, double half_width, double side) {
  Section s;
  for (std::size_t i = 0; i < V.size(); ++i) {
    if (std::abs(V[i].x()) <= half_width) s.points.push_back({project(V[i], side), V[i], R * facts.vertex_normals[i]});
  }
  auto add_segment = [&](const Vec3& a, const Vec3& b, const Vec3& n) {
    s.segments.push_back({project(a, side), project(b, side), a, b, n});
  };
  for (std::size_t e = 0; e < facts.edges.size(); ++e) {
    const Vec3& a = V[facts.edges[e][0]];
    const Vec3& b = V[facts.edges[e][1]];
    double t0 = 0, t1 = 1;
    const double dx = b.x() - a.x();
    if (dx == 0) {
      if (std::abs(a.x()) > half_width) continue;
    } else {
      double ta = (-half_width - a.x()) / dx, tb = (half_width - a.x()) / dx;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (t0 > t1) continue;
    }
    const Vec3 n = R * facts.edge_normals[e];
    const Vec3 p0 = a + t0 * (b - a), p1 = a + t1 * (b - a);
    if (t0 > 0) s.points.push_back({project(p0, side), p0, n});
    if (t1 < 1) s.points.push_back({project(p1, side), p1, n});
    add_segment(p0, p1, n);
  }
  // The cut of each triangle by the slab's two planes.
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (double plane : {-half_width, half_width}) {
      Vec3 cut[2];
      int n = 0;
      for (int k = 0; k < 3 && n < 2; ++k) {
        const Vec3& a = V[tri[k]];
        const Vec3& b = V[tri[(k + 1) % 3]];
        const double da = a.x() - plane, db = b.x() - plane;
        if ((da < 0) != (db < 0)) cut[n++] = a + (da / (da - db)) * (b - a);
      }
      if (n == 2) add_segment(cut[0], cut[1], R * facts.triangle_normals[t]);
    }
  }
  return s;
}

/// The section projected for the other side: slab_section(..., -side) of the same slab.
Section mirrored(Section s) {
  for (auto& pt : s.points) pt.p.x() = -pt.p.x();
  for (auto& seg : s.segments) seg.a.x() = -seg.a.x(), seg.b.x() = -seg.b.x();
  return s;
}

// ---- First touch of a moving rectangle. ---------------------------------------------------------

struct Hit {
  double delta;   // motion at the touch: rotation [rad] or translation [m]
  double radius;  // lever of the touching point about the hinge (1 for a translation) [m]
  Vec3 p3, n3;
};

/// Rectangle [a0, a1] x [b0, b1] in a frame at `centre` turned by `theta0`, turning
/// counter-clockwise by up to `max_delta`.
void rotating_hits(const Section& s, const Vec2& centre, double a0, double a1, double b0, double b1, double theta0,
                   double max_delta, std::vector<Hit>* hits) {
  const Vec2 corners[4] = {{a0, b0}, {a1, b0}, {a1, b1}, {a0, b1}};
  double r_max = 0;
  for (const auto& k : corners) r_max = std::max(r_max, k.norm());
  // Object points turn clockwise in the rectangle's frame and enter through an edge.
  for (const auto& pt : s.points) {
    const Vec2 d0 = rotate(pt.p - centre, -theta0);
    const double r = d0.norm();
    if (r > r_max) continue;
    if (d0.x() > a0 && d0.x() < a1 && d0.y() > b0 && d0.y() < b1) continue;  // inside already: an approach collision
    for (int e = 0; e < 4; ++e) {
      double ts[2];
      const int n = circle_segment(corners[e], corners[(e + 1) % 4], r, ts);
      for (int i = 0; i < n; ++i) {
        const Vec2 q = corners[e] + ts[i] * (corners[(e + 1) % 4] - corners[e]);
        const double delta = ccw_angle(q, d0);
        if (delta <= max_delta) hits->push_back({delta, r, pt.p3, pt.n3});
      }
    }
  }
  // Rectangle corners turn counter-clockwise and cross object edges (within reach).
  const double r_max2 = r_max * r_max;
  std::vector<const Segment2*> reachable;
  for (const auto& seg : s.segments) {
    const Vec2 a = seg.a - centre, b = seg.b - centre;
    if (a.squaredNorm() > r_max2 && b.squaredNorm() > r_max2) {
      const Vec2 d = b - a;
      const double t = std::clamp(-a.dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
      if ((a + t * d).squaredNorm() > r_max2) continue;
    }
    reachable.push_back(&seg);
  }
  for (const auto& k : corners) {
    const Vec2 k0 = rotate(k, theta0);
    const double r = k0.norm();
    for (const Segment2* segp : reachable) {
      const Segment2& seg = *segp;
      double ts[2];
      const int n = circle_segment(seg.a - centre, seg.b - centre, r, ts);
      for (int i = 0; i < n; ++i) {
        const Vec2 q = seg.a - centre + ts[i] * (seg.b - seg.a);
        const double delta = ccw_angle(k0, q);
        if (delta <= max_delta) hits->push_back({delta, r, seg.a3 + ts[i] * (seg.b3 - seg.a3), seg.n3});
      }
    }
  }
}

/// Pad face at Y = face (band Z in [z0, z1]) moving towards -Y by up to `max_delta`.
void translating_hits(const Section& s, double face, double z0, double z1, double max_delta, std::vector<Hit>* hits) {
  for (const auto& pt : s.points) {
    if (pt.p.y() < z0 || pt.p.y() > z1 || pt.p.x() > face) continue;
    const double delta = face - pt.p.x();
    if (delta <= max_delta) hits->push_back({delta, 1.0, pt.p3, pt.n3});
  }
  for (const auto& seg : s.segments) {
    for (double z : {z0, z1}) {
      const double da = seg.a.y() - z, db = seg.b.y() - z;
      if ((da < 0) == (db < 0) || da == db) continue;
      const double t = da / (da - db);
      const double y = seg.a.x() + t * (seg.b.x() - seg.a.x());
      if (y > face) continue;
      const double delta = face - y;
      if (delta <= max_delta) hits->push_back({delta, 1.0, seg.a3 + t * (seg.b3 - seg.a3), seg.n3});
    }
  }
}

/// The first touch and its patch (every hit within `tolerance` of arc or travel behind it):
/// the contact is the patch's centroid with its mean normal. False when nothing was hit.
bool first_contact(const std::vector<Hit>& hits, double tolerance, const Vec3& finger_push_G, double* delta,
                   Contact* contact) {
  if (hits.empty()) return false;
  double best = hits.front().delta;
  for (const auto& h : hits) best = std::min(best, h.delta);
  Vec3 p = Vec3::Zero(), n = Vec3::Zero();
  int count = 0;
  for (const auto& h : hits) {
    if ((h.delta - best) * h.radius > tolerance) continue;
    p += h.p3;
    n += h.n3;
    ++count;
  }
  contact->point_m = p / count;
  // A normal facing away from the finger (an edge or a back face at the touch) is replaced by
  // the finger face's: the finger can only push along its own face normal there.
  const Vec3 push = finger_push_G.normalized();
  contact->normal_out = n.norm() > 1e-12 && n.normalized().dot(-push) > 1e-3 ? Vec3(n.normalized()) : Vec3(-push);
  *delta = best;
  return true;
}

/// A strictly increasing function of ccw_angle(a, b) on [0, 2 pi), in [0, 4): the "diamond
/// angle" of (a . b, a x b). No atan2, so the closest of many candidate touches is cheap to find.
double ccw_pseudo_angle(const Vec2& a, const Vec2& b) {
  const double x = a.dot(b), y = cross2(a, b);
  if (x == 0 && y == 0) return 0;  // atan2(0, 0) = 0
  if (y >= 0) return x >= 0 ? y / (x + y) : 1 - x / (-x + y);
  return x < 0 ? 2 - y / (-x - y) : 3 + x / (x - y);
}

/// Smallest rotation (<= max_delta) at which the rectangle [a0, a1] x [b0, b1] about `centre`,
/// starting at angle 0, first touches the section; the closed forms of rotating_hits() without
/// recording the hits. The candidates are compared by pseudo-angle; atan2 runs once.
double first_touch_angle(const Section& s, const Vec2& centre, double a0, double a1, double b0, double b1,
                         double max_delta) {
  const Vec2 corners[4] = {{a0, b0}, {a1, b0}, {a1, b1}, {a0, b1}};
  double r_max = 0;
  for (const auto& k : corners) r_max = std::max(r_max, k.norm());
  const double r_max2 = r_max * r_max;
  // Distances from the centre that each rectangle edge covers: a circle outside them misses it.
  double edge_lo[4], edge_hi[4];
  for (int e = 0; e < 4; ++e) {
    const Vec2 &p = corners[e], &q = corners[(e + 1) % 4];
    const Vec2 d = q - p;
    const double t = std::clamp(-p.dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
    edge_lo[e] = (p + t * d).norm();
    edge_hi[e] = std::max(p.norm(), q.norm());
  }
  const double max_pseudo = ccw_pseudo_angle(Vec2(1, 0), Vec2(std::cos(max_delta), std::sin(max_delta)));
  double best = max_pseudo;
  Vec2 best_from(1, 0), best_to(1, 0);
  auto offer = [&](const Vec2& from, const Vec2& to) {
    const double p = ccw_pseudo_angle(from, to);
    if (p < best) best = p, best_from = from, best_to = to;
  };
  for (const auto& pt : s.points) {
    const Vec2 d0 = pt.p - centre;
    if (d0.squaredNorm() > r_max2) continue;
    if (d0.x() > a0 && d0.x() < a1 && d0.y() > b0 && d0.y() < b1) continue;
    const double r = d0.norm();
    for (int e = 0; e < 4; ++e) {
      if (r < edge_lo[e] || r > edge_hi[e]) continue;
      double ts[2];
      const int n = circle_segment(corners[e], corners[(e + 1) % 4], r, ts);
      for (int i = 0; i < n; ++i) offer(corners[e] + ts[i] * (corners[(e + 1) % 4] - corners[e]), d0);
    }
  }
  for (const auto& seg : s.segments) {
    const Vec2 a = seg.a - centre, b = seg.b - centre;
    if (a.squaredNorm() > r_max2 && b.squaredNorm() > r_max2) {
      // Both ends out of reach: only a segment passing within reach can be touched.
      const Vec2 d = b - a;
      const double t = std::clamp(-a.dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
      if ((a + t * d).squaredNorm() > r_max2) continue;
    }
    for (const auto& k : corners) {
      double ts[2];
      const int n = circle_segment(a, b, k.norm(), ts);
      for (int i = 0; i < n; ++i) offer(k, a + ts[i] * (b - a));
    }
  }
  return best < max_pseudo ? std::min(max_delta, ccw_angle(best_from, best_to)) : max_delta;
}

/// Proximal angle at which the straight finger (hinge at `hinge`, both phalanges) first touches,
/// or the stop.
double first_turn(const Section& sec, const Vec2& hinge, double t, double Lp, double Ld, double max_angle) {
  return first_touch_angle(sec, hinge, -0.5 * t, 0.5 * t, 0, Lp + Ld, max_angle);
}

/// Shift of the gripper along y_G at which both fingers first touch at the same proximal angle:
/// one actuator turns both fingers alike, so the first finger to touch pushes the object (or the
/// compliant arm gives) until the other touches too. Bisection: shifting towards +y_G delays the
/// +y finger and hastens the other.
double centring_shift(const Section sec[2], double hinge_y, double hinge_z, double t, double Lp, double Ld,
                      double max_angle, double max_shift) {
  auto imbalance = [&](double shift) {
    return first_turn(sec[0], Vec2(hinge_y + shift, hinge_z), t, Lp, Ld, max_angle) -
           first_turn(sec[1], Vec2(hinge_y - shift, hinge_z), t, Lp, Ld, max_angle);
  };
  double lo = -max_shift, hi = max_shift;
  double f_lo = imbalance(lo), f_hi = imbalance(hi);
  if (f_lo > 0 || f_hi < 0) return std::abs(f_lo) < std::abs(f_hi) ? lo : hi;  // no balance within reach
  // Illinois (regula falsi that halves the stale end's value): few evaluations on this
  // monotonic, piecewise smooth imbalance.
  int stale = 0;
  for (int i = 0; i < 40 && hi - lo > 2e-5; ++i) {
    const double x = f_hi != f_lo ? (lo * f_hi - hi * f_lo) / (f_hi - f_lo) : 0.5 * (lo + hi);
    const double mid = std::clamp(x, lo + 1e-6, hi - 1e-6);
    const double f = imbalance(mid);
    if (f == 0) return mid;
    if (f < 0) {
      lo = mid, f_lo = f;
      if (stale == -1) f_hi *= 0.5;
      stale = -1;
    } else {
      hi = mid, f_hi = f;
      if (stale == 1) f_lo *= 0.5;
      stale = 1;
    }
    if (std::abs(f) < 1e-6) return mid;  // balanced to a microradian
  }
  return 0.5 * (lo + hi);
}

Vec3 unproject_direction(const Vec2& d, double side) { return Vec3(0, side * d.x(), d.y()); }

/// Content hash of a mesh, a 64-bit word at a time (FNV-1a-style mixing): it runs on every check.
std::uint64_t mesh_hash(const Mesh& mesh) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint64_t w) { h = (h ^ w) * 1099511628211ull; h ^= h >> 29; };
  for (const auto& v : mesh.vertices_m) {
    for (int k = 0; k < 3; ++k) {
      std::uint64_t w;
      std::memcpy(&w, &v[k], sizeof w);
      mix(w);
    }
  }
  for (const auto& t : mesh.triangles) {
    mix((static_cast<std::uint64_t>(static_cast<std::uint32_t>(t[0])) << 32) | static_cast<std::uint32_t>(t[1]));
    mix(static_cast<std::uint32_t>(t[2]));
  }
  mix(mesh.vertices_m.size());
  return h;
}

}  // namespace

MeshFacts mesh_facts(const Mesh& mesh) {
  MeshFacts f;
  const auto& V = mesh.vertices_m;
  f.vertex_normals.assign(V.size(), Vec3::Zero());
  std::map<std::pair<int, int>, std::size_t> edge_index;
  double volume = 0, area = 0;
  Vec3 moment = Vec3::Zero(), surface_moment = Vec3::Zero();
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = V[t[0]], &b = V[t[1]], &c = V[t[2]];
    const Vec3 cr = (b - a).cross(c - a);  // twice the area, outward for counter-clockwise triangles
    f.triangle_normals.push_back(cr.norm() > 0 ? Vec3(cr.normalized()) : Vec3::UnitZ());
    for (int k = 0; k < 3; ++k) {
      f.vertex_normals[t[k]] += cr;
      const std::pair<int, int> key(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]));
      auto [it, fresh] = edge_index.emplace(key, f.edges.size());
      if (fresh) {
        f.edges.push_back({key.first, key.second});
        f.edge_normals.push_back(Vec3::Zero());
      }
      f.edge_normals[it->second] += cr;
    }
    const double v = a.dot(b.cross(c)) / 6.0;  // signed tetrahedron with the origin
    volume += v;
    moment += v * (a + b + c) / 4.0;
    area += 0.5 * cr.norm();
    surface_moment += 0.5 * cr.norm() * (a + b + c) / 3.0;
  }
  for (auto& n : f.vertex_normals) n = n.norm() > 0 ? Vec3(n.normalized()) : Vec3::UnitZ();
  for (auto& n : f.edge_normals) n = n.norm() > 0 ? Vec3(n.normalized()) : Vec3::UnitZ();
  // A closed mesh gives the solid's centre of mass; an open one (no enclosed volume) the surface's.
  f.centre_of_mass_m = std::abs(volume) > 1e-12 ? Vec3(moment / volume) : area > 0 ? Vec3(surface_moment / area) : Vec3::Zero();
  for (const auto& v : V) f.max_radius_m = std::max(f.max_radius_m, (v - f.centre_of_mass_m).norm());
  return f;
}

std::shared_ptr<const MeshFacts> cached_mesh_facts(const Mesh& mesh) {
  static std::mutex mutex;
  static std::vector<std::pair<std::uint64_t, std::shared_ptr<const MeshFacts>>> cache;
  const std::uint64_t key = mesh_hash(mesh);
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& [k, facts] : cache) {
      if (k == key) return facts;
    }
  }
  auto facts = std::make_shared<const MeshFacts>(mesh_facts(mesh));
  std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() >= 64) cache.erase(cache.begin());  // bounded over long experiments
  cache.emplace_back(key, facts);
  return facts;
}

std::vector<BoxG> open_gripper_boxes(const GripperModel& g, const Grasp& grasp) {
  std::vector<BoxG> boxes;
  for (const GripperBox& b : open_gripper_boxes_G(g, grasp.opening_width_m)) boxes.push_back({b.centre_G, 0.5 * b.size_m});
  return boxes;
}

bool box_overlaps_triangle(const BoxG& box, const Vec3& a0, const Vec3& b0, const Vec3& c0) {
  const Vec3 v[3] = {a0 - box.centre, b0 - box.centre, c0 - box.centre};
  const Vec3& h = box.half;
  for (int i = 0; i < 3; ++i) {  // the box's face normals
    const double lo = std::min({v[0][i], v[1][i], v[2][i]}), hi = std::max({v[0][i], v[1][i], v[2][i]});
    if (lo > h[i] || hi < -h[i]) return false;
  }
  const Vec3 e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  const Vec3 n = e[0].cross(e[1]);  // the triangle's plane
  if (std::abs(n.dot(v[0])) > h.dot(n.cwiseAbs())) return false;
  for (int i = 0; i < 3; ++i) {  // edge x box axis
    for (int k = 0; k < 3; ++k) {
      const Vec3 axis = Vec3::Unit(k).cross(e[i]);
      if (axis.squaredNorm() < 1e-30) continue;
      const double p0 = axis.dot(v[0]), p1 = axis.dot(v[1]), p2 = axis.dot(v[2]);
      const double r = h.dot(axis.cwiseAbs());
      if (std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r) return false;
    }
  }
  return true;
}

ClosingResult close_gripper(const GripperModel& g, const Grasp& grasp, const std::vector<Vec3>& V, const Mesh& mesh,
                            const MeshFacts& facts, const Eigen::Matrix3d& R_G_object, const ClosingConfig& config) {
  ClosingResult out;
  const double t = g.finger_thickness_m;
  std::vector<Hit> hits;
  Section sections[2];
  sections[0] = slab_section(V, mesh, facts, R_G_object, 0.5 * finger_width_m(g, 0), 1.0);
  if (finger_width_m(g, 1) == finger_width_m(g, 0)) {
    sections[1] = mirrored(sections[0]);  // the same slab, seen from the -y side
  } else {
    sections[1] = slab_section(V, mesh, facts, R_G_object, 0.5 * finger_width_m(g, 1), -1.0);
  }
  double shift = 0;  // of the under-actuated gripper along y_G, so that both fingers touch alike
  if (g.type == GripperType::under_actuated && config.couple_fingers) {
    const double half_open = 0.5 * g.max_opening_m;  // the open hand (r1 for a C-shape gripper)
    const Vec3 hinge = proximal_hinge_G(g, 0);
    shift = centring_shift(sections, hinge.y(), hinge.z(), t, g.proximal_length_m, g.distal_length_m,
                           config.proximal_max_angle_rad, half_open);
  }
  out.shift_m = shift;
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    const Section& sec = sections[side];
    std::vector<double> joints;
    if (g.type == GripperType::parallel_jaw) {
      const double face = open_pad_face_m(g, grasp.opening_width_m);
      const double z0 = -g.palm_offset_m, z1 = z0 + g.finger_depth_m;
      hits.clear();
      translating_hits(sec, face, z0, z1, face - config.min_pad_gap_m, &hits);
      Contact c;
      double delta = 0;
      const bool touched = first_contact(hits, config.patch_tolerance_m, Vec3(0, -s, 0), &delta, &c);
      if (touched) {
        c.side = side;
        c.link = 0;
        out.contacts.push_back(c);
      }
      joints.push_back(touched ? face - delta : config.min_pad_gap_m);
    } else {
      // Proximal hinge turns the straight finger until a phalanx touches or the stop; then the
      // distal hinge turns on alone, unless the distal phalanx already touched.
      const double Lp = g.proximal_length_m, Ld = g.distal_length_m;
      const Vec3 hinge_G = proximal_hinge_G(g, side);
      const Vec2 hinge(s * hinge_G.y() + s * shift, hinge_G.z());
      hits.clear();
      rotating_hits(sec, hinge, -0.5 * t, 0.5 * t, 0, Lp, 0.0, config.proximal_max_angle_rad, &hits);
      std::vector<Hit> distal_hits;
      rotating_hits(sec, hinge, -0.5 * t, 0.5 * t, Lp, Lp + Ld, 0.0, config.proximal_max_angle_rad, &distal_hits);
      double dp = config.proximal_max_angle_rad, dd = config.proximal_max_angle_rad;
      for (const auto& h : hits) dp = std::min(dp, h.delta);
      for (const auto& h : distal_hits) dd = std::min(dd, h.delta);
      const double theta_p = std::min(dp, dd);
      auto push_at = [&](double angle) { return unproject_direction(rotate(Vec2(-1, 0), angle), s); };
      Contact c;
      double delta = 0;
      bool distal_touched = false;
      if (dp <= theta_p + 1e-12 && first_contact(hits, config.patch_tolerance_m, push_at(theta_p), &delta, &c)) {
        c.side = side;
        c.link = 0;
        out.contacts.push_back(c);
      }
      if (dd <= theta_p + 1e-12 && first_contact(distal_hits, config.patch_tolerance_m, push_at(theta_p), &delta, &c)) {
        c.side = side;
        c.link = 1;
        out.contacts.push_back(c);
        distal_touched = true;
      }
      double theta_d = 0;
      if (!distal_touched) {
        const Vec2 distal_hinge = hinge + rotate(Vec2(0, Lp), theta_p);
        hits.clear();
        rotating_hits(sec, distal_hinge, -0.5 * t, 0.5 * t, 0, Ld, theta_p, config.distal_max_angle_rad, &hits);
        theta_d = config.distal_max_angle_rad;
        for (const auto& h : hits) theta_d = std::min(theta_d, h.delta);
        if (first_contact(hits, config.patch_tolerance_m, push_at(theta_p + theta_d), &delta, &c)) {
          c.side = side;
          c.link = 1;
          out.contacts.push_back(c);
        }
      }
      joints = {theta_p, theta_d};
    }
    out.joints.push_back(joints);
  }
  return out;
}

}  // namespace graspbench::wrench_check
