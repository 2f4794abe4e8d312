#include <gpd_geometric/gpd_geometric.hpp>

#include <graspbench/neighbours.hpp>
#include <graspbench/parallel_jaw.hpp>
#include <graspbench/synthesizer_plugin.hpp>
#include <graspbench/rng.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>

namespace gpd_geometric {

using namespace graspbench;
using Vec = Eigen::Vector3d;

void describe(ParamVisitor& v, Config& c) {
  v.real("finger_width", c.finger_width, "m", 0.0, 0.1, "Finger thickness along the closing axis; 0 = the gripper's thickness_m.");
  v.real("hand_outer_diameter", c.hand_outer_diameter, "m", 0.0, 1.0,
         "Width across both fingers; 0 = the gripper's max_opening_m + 2 thickness_m.");
  v.real("hand_depth", c.hand_depth, "m", 0.0, 0.3, "Finger length along the approach; 0 = the gripper's depth_m.");
  v.real("hand_height", c.hand_height, "m", 0.0, 0.2, "Finger extent along the hand axis; 0 = the gripper's pad width_m.");
  v.real("init_bite", c.init_bite, "m", 0.0, 0.1, "Fingers start this far past the nearest point (GPD: 0.01).");
  v.integer("num_samples", c.num_samples, 1, 100000, "Seeded sample points (GPD default 30).");
  v.integer("num_orientations", c.num_orientations, 1, 360, "Hand orientations over [-90, 90] deg about the curvature axis (GPD: 8).");
  v.integer("num_finger_placements", c.num_finger_placements, 1, 200, "Hand positions along the closing axis (GPD: 10).");
  v.real("friction_coeff", c.friction_coeff, "deg", 0.0, 89.0, "Friction cone half-angle of the antipodal test (GPD: 20).");
  v.integer("min_viable", c.min_viable, 1, 1000, "Points in each contact band for an antipodal label (GPD: 6).");
  v.real("voxel_size", c.voxel_size, "m", 0.0, 0.05, "Voxel grid the cloud is reduced to (GPD: 0.003; 0 = off).");
  v.real("nn_radius", c.nn_radius, "m", 0.002, 0.1, "Neighbourhood of a sample's local frame (GPD: 0.01).");
  v.integer("normal_neighbours", c.normal_neighbours, 4, 200, "k of the PCA surface normals.");
  v.real("extremal_thresh", c.extremal_thresh, "m", 0.0005, 0.05, "Depth of the contact band at each side of the closing region.");
  v.real("table_clearance_m", c.table_clearance_m, "m", 0.0, 0.05, "Hands whose lowest corner is less than this above the support are dropped.");
  v.integer("min_antipodal_label", c.min_antipodal_label, 0, 2,
            "Hands labelled below this are dropped (the classifier's stand-in; 1 = half antipodal: one view never "
            "shows both of two opposite faces of a box).");
  v.integer("max_grasps", c.max_grasps, 1, 1000, "Grasps returned at most, best first.");
}

namespace {

struct Hand {
  double fw, od, depth, height;  // finger width, outer diameter, depth, height
};

Hand resolve(const Config& c, const GripperModel& g) {
  Hand h;
  h.fw = c.finger_width > 0 ? c.finger_width : g.finger_thickness_m;
  h.od = c.hand_outer_diameter > 0 ? c.hand_outer_diameter : g.max_opening_m + 2 * h.fw;
  h.depth = c.hand_depth > 0 ? c.hand_depth : g.finger_depth_m;
  h.height = c.hand_height > 0 ? c.hand_height : (g.width_m > 0 ? g.width_m : 0.02);
  return h;
}

/// Local frame (normal, binormal, curvature axis) from the neighbours' normals (GPD's LocalFrame):
/// the eigenvector of sum n n^T with the largest eigenvalue is the normal, the smallest the
/// curvature axis.
bool local_frame(const std::vector<Vec>& n, const std::vector<int>& nb, Vec* normal, Vec* binormal, Vec* axis) {
  if (nb.size() < 3) return false;
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (int j : nb) m.noalias() += n[std::size_t(j)] * n[std::size_t(j)].transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(m);
  *normal = eig.eigenvectors().col(2);
  Vec mean = Vec::Zero();
  for (int j : nb) mean += n[std::size_t(j)];
  if (normal->dot(mean) < 0) *normal = -*normal;  // outward, as the (camera-facing) normals
  *axis = eig.eigenvectors().col(0);
  *binormal = axis->cross(*normal);
  return true;
}

struct Candidate {
  Eigen::Isometry3d T_camera_grasp;
  double score;
  int label, closing_points, left_viable, right_viable, sample;
  double angle;
};

}  // namespace

GraspResult synthesize(const Config& c, const GraspRequest& request, Rng& rng) {
  const StepClock clock;
  GraspResult r;
  std::vector<Vec> raw;
  if (!accept_parallel_jaw_request("gpd_geometric", request, 10, &raw, &r)) return r;
  const GripperModel& g = *request.gripper;
  const Hand hand = resolve(c, g);
  if (hand.od - 2 * hand.fw <= 0) {
    r.status = Status::invalid_input;
    r.message = "gpd_geometric: hand_outer_diameter leaves no opening between the fingers";
    return r;
  }
  const Support support = support_of(request, raw);
  // Stage 1a: voxelise, normals towards the camera (the origin of the camera frame).
  const std::vector<Vec> pts = voxel_downsample(raw, c.voxel_size);
  const NeighbourIndex index(pts);
  const std::vector<Vec> normals = estimate_normals(pts, index, c.normal_neighbours, Vec::Zero());
  r.diagnostics.add_time("voxels_normals", clock.elapsed_s());
  // Stage 1b: samples, local frames, hands.
  auto pick = [&pts](Rng& r) { return std::size_t(uniform_index(r, pts.size())); };
  const double inner = hand.od - 2 * hand.fw;  // the opening between the fingers
  const double reach = std::sqrt(std::pow(0.5 * hand.od, 2) + std::pow(hand.depth, 2) + std::pow(0.5 * hand.height, 2));
  const double cos_cone = std::cos(c.friction_coeff * M_PI / 180.0);
  std::vector<int> nb, local;
  std::vector<Candidate> cands;
  struct Local { double y, z; Vec n; };
  std::vector<Local> in_slab;
  for (int si = 0; si < c.num_samples; ++si) {
    const std::size_t s = pick(rng);
    index.radius(pts[s], c.nn_radius, &nb);
    Vec normal, binormal, axis;
    if (!local_frame(normals, nb, &normal, &binormal, &axis)) { r.diagnostics.count("samples_without_frame"); continue; }
    index.radius(pts[s], reach, &local);
    for (int oi = 0; oi < c.num_orientations; ++oi) {
      const double ang = c.num_orientations == 1 ? 0.0 : -M_PI / 2 + M_PI * oi / (c.num_orientations - 1);
      // Rotate about the curvature axis (GPD's default hand axis): approach = -normal at 0.
      const Vec approach = -(std::cos(ang) * normal + std::sin(ang) * binormal);
      const Vec closing = std::cos(ang) * binormal - std::sin(ang) * normal;
      in_slab.clear();
      for (int j : local) {  // points within the hand's height along the axis, in (closing, approach) coordinates
        const Vec q = pts[std::size_t(j)] - pts[s];
        if (std::abs(q.dot(axis)) > 0.5 * hand.height) continue;
        in_slab.push_back({q.dot(closing), q.dot(approach), normals[std::size_t(j)]});
      }
      for (int fi = 0; fi < c.num_finger_placements; ++fi) {
        r.diagnostics.count("hands_tried");
        // Hand centre offsets along closing so the sample stays between the fingers.
        const double span = inner;
        const double off = c.num_finger_placements == 1 ? 0.0 : -0.5 * span + span * fi / (c.num_finger_placements - 1);
        const double yl = off - 0.5 * inner, yr = off + 0.5 * inner;  // inner faces
        double min_foot = std::numeric_limits<double>::infinity(), min_finger = min_foot;
        for (const Local& q : in_slab) {
          if (q.y < yl - hand.fw || q.y > yr + hand.fw) continue;
          min_foot = std::min(min_foot, q.z);
          if (q.y < yl || q.y > yr) min_finger = std::min(min_finger, q.z);
        }
        if (!std::isfinite(min_foot)) continue;
        // Push in: tips as deep as the hand's depth allows before the palm or a finger touches.
        const double tip = std::min(min_finger, min_foot + hand.depth);
        if (tip < min_foot + c.init_bite) { r.diagnostics.count("rejected_collision"); continue; }
        int closing_n = 0, left = 0, right = 0;
        double ylo = std::numeric_limits<double>::infinity(), yhi = -ylo;
        for (const Local& q : in_slab)
          if (q.y >= yl && q.y <= yr && q.z <= tip && q.z >= tip - hand.depth) {
            ++closing_n;
            ylo = std::min(ylo, q.y);
            yhi = std::max(yhi, q.y);
          }
        if (closing_n == 0) { r.diagnostics.count("rejected_empty"); continue; }
        for (const Local& q : in_slab) {
          if (!(q.y >= yl && q.y <= yr && q.z <= tip && q.z >= tip - hand.depth)) continue;
          const double along = q.n.dot(closing);
          if (q.y <= ylo + c.extremal_thresh && -along >= cos_cone) ++left;
          if (q.y >= yhi - c.extremal_thresh && along >= cos_cone) ++right;
        }
        // Our grasp frame: pads span z_G in [-palm_offset, -palm_offset + finger_depth].
        const Vec tip_point = pts[s] + off * closing + tip * approach;
        const Vec centre = tip_point - (g.finger_depth_m - g.palm_offset_m) * approach;
        Candidate k;
        k.T_camera_grasp = jaw_frame(centre, approach, closing);
        if (hand_lowest_height(k.T_camera_grasp, std::min(g.max_opening_m, inner), g, support) < c.table_clearance_m) {
          r.diagnostics.count("rejected_table");
          continue;
        }
        k.label = (left >= c.min_viable) + (right >= c.min_viable);
        if (k.label < c.min_antipodal_label) {
          r.diagnostics.count("rejected_label");
          continue;
        }
        k.closing_points = closing_n;
        k.left_viable = left;
        k.right_viable = right;
        k.sample = int(s);
        k.angle = ang;
        // Antipodal label first (2 full, 1 half), then the closing region's support in [0, 1).
        k.score = double(k.label) + double(closing_n) / double(closing_n + 100);
        cands.push_back(k);
      }
    }
  }
  r.diagnostics.values["candidates"] = double(cands.size());
  r.diagnostics.add_time("hands", clock.elapsed_s());
  std::stable_sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  for (const Candidate& k : cands) {
    if (int(r.grasps.size()) >= c.max_grasps) break;
    // GPD's hand has no palm beyond the fingers and its collision test sees voxels: check the
    // gripper's whole open hand against every seen point.
    if (points_in_hand(raw, k.T_camera_grasp, std::min(g.max_opening_m, inner), g) > 0) {
      r.diagnostics.count("rejected_housing");
      continue;
    }
    Grasp grasp;
    grasp.T_world_grasp = request.T_world_camera * k.T_camera_grasp;
    grasp.opening_width_m = std::min(g.max_opening_m, inner);
    grasp.score = k.score;
    grasp.synthesizer = "gpd_geometric";
    grasp.gripper = g.name;
    grasp.metrics = {{"antipodal_label", double(k.label)}, {"closing_points", double(k.closing_points)},
                     {"left_viable", double(k.left_viable)}, {"right_viable", double(k.right_viable)},
                     {"sample_index", double(k.sample)}, {"orientation_rad", k.angle}};
    r.grasps.push_back(grasp);
  }
  r.diagnostics.add_time("total", clock.elapsed_s());
  if (r.grasps.empty()) {
    r.status = Status::no_result;
    auto n = [&](const char* key) { return std::to_string(std::lround(r.diagnostics.values[key])); };
    r.message = "gpd_geometric: no collision-free hand with points in its closing region and antipodal label >= " +
                std::to_string(c.min_antipodal_label) + " (" + n("hands_tried") + " hands tried, " +
                n("rejected_label") + " labelled lower, " + n("rejected_collision") + " in collision, " +
                n("rejected_table") + " below the table)";
  }
  return r;
}

}  // namespace gpd_geometric
