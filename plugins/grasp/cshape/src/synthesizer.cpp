// Steps 4-8 and the Fig. 4 outline of Lei et al. 2018, "A novel algorithm for fast grasping of
// unknown objects using C-shape configuration", section II. Frames and closed forms follow
// docs/cshape.md (the C-shape frame of Fig. 2; the camera frame for all points).
#include <cshape/synthesizer.hpp>

#include <graspbench/rng.hpp>
#include <graspbench/error.hpp>
#include <graspbench/gripper.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

namespace cshape {

namespace {

using clock_type = std::chrono::steady_clock;

inline double seconds_between(clock_type::time_point a, clock_type::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// Any unit vector perpendicular to n (for the fixed plane basis b1).
Eigen::Vector3f any_perpendicular(const Eigen::Vector3f& n) {
  const Eigen::Vector3f helper =
      std::abs(n.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
  return n.cross(helper).normalized();
}

/// Height of one slice of the local set (gather_local); an implementation detail of the pruning.
constexpr float kZSlice_m = 0.005f;

/// Index range [begin, end) of the local points in the slices overlapping [z_lo, z_hi].
std::pair<std::size_t, std::size_t> points_between(const Workspace& ws, float z_lo, float z_hi) {
  const std::size_t slices = ws.slice_start.size() - 1;
  auto slice_of = [&](float z) -> std::size_t {
    const float s = (ws.z_top_m - z) / kZSlice_m;
    if (s <= 0.0f) return 0;
    return std::min(slices - 1, std::size_t(s));
  };
  if (ws.lz.empty()) return {0, 0};
  return {ws.slice_start[slice_of(z_hi)], ws.slice_start[slice_of(z_lo) + 1]};
}

/// Uniform integer in [0, n): the framework's fixed algorithm, the same numbers on every standard
/// library (std::uniform_int_distribution's algorithm is implementation-defined).
std::uint64_t draw_below(graspbench::Rng& rng, std::uint64_t n) { return graspbench::uniform_index(rng, n); }

/// Extension (gripper fit): how far below the C-shape centre the object chord is measured.
double fit_depth(const Model& model) {
  return model.config.fit_depth_m > 0.0 ? model.config.fit_depth_m : 2.0 * model.dims.r2_m;
}

/// Extension: the expected hold of a survivor, the logistic model of docs/cshape.md ("Extension:
/// ranking by expected hold"); lengths enter in cm so the weights read per centimetre.
double hold_probability(const CShapeConfig& c, const CShapeDims& d, const Candidate& k) {
  const double z = c.hold_bias + c.hold_w_sigma * k.sigma_rad / M_PI + c.hold_w_variance * 100.0 * k.variance_m +
                   c.hold_w_fit * k.fit_chord_m / (2.0 * d.r1_m) +
                   c.hold_w_depth * k.insertion_depth_m / (d.r1_m + d.r2_m) +
                   c.hold_w_offset_approach * 100.0 * k.offset_approach_m +
                   c.hold_w_offset_closing * 100.0 * k.offset_closing_m + c.hold_w_gravity * k.gravity_cos +
                   c.hold_w_support * k.support_fraction;
  return 1.0 / (1.0 + std::exp(-z));
}

/// Extension: is the palm box known (a gripper with a palm size)?
bool palm_known(const Model& model) { return model.dims.palm_size_m.minCoeff() > 0.0; }

/// Extension: the lowest signed distance above the table plane (camera frame, unit normal) of the
/// gripper volume with its centre at `centre`: the fingers' hull (C_c's disc r2 cut at the mouth
/// chord, over |x| <= w/2), the palm box, and both swept from the pre-grasp pose.
double table_lowest(const Model& model, const Eigen::Vector4d& plane, const Eigen::Vector3d& centre,
                    const Eigen::Vector3f& X, const Eigen::Vector3f& Y, const Eigen::Vector3d& n) {
  const CShapeDims& d = model.dims;
  const Eigen::Vector3d nt = plane.head<3>();
  const Eigen::Vector3d half_palm = 0.5 * d.palm_size_m;
  const double ax = nt.dot(X.cast<double>()), ay = nt.dot(Y.cast<double>()), az = nt.dot(n);
  const double dist_centre = nt.dot(centre) + plane[3];
  double lowest = dist_centre - 0.5 * d.width_m * std::abs(ax) + cshape_hull_min_2d(d.r1_m, d.r2_m, ay, az, d.finger_tip_m);
  if (palm_known(model)) {  // the palm box, its centre (off + depth/2) behind the grasp centre along n
    lowest = std::min(lowest, dist_centre + (d.palm_offset_m + half_palm.z()) * az - half_palm.x() * std::abs(ax) -
                                  half_palm.y() * std::abs(ay) - half_palm.z() * std::abs(az));
  }
  // The sweep from the pre-grasp pose (translation by pre n down to 0) is lowest at one end:
  // the signed distance of a translated convex body is linear in the translation.
  return lowest + std::min(0.0, model.config.reach_pregrasp_offset_m * az);
}

/// Extension beyond the paper (docs/cshape.md, "Extension: reachability"): can the real gripper
/// reach the C-shape pose of a Step 7 survivor? All in the camera frame; the grasp frame is
/// x_G = -X, y_G = Y, z_G = -n, its origin c = p0 + zc n, the pre-grasp pose c + pre n.
/// Allocates nothing.
Reject reach_check(const Model& model, Workspace& ws, float ct, float st, const Eigen::Vector3f& X,
                   const Eigen::Vector3f& Y, double zc, Candidate& cand) {
  const CShapeConfig& c = model.config;
  const CShapeDims& d = model.dims;
  const bool palm = palm_known(model);
  const double pre = c.reach_pregrasp_offset_m;
  const double off = d.palm_offset_m;
  const Eigen::Vector3d half_palm = 0.5 * d.palm_size_m;

  if (ws.table_plane_camera) {
    const Eigen::Vector3d n = ws.n0.cast<double>();
    const Eigen::Vector3d centre = ws.p0.cast<double>() + zc * n;
    const double az = ws.table_plane_camera->head<3>().dot(n);
    // z_G = -n: its elevation above the table plane (-pi/2 = straight down onto the table).
    cand.approach_elevation_rad = std::asin(std::clamp(-az, -1.0, 1.0));
    if (cand.approach_elevation_rad > c.reach_max_approach_elevation_rad) return Reject::approach_angle;
    if (c.reach_table_check) {
      const double lowest = table_lowest(model, *ws.table_plane_camera, centre, X, Y, n);
      cand.table_distance_m = lowest;
      if (lowest < c.reach_table_clearance_m) return Reject::table;
    }
  }

  if (!(c.reach_palm_check || c.reach_sweep_check)) return Reject::none;
  // Object points (seen and C_unseen) of the local set, in C coordinates relative to the centre.
  const float fzc = float(zc);
  const float* lu = ws.lu.data();
  const float* lv = ws.lv.data();
  const float* lz = ws.lz.data();
  const float inflate = float(c.reach_object_clearance_m);
  const float px = float(half_palm.x()) + inflate, py = float(half_palm.y()) + inflate;
  const float p_lo = float(off) - inflate, p_hi = float(off + d.palm_size_m.z()) + inflate;
  if (palm && c.reach_palm_check) {  // palm box at the grasp pose: Z_c in [off, off + depth]
    const auto [begin, end] = points_between(ws, fzc + p_lo, fzc + p_hi);
    for (std::size_t i = begin; i < end; ++i) {
      const float zr = lz[i] - fzc;
      if (zr < p_lo || zr > p_hi) continue;
      const float x = ct * lu[i] + st * lv[i];
      if (std::abs(x) > px) continue;
      const float y = -st * lu[i] + ct * lv[i];
      if (std::abs(y) <= py) return Reject::palm;
    }
  }
  if (c.reach_sweep_check && pre > 0.0) {
    // What the approach passes through beyond the final pose (Step 6 and the palm check cover
    // that): the palm box stretched by pre along n, and above each finger column |y| <= r2 of
    // C_c the band (sqrt(r2^2 - y^2), sqrt(r2^2 - y^2) + pre] its outer surface sweeps.
    const float fpre = float(pre), fr2 = float(d.r2_m), half_w = float(0.5 * d.width_m);
    const float z_hi = std::max(palm ? p_hi : 0.0f, fr2) + fpre;
    const float z_lo = std::min(palm ? p_lo : 0.0f, 0.0f);
    const auto [begin, end] = points_between(ws, fzc + z_lo, fzc + z_hi);
    for (std::size_t i = begin; i < end; ++i) {
      const float zr = lz[i] - fzc;
      if (zr < z_lo || zr > z_hi) continue;
      const float x = ct * lu[i] + st * lv[i];
      const float y = -st * lu[i] + ct * lv[i];
      if (palm && zr >= p_lo && zr <= p_hi + fpre && std::abs(x) <= px && std::abs(y) <= py)
        return Reject::sweep;
      if (std::abs(x) <= half_w && std::abs(y) <= fr2) {
        const float top = std::sqrt(std::max(0.0f, fr2 * fr2 - y * y));
        if (zr > top && zr <= top + fpre) return Reject::sweep;
      }
    }
  }
  return Reject::none;
}

}  // namespace

namespace {

std::string text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// The gripper file's `plugins.cshape` section, read strictly: {r1_m, r2_m[, width_m]} and the
/// checks that tie the C-shape to the hand (its opening, fingers and palm). Throws ConfigError
/// naming the gripper file, line and key.
void read_gripper_section(const graspbench::GripperModel& g, CShapeDims* dims) {
  const std::optional<graspbench::ConfigMap> section = graspbench::plugin_section(g, "cshape");
  if (!section) return;
  const graspbench::ConfigMap& c = *section;
  dims->r1_m = c.get_real("r1_m", 0.0, 1.0);
  dims->r2_m = c.get_real("r2_m", 0.0, 1.0);
  dims->width_m = c.get_real("width_m", g.width_m, 0.0, 1.0);
  if (!(dims->r1_m > 0.0)) throw c.error("r1_m", "must be > 0");
  if (dims->r2_m <= dims->r1_m)
    throw c.error("r2_m", "must be larger than r1_m = " + text(dims->r1_m) + " (the C-shape's outer radius)");
  if (!(dims->width_m > 0.0)) throw c.error("width_m", "must be > 0");
  if (g.width_m > 0.0 && std::abs(dims->width_m - g.width_m) > 1e-9)
    throw c.error("width_m", "differs from fingers.width_m = " + text(g.width_m) + " (the same finger width)");
  if (g.type == graspbench::GripperType::under_actuated) {
    if (g.max_opening_m + 1e-12 < 2.0 * dims->r1_m)
      throw c.error("r1_m", "makes the C-shape opening 2 r1 wider than fingers.max_opening_m = " + text(g.max_opening_m));
    if (g.proximal_length_m + g.distal_length_m < dims->r1_m)
      throw c.error("r1_m", "is more than the fingers reach round (proximal + distal = " +
                                text(g.proximal_length_m + g.distal_length_m) + " m)");
    if (g.palm_offset_m + 1e-12 < dims->r1_m)
      throw c.error("r1_m", "puts the palm (palm.offset_m = " + text(g.palm_offset_m) + ") inside the inner circle");
  }
  c.finish();
}

}  // namespace

std::string resolve_dims(const CShapeConfig& c, const graspbench::GripperModel* g, CShapeDims* dims) {
  *dims = CShapeDims{};
  if (g) {
    try {
      read_gripper_section(*g, dims);
    } catch (const graspbench::ConfigError& e) {
      return e.what();
    }
  }
  if (g && dims->width_m <= 0.0) dims->width_m = g->width_m;  // no section: the fingers' width
  if (c.r1_m > 0.0) dims->r1_m = c.r1_m;
  if (c.r2_m > 0.0) dims->r2_m = c.r2_m;
  if (c.width_m > 0.0) dims->width_m = c.width_m;
  // Extension: the palm box of the reachability checks (unknown without a gripper).
  dims->palm_size_m = g ? g->palm_size_m : Eigen::Vector3d::Zero();
  dims->palm_offset_m = g ? g->palm_offset_m : 0.0;
  // Extension: the table checks cut the fingers' hull where the real open fingers end.
  dims->finger_tip_m = g ? std::max(0.0, g->proximal_length_m + g->distal_length_m - g->palm_offset_m) : 0.0;
  const std::string who = g ? "gripper '" + g->name + "'" : "no gripper in the request";
  if (dims->r1_m <= 0.0 || dims->r2_m <= 0.0 || dims->width_m <= 0.0) {
    std::ostringstream m;
    m << "C-shape dimensions unknown (" << who << ": r1 = " << dims->r1_m << " m, r2 = " << dims->r2_m
      << " m, w = " << dims->width_m << " m); give the gripper file a `plugins: {cshape: {r1_m, r2_m}}` "
      << "section or set the r1_m/r2_m/width_m parameters";
    return m.str();
  }
  if (dims->r1_m >= dims->r2_m) {
    std::ostringstream m;
    m << "C-shape needs r1 < r2 (" << who << ": r1 = " << dims->r1_m << " m, r2 = " << dims->r2_m << " m)";
    return m.str();
  }
  return {};
}

void gather_local(const Model& model, Workspace& ws, const Eigen::Vector3f& p,
                  const Eigen::Vector3f& n_in, const Eigen::Vector3f* first_axis) {
  const CShapeDims& d = model.dims;
  const Eigen::Vector3f n = n_in.normalized();
  ws.p0 = p;
  ws.n0 = n;
  ws.b1 = any_perpendicular(n);
  ws.b2 = n.cross(ws.b1);  // (b1, b2, n) right-handed
  // Points farther than sqrt((w/2)^2 + r2^2) from the approach line can never be inside the
  // C-shape slab within r2 of its axis. Points lower than -(r1 + r2 + leaf) along n never matter
  // either: a geometry point lies within a leaf of the sample point, near y = 0, so
  // Z_c,max >= -r1 - leaf, and Steps 6-7 look no lower than r2 below the centre.
  // Extension: the palm checks also need the points within the palm's half diagonal.
  // Extension: the fit band (|x| <= max(w/2, r1)) needs the points within r1 of it too.
  const double band = std::max(0.5 * d.width_m, d.r1_m);
  double reach2_d = band * band + d.r2_m * d.r2_m;
  if (palm_known(model) && (model.config.reach_palm_check || model.config.reach_sweep_check)) {
    const double hx = 0.5 * d.palm_size_m.x() + model.config.reach_object_clearance_m;
    const double hy = 0.5 * d.palm_size_m.y() + model.config.reach_object_clearance_m;
    reach2_d = std::max(reach2_d, hx * hx + hy * hy);
  }
  const float reach2 = float(reach2_d);
  // Extension: the object chord (fit check, hold terms) is measured down to fit_depth below the
  // centre; the paper's steps and the reach checks look no lower than r2 and ignore the rest.
  const double below_centre = std::max(d.r2_m, fit_depth(model));
  const float z_floor = float(-(d.r1_m + below_centre + model.config.geometry_leaf_m));
  const double local_r = model.config.local_radius_m > 0.0 ? model.config.local_radius_m : d.r2_m;
  const float local_r2 = float(local_r * local_r);

  const std::size_t total = ws.geometry.size() + ws.unseen.size();
  ws.lu.resize(total); ws.lv.resize(total); ws.lz.resize(total); ws.lseen.resize(total);
  std::size_t m = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  std::size_t local_count = 0;
  auto take = [&](const Eigen::Vector3f& q, bool seen) {
    const Eigen::Vector3f dq = q - p;
    const float z = dq.dot(n);
    const float r2 = dq.squaredNorm();
    if (seen && r2 <= local_r2) {  // Step 4: the local cloud for the principal axis
      const Eigen::Vector3d dd = dq.cast<double>();
      sum += dd;
      outer.noalias() += dd * dd.transpose();
      ++local_count;
    }
    if (z < z_floor || r2 - z * z > reach2) return;
    ws.lu[m] = dq.dot(ws.b1);
    ws.lv[m] = dq.dot(ws.b2);
    ws.lz[m] = z;
    ws.lseen[m] = seen ? 1 : 0;
    ++m;
  };
  for (const auto& q : ws.geometry) take(q, true);
  for (const auto& q : ws.unseen) take(q, false);
  ws.lu.resize(m); ws.lv.resize(m); ws.lz.resize(m); ws.lseen.resize(m);

  // Order the local set by height along n, top first, in slices of kZSlice_m (a counting sort,
  // O(m)): Step 5 can then stop once no lower point can raise Z_c,max, and Steps 6-7 visit only
  // the slices within r2 of the centre. The result does not depend on the slice width.
  float z_top = -std::numeric_limits<float>::infinity(), z_bottom = -z_top;
  for (std::size_t i = 0; i < m; ++i) {
    z_top = std::max(z_top, ws.lz[i]);
    z_bottom = std::min(z_bottom, ws.lz[i]);
  }
  const std::size_t slices = m == 0 ? 1 : std::size_t((z_top - z_bottom) / kZSlice_m) + 1;
  ws.z_top_m = m == 0 ? 0.0f : z_top;
  ws.slice_start.assign(slices + 1, 0);
  auto slice_of = [&](float z) { return std::min(slices - 1, std::size_t((ws.z_top_m - z) / kZSlice_m)); };
  for (std::size_t i = 0; i < m; ++i) ++ws.slice_start[slice_of(ws.lz[i]) + 1];
  for (std::size_t k = 0; k < slices; ++k) ws.slice_start[k + 1] += ws.slice_start[k];
  ws.su.resize(m); ws.sv.resize(m); ws.sz.resize(m); ws.sseen.resize(m);
  ws.slice_fill.assign(ws.slice_start.begin(), ws.slice_start.end() - 1);
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t j = ws.slice_fill[slice_of(ws.lz[i])]++;
    ws.su[j] = ws.lu[i]; ws.sv[j] = ws.lv[i]; ws.sz[j] = ws.lz[i]; ws.sseen[j] = ws.lseen[i];
  }
  ws.lu.swap(ws.su); ws.lv.swap(ws.sv); ws.lz.swap(ws.sz); ws.lseen.swap(ws.sseen);

  // Step 4: the first C-shape axis is the principal axis of the local cloud, projected onto the
  // plane normal to the approach (Fig. 9(b)).
  Eigen::Vector3f axis = Eigen::Vector3f::Zero();
  if (first_axis) {
    axis = *first_axis;
  } else if (local_count >= 3) {
    const Eigen::Vector3d mean = sum / double(local_count);
    const Eigen::Matrix3d cov = outer / double(local_count) - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(cov);
    axis = eig.eigenvectors().col(2).cast<float>();  // largest eigenvalue last
  }
  axis -= axis.dot(n) * n;
  ws.first_axis_angle_rad = axis.norm() > 1e-6f ? std::atan2(double(axis.dot(ws.b2)), double(axis.dot(ws.b1))) : 0.0;

  // Per-candidate buffers sized once per normal (capacity is kept across normals and calls).
  ws.hull_pts.resize(m); ws.hull_idx.resize(m + 1);
  const std::size_t bins = std::size_t(model.config.side_bins);
  ws.bin_min_y.resize(bins); ws.bin_min_x.resize(bins); ws.bin_max_y.resize(bins); ws.bin_max_x.resize(bins);
  ws.side_a.resize(bins); ws.side_b.resize(bins);
}

Candidate evaluate_candidate(const Model& model, Workspace& ws, double rotation_rad) {
  const CShapeConfig& c = model.config;
  const double r1 = model.dims.r1_m, r2 = model.dims.r2_m;
  const float half_w = float(0.5 * model.dims.width_m);
  Candidate cand;
  cand.rotation_rad = rotation_rad;
  auto t0 = clock_type::now();

  // Step 4: X_c at angle theta in the plane basis, Z_c = n, Y_c = Z_c x X_c.
  const double theta = ws.first_axis_angle_rad + rotation_rad;
  const float ct = float(std::cos(theta)), st = float(std::sin(theta));
  const Eigen::Vector3f X = ct * ws.b1 + st * ws.b2;
  const Eigen::Vector3f Y = ws.n0.cross(X);
  cand.x_axis_camera = X.cast<double>();
  cand.y_axis_camera = Y.cast<double>();
  // Step 6's slab Omega_[-0.5w, 0.5w] (the paper's subscript misprints 0.5w as -0.5w), which is
  // also Step 5's "covered points": x = d.X, y = d.Y with X = ct b1 + st b2, Y = -st b1 + ct b2.
  // The slab is not stored: each pass below recomputes (x, y) from (u, v), which is cheaper than
  // compacting it, and Step 6 exits at the first collision.
  const std::size_t n_local = ws.lu.size();
  const float* lu = ws.lu.data();
  const float* lv = ws.lv.data();
  const float* lz = ws.lz.data();
  auto t1 = clock_type::now();
  ws.times.configure += seconds_between(t0, t1);

  // Step 5, eq. (7): Z_c,max = max over projected points (y_p, z_p), |y_p| < r1, of
  // min(Z1, Z2) = z_p - sqrt(r1^2 - y_p^2): the earliest contact while descending along -Z.
  double zc = -std::numeric_limits<double>::infinity();
  std::size_t m = 0;
  if (c.centre_method == CentreMethod::hull) {
    // The paper: convex hull of the YOZ projection first, then the circles at its vertices.
    for (std::size_t i = 0; i < n_local; ++i) {
      const float x = ct * lu[i] + st * lv[i];
      if (std::abs(x) > half_w) continue;
      ws.hull_pts[m++] = Eigen::Vector2f(-st * lu[i] + ct * lv[i], lz[i]);
    }
    const std::size_t h = convex_hull_2d(ws.hull_pts.data(), m, ws.hull_idx.data());
    cand.hull_points = int(h);
    for (std::size_t k = 0; k < h; ++k) {
      const Eigen::Vector2f& q = ws.hull_pts[ws.hull_idx[k]];
      double z = 0.0;
      if (contact_centre_z(r1, q.x(), q.y(), &z)) zc = std::max(zc, z);
    }
  } else {
    // Points come top slice first; z - sqrt(.) <= z, so once a whole slice lies at or below the
    // best centre found, no later point can raise it.
    const float fr1sq = float(r1 * r1);
    float best = -std::numeric_limits<float>::infinity();
    const std::size_t slices = ws.slice_start.size() - 1;
    for (std::size_t k = 0; k < slices; ++k) {
      if (ws.z_top_m - float(k) * kZSlice_m <= best) break;
      for (std::size_t i = ws.slice_start[k]; i < ws.slice_start[k + 1]; ++i) {
        if (lz[i] <= best) continue;
        const float x = ct * lu[i] + st * lv[i];
        if (std::abs(x) > half_w) continue;
        const float y = -st * lu[i] + ct * lv[i];
        const float sq = fr1sq - y * y;
        if (sq <= 0.0f) continue;  // |y| >= r1: outside the opening, no intersection
        best = std::max(best, lz[i] - std::sqrt(sq));
      }
    }
    zc = best;
  }
  (void)m;
  auto t2 = clock_type::now();
  ws.times.centre += seconds_between(t1, t2);
  if (!std::isfinite(zc)) {  // nothing within the opening (cannot happen with the sample point)
    cand.reject = Reject::no_contact;
    return cand;
  }
  // Extension (reach_stop_at_table): a C coming down onto a low object stops where its fingers
  // reach the table clearance instead of driving on to the first contact: the object then sits
  // lower in the mouth, between the fingertips. The distance to the plane is linear in zc.
  if (c.reach_stop_at_table && c.reach_table_check && ws.table_plane_camera) {
    const Eigen::Vector3d n = ws.n0.cast<double>();
    const double az = ws.table_plane_camera->head<3>().dot(n);
    if (az > 0.1) {  // approaching from above: raising the centre lifts the gripper
      const Eigen::Vector3d centre = ws.p0.cast<double>() + zc * n;
      const double lowest = table_lowest(model, *ws.table_plane_camera, centre, X, Y, n);
      if (lowest < c.reach_table_clearance_m) {
        const double raise = (c.reach_table_clearance_m - lowest) / az + 1e-5;
        if (raise <= r2) {
          zc += raise;
          cand.table_raise_m = raise;
        }
      }
    }
  }
  cand.centre_z_m = zc;

  // Step 6: any slab point, seen (C'_obj) or unseen (C_unseen), inside C_c rejects.
  {
    const float fzc = float(zc), fr1 = float(r1), fr2 = float(r2), margin = float(c.collision_margin_m);
    const auto [begin, end] = points_between(ws, fzc - fr2, fzc + fr2);
    for (std::size_t i = begin; i < end; ++i) {
      const float zr = lz[i] - fzc;
      if (zr > fr2 || zr < -fr2) continue;  // outside C_out whatever x and y are
      const float x = ct * lu[i] + st * lv[i];
      const float y = -st * lu[i] + ct * lv[i];
      if (!in_cshape(fr1, fr2, half_w, x, y, zr, margin)) continue;  // eq. (1)
      cand.reject = Reject::collision;
      ws.times.collision += seconds_between(t2, clock_type::now());
      return cand;
    }
  }
  auto t3 = clock_type::now();
  ws.times.collision += seconds_between(t2, t3);

  // Extension (gripper fit): the seen object's chord along Y_c within the slab, from the C's top
  // down to fit_depth below the centre, must leave fit_margin_m of the opening 2 r1 free. It is
  // measured with the check off too (a hold term); the paper's steps never see it.
  {
    const float fzc = float(zc), top = float(r2), depth = float(fit_depth(model));
    // The band along X_c is at least r1 wide on each side, not just the fingers' w/2: in a band
    // of w/2 a box corner fits between the fingers, which then squeeze it out along X_c.
    const float band = std::max(half_w, float(r1));
    const std::uint8_t* seen = ws.lseen.data();
    float y_lo = std::numeric_limits<float>::infinity(), y_hi = -y_lo;
    const auto [begin, end] = points_between(ws, fzc - depth, fzc + top);
    for (std::size_t i = begin; i < end; ++i) {
      if (!seen[i]) continue;
      const float zr = lz[i] - fzc;
      if (zr > top || zr < -depth) continue;
      const float x = ct * lu[i] + st * lv[i];
      if (std::abs(x) > band) continue;
      const float y = -st * lu[i] + ct * lv[i];
      y_lo = std::min(y_lo, y);
      y_hi = std::max(y_hi, y);
    }
    cand.fit_chord_m = y_hi > y_lo ? double(y_hi - y_lo) : 0.0;
    ws.times.fit += seconds_between(t3, clock_type::now());
    if (c.fit_check && cand.fit_chord_m > 2.0 * r1 - c.fit_margin_m) {
      cand.reject = Reject::fit;
      return cand;
    }
    t3 = clock_type::now();
  }

  // Step 7: the two grasp sides. The enveloped seen points (inside the inner circle or the
  // opening below it) are projected to XOY and binned along X; per bin, the extreme point towards
  // each finger (-Y_c, +Y_c) is a side point (docs/cshape.md). C_unseen is not a surface the
  // fingers touch, so it is left out here.
  const int bins = c.side_bins;
  const float inf = std::numeric_limits<float>::infinity();
  std::fill(ws.bin_min_y.begin(), ws.bin_min_y.end(), inf);
  std::fill(ws.bin_max_y.begin(), ws.bin_max_y.end(), -inf);
  const float fr1 = float(r1), fr2 = float(r2), fzc = float(zc);
  const float bin_scale = float(bins) / (2.0f * half_w);
  const std::uint8_t* seen = ws.lseen.data();
  const auto [begin, end] = points_between(ws, fzc - fr2, fzc + fr2);
  int reach = 0;
  float env_lo = inf, env_hi = -inf;  // extension: the enveloped points' extent along Z_c
  for (std::size_t i = begin; i < end; ++i) {
    const float zr = lz[i] - fzc;
    if (zr > fr2 || zr < -fr2) continue;
    const float x = ct * lu[i] + st * lv[i];
    if (std::abs(x) > half_w) continue;
    ++reach;  // a slab point within r2 of the centre height
    if (!seen[i] || zr > fr1) continue;
    const float y = -st * lu[i] + ct * lv[i];
    const bool in_disc = y * y + zr * zr < fr1 * fr1;
    const bool in_opening = std::abs(y) <= fr1 && zr <= 0.0f;
    if (!in_disc && !in_opening) continue;
    env_lo = std::min(env_lo, zr);
    env_hi = std::max(env_hi, zr);
    const std::size_t b = std::size_t(std::clamp(int((x + half_w) * bin_scale), 0, bins - 1));
    if (y < ws.bin_min_y[b]) { ws.bin_min_y[b] = y; ws.bin_min_x[b] = x; }
    if (y > ws.bin_max_y[b]) { ws.bin_max_y[b] = y; ws.bin_max_x[b] = x; }
  }
  cand.slab_points = reach;
  cand.insertion_depth_m = env_hi > env_lo ? double(env_hi - env_lo) : 0.0;
  LineFit fits[2];
  float span_lo = inf, span_hi = -inf;
  for (int side = 0; side < 2; ++side) {
    std::size_t k = 0;
    for (int b = 0; b < bins; ++b) {
      const float y = side == 0 ? ws.bin_min_y[std::size_t(b)] : ws.bin_max_y[std::size_t(b)];
      if (!std::isfinite(y)) continue;
      ws.side_a[k] = side == 0 ? ws.bin_min_x[std::size_t(b)] : ws.bin_max_x[std::size_t(b)];
      ws.side_b[k] = y;
      ++k;
      span_lo = std::min(span_lo, y);
      span_hi = std::max(span_hi, y);
    }
    cand.side_points[side] = int(k);
    fits[side] = fit_line_tls(ws.side_a.data(), ws.side_b.data(), k);
  }
  cand.object_width_m = span_hi > span_lo ? double(span_hi - span_lo) : 0.0;
  if (cand.side_points[0] < c.min_side_points || cand.side_points[1] < c.min_side_points ||
      !fits[0].valid || !fits[1].valid) {
    cand.reject = Reject::no_contact;  // a finger would close on (almost) nothing
    ws.times.geometry += seconds_between(t3, clock_type::now());
    return cand;
  }
  // v = sum d_i: distances of the side points to their fitted side lines.
  cand.variance_m = fits[0].sum_distance_m + fits[1].sum_distance_m;
  auto t4 = clock_type::now();
  ws.times.geometry += seconds_between(t3, t4);
  if (cand.variance_m > c.variance_max_m) {
    cand.reject = Reject::geometry;
    return cand;
  }

  // Extension beyond the paper: can the real gripper (palm, fingers, approach) get there?
  cand.reject = reach_check(model, ws, ct, st, X, Y, zc, cand);
  const auto t5 = clock_type::now();
  ws.times.reach += seconds_between(t4, t5);
  t4 = t5;
  if (cand.reject != Reject::none) return cand;

  // Step 8: sigma = |atan k_theta| + |atan k_xi|, slopes against the closing axis Y_c
  // (docs/cshape.md: sides perpendicular to the closing force give pi/2 each, sigma = pi).
  cand.sigma_rad = side_angle_from_closing_rad(fits[0].direction) +
                   side_angle_from_closing_rad(fits[1].direction);

  // Extension: the remaining hold terms and the expected hold (docs/cshape.md).
  const Eigen::Vector3f centre = ws.p0 + fzc * ws.n0;
  const Eigen::Vector3f to_centroid = ws.visible_centroid_camera - centre;
  cand.offset_approach_m = std::abs(double(to_centroid.dot(ws.n0)));
  cand.offset_closing_m = std::abs(double(to_centroid.dot(Y)));
  cand.offset_width_m = std::abs(double(to_centroid.dot(X)));
  cand.gravity_cos = -double(ws.n0.dot(ws.gravity_camera));  // z_G = -n
  cand.support_fraction = double(std::min(cand.side_points[0], cand.side_points[1])) / double(bins);
  cand.hold_score = hold_probability(c, model.dims, cand);  ws.times.force_balance += seconds_between(t4, clock_type::now());
  return cand;
}

namespace {

graspbench::Grasp make_grasp(const Model& model, const NormalSample& s,
                             const Candidate& cand, std::size_t normal_index,
                             const Eigen::Isometry3d& T_world_camera,
                             const graspbench::GripperModel* gripper) {
  // Grasp frame G (types.hpp): x_G = -X_c, y_G = Y_c, z_G = -Z_c, origin at the circles' centre
  // P + Z_c,max n.
  // Re-orthonormalised in double: the candidate's axes come from float arithmetic.
  const Eigen::Vector3d n = s.n_camera.cast<double>().normalized();
  const Eigen::Vector3d X = (cand.x_axis_camera - cand.x_axis_camera.dot(n) * n).normalized();
  const Eigen::Vector3d Y = n.cross(X);
  Eigen::Isometry3d T_camera_grasp = Eigen::Isometry3d::Identity();
  T_camera_grasp.linear().col(0) = -X;
  T_camera_grasp.linear().col(1) = Y;
  T_camera_grasp.linear().col(2) = -n;
  T_camera_grasp.translation() = s.p_camera.cast<double>() + cand.centre_z_m * n;
  graspbench::Grasp g;
  g.T_world_grasp = T_world_camera * T_camera_grasp;
  g.score = model.config.rank == Rank::hold ? cand.hold_score : cand.sigma_rad;
  g.opening_width_m = 2.0 * model.dims.r1_m;  // the C is fully open before it closes
  g.synthesizer = "cshape";
  g.gripper = gripper ? gripper->name : std::string();
  g.metrics["sigma_rad"] = cand.sigma_rad;
  g.metrics["variance_m"] = cand.variance_m;
  g.metrics["normal_index"] = double(normal_index);
  g.metrics["dense_point_index"] = double(s.dense_index);
  g.metrics["cshape_centre_z_m"] = cand.centre_z_m;
  g.metrics["rotation_rad"] = cand.rotation_rad;
  g.metrics["object_width_m"] = cand.object_width_m;
  g.metrics["side_points"] = double(cand.side_points[0] + cand.side_points[1]);
  g.metrics["slab_points"] = double(cand.slab_points);
  if (std::isfinite(cand.table_distance_m)) g.metrics["table_distance_m"] = cand.table_distance_m;
  g.metrics["approach_elevation_rad"] = cand.approach_elevation_rad;
  g.metrics["fit_chord_m"] = cand.fit_chord_m;
  g.metrics["insertion_depth_m"] = cand.insertion_depth_m;
  g.metrics["offset_approach_m"] = cand.offset_approach_m;
  g.metrics["offset_closing_m"] = cand.offset_closing_m;
  g.metrics["offset_width_m"] = cand.offset_width_m;
  g.metrics["gravity_cos"] = cand.gravity_cos;
  g.metrics["support_fraction"] = cand.support_fraction;
  g.metrics["hold_score"] = cand.hold_score;
  g.metrics["table_raise_m"] = cand.table_raise_m;
  return g;
}

/// Extension (hold terms): the visible centroid and the gravity direction of this call. Gravity is
/// minus the table normal when the segmenter found the table, else world -z.
void set_hold_frame(const graspbench::GraspRequest& request, Workspace& ws) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& q : ws.points) sum += q.cast<double>();
  ws.visible_centroid_camera = (sum / double(std::max<std::size_t>(1, ws.points.size()))).cast<float>();
  if (ws.table_plane_camera) {
    ws.gravity_camera = -ws.table_plane_camera->head<3>().cast<float>();
  } else {
    const Eigen::Vector3d g = request.T_world_camera.linear().transpose() * Eigen::Vector3d(0, 0, -1);
    ws.gravity_camera = g.normalized().cast<float>();
  }
}

}  // namespace

graspbench::GraspResult synthesize(const Model& model, Workspace& ws,
                                   const graspbench::GraspRequest& request, graspbench::Rng& rng) {
  graspbench::GraspResult result;
  auto& diag = result.diagnostics;
  ws.times = StepTimes{};
  const CShapeConfig& c = model.config;
  auto t0 = clock_type::now();
  if (!request.object_cloud_camera) {
    result.status = graspbench::Status::invalid_input;
    result.message = "cshape: the request has no object cloud";
    return result;
  }
  diag.values["cloud_points"] = double(request.object_cloud_camera->size());
  if (std::string why = prepare_points(model, *request.object_cloud_camera, ws); !why.empty()) {
    result.status = graspbench::Status::invalid_input;
    result.message = "cshape: " + why;
    return result;
  }
  diag.values["finite_points"] = double(ws.points.size());
  // Extension: the table plane for the reachability checks, normalised (n.p + d = 0).
  ws.table_plane_camera.reset();
  if (request.table_plane_camera && request.table_plane_camera->head<3>().norm() > 1e-9)
    ws.table_plane_camera = *request.table_plane_camera / request.table_plane_camera->head<3>().norm();
  diag.values["reach_table_plane_known"] = ws.table_plane_camera ? 1.0 : 0.0;
  diag.values["reach_palm_known"] = palm_known(model) ? 1.0 : 0.0;
  set_hold_frame(request, ws);
  ws.times.validate = seconds_between(t0, clock_type::now());

  // Steps 2-3 (camera frame: the viewpoint p_c is the origin).
  compute_downsampled_normals(model, ws, Eigen::Vector3f::Zero());
  diag.values["normals_downsampled"] = double(ws.normals.size());
  diag.values["point_spacing_m"] = ws.point_spacing_m;
  diag.values["geometry_points"] = double(ws.geometry.size());
  // Step 4, eq. (6).
  auto tu = clock_type::now();
  build_unseen(model, ws, request.table_plane_camera);
  ws.times.unseen = seconds_between(tu, clock_type::now());
  diag.values["boundary_points"] = double(ws.boundary.size());
  diag.values["unseen_points"] = double(ws.unseen.size());

  // Fig. 4: the order in which normals are tried. first: random without replacement (the paper's
  // "another random normal"); all: the down-sampling order; sample (extension): first's order,
  // cut at sample_normals.
  std::vector<std::uint32_t> order(ws.normals.size());
  std::iota(order.begin(), order.end(), 0u);
  if (c.mode != Mode::all)
    for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[draw_below(rng, i)]);
  std::size_t budget =
      c.max_normals > 0 ? std::min<std::size_t>(std::size_t(c.max_normals), order.size()) : order.size();
  if (c.mode == Mode::sample) budget = std::min<std::size_t>(budget, std::size_t(c.sample_normals));
  const int rotations = std::max(1, int(std::ceil(M_PI / c.rotation_step_rad - 1e-9)));

  // Survivors are kept as plain values in a buffer reserved for the worst case, so the
  // per-candidate loop allocates nothing; grasps (strings, maps) are built after it.
  ws.survivors.clear();
  ws.survivors.reserve(budget * std::size_t(rotations));
  double tried = 0, candidates = 0, rej_collision = 0, rej_contact = 0, rej_geometry = 0;
  double rej_angle = 0, rej_table = 0, rej_palm = 0, rej_sweep = 0, rej_fit = 0;  // extension
  for (std::size_t oi = 0; oi < budget; ++oi) {
    const std::size_t ni = order[oi];
    const NormalSample& s = ws.normals[ni];
    auto tg = clock_type::now();
    gather_local(model, ws, s.p_camera, s.n_camera);
    ws.times.configure += seconds_between(tg, clock_type::now());
    tried += 1;
    std::size_t found_here = 0;
    for (int r = 0; r < rotations; ++r) {  // Step 4: X_c every delta over [0, pi)
      const Candidate cand = evaluate_candidate(model, ws, r * c.rotation_step_rad);
      candidates += 1;
      switch (cand.reject) {
        case Reject::collision: rej_collision += 1; continue;
        case Reject::fit: rej_fit += 1; continue;
        case Reject::no_contact: rej_contact += 1; continue;
        case Reject::geometry: rej_geometry += 1; continue;
        case Reject::approach_angle: rej_angle += 1; continue;
        case Reject::table: rej_table += 1; continue;
        case Reject::palm: rej_palm += 1; continue;
        case Reject::sweep: rej_sweep += 1; continue;
        case Reject::none: break;
      }
      ws.survivors.push_back({cand, std::uint32_t(ni)});
      ++found_here;
    }
    if (c.mode == Mode::first && found_here > 0) break;  // Fig. 4: a grasp at this normal: done
  }
  diag.values["normals_tried"] = tried;
  diag.values["candidates"] = candidates;
  diag.values["rejected_collision"] = rej_collision;
  diag.values["rejected_fit"] = rej_fit;
  diag.values["rejected_no_contact"] = rej_contact;
  diag.values["rejected_geometry"] = rej_geometry;
  diag.values["rejected_approach_angle"] = rej_angle;
  diag.values["rejected_table"] = rej_table;
  diag.values["rejected_palm"] = rej_palm;
  diag.values["rejected_sweep"] = rej_sweep;
  diag.values["valid_grasps"] = double(ws.survivors.size());

  // Step 8: the largest sigma first (ties: smaller v, then the order found, for determinism);
  // extension: rank hold puts the largest expected hold first, then the same order.
  const bool by_hold = c.rank == Rank::hold;
  std::stable_sort(ws.survivors.begin(), ws.survivors.end(), [by_hold](const Survivor& a, const Survivor& b) {
    if (by_hold && a.candidate.hold_score != b.candidate.hold_score)
      return a.candidate.hold_score > b.candidate.hold_score;
    if (a.candidate.sigma_rad != b.candidate.sigma_rad) return a.candidate.sigma_rad > b.candidate.sigma_rad;
    return a.candidate.variance_m < b.candidate.variance_m;
  });
  const std::size_t keep = c.max_grasps > 0
                               ? std::min<std::size_t>(std::size_t(c.max_grasps), ws.survivors.size())
                               : ws.survivors.size();
  result.grasps.reserve(keep);
  for (std::size_t i = 0; i < keep; ++i) {
    const Survivor& sv = ws.survivors[i];
    result.grasps.push_back(make_grasp(model, ws.normals[sv.normal], sv.candidate, sv.normal,
                                       request.T_world_camera, request.gripper));
  }

  diag.add_time("validate", ws.times.validate);
  diag.add_time("kdtree", ws.times.kdtree);
  diag.add_time("step3_downsample", ws.times.downsample);
  diag.add_time("step2_normals", ws.times.normals);
  diag.add_time("step4_unseen", ws.times.unseen);
  diag.add_time("step4_configure", ws.times.configure);
  diag.add_time("step5_centre", ws.times.centre);
  diag.add_time("step6_collision", ws.times.collision);
  diag.add_time("ext_fit", ws.times.fit);
  diag.add_time("step7_geometry", ws.times.geometry);
  diag.add_time("step8_force_balance", ws.times.force_balance);
  diag.add_time("ext_reach", ws.times.reach);
  diag.add_time("total", seconds_between(t0, clock_type::now()));

  if (result.grasps.empty()) {
    std::ostringstream m;
    // Extension: every C-shape that cleared Step 6 was wider than the opening allows.
    const double past_fit = candidates - rej_collision - rej_fit;
    if (rej_fit > 0 && past_fit == 0)
      m << "cshape: object wider than the opening everywhere (" << rej_fit << " C-shapes clear of Step 6 "
        << "had a chord above 2 r1 - fit_margin_m = " << 2.0 * model.dims.r1_m - c.fit_margin_m << " m); ";
    m << "cshape: no grasp after " << tried << " of " << ws.normals.size() << " down-sampled normals ("
      << candidates << " C-shape configurations: " << rej_collision << " collide (Step 6), "
      << rej_fit << " wider than the opening (extension, after Step 6), "
      << rej_contact << " without contact on both fingers (Step 7), " << rej_geometry
      << " with v above variance_max_m (Step 7); extension: " << rej_table << " too close to the table, "
      << rej_angle << " approach from too far below the horizontal, " << rej_palm
      << " palm inside the object, " << rej_sweep << " approach path through the object)";
    if (c.mode == Mode::sample && budget == std::size_t(c.sample_normals) && budget < order.size())
      m << "; sample_normals = " << c.sample_normals << " evaluated";
    else if (budget < order.size())
      m << "; max_normals = " << c.max_normals << " reached";
    result.status = graspbench::Status::no_result;
    result.message = m.str();
  } else {
    result.status = graspbench::Status::ok;
  }
  return result;
}

}  // namespace cshape
