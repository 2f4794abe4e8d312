#include <cshape/config.hpp>

#include <graspbench/error.hpp>

#include <cmath>

namespace cshape {

using graspbench::ParamVisitor;

// Every parameter once: name, unit, range and doc here; the default is CShapeConfig's initialiser.
void describe(ParamVisitor& v, CShapeConfig& c) {
  v.choice("mode", c.mode, {{"first", Mode::first}, {"all", Mode::all}, {"sample", Mode::sample}},
           "first: the paper's Fig. 4 (random normals until one yields a grasp); all: every "
           "down-sampled normal, all valid grasps ranked; sample (extension): sample_normals random "
           "normals, all their valid grasps ranked");
  v.integer("sample_normals", c.sample_normals, 1, 1000000,
            "extension, mode sample: random normals evaluated (without replacement); bounds the time "
            "like first mode while the survivors of many normals compete in the ranking");
  v.integer("normal_k", c.normal_k, 3, 200,
            "Step 2, eq. 5: neighbours per PCA normal (paper: unspecified; 20 is a common PCL value)");
  v.real("downsample_leaf_m", c.downsample_leaf_m, "m", 0.001, 0.2,
         "Step 3: voxel leaf of the normal down-sampling (paper: unspecified; 1 cm)");
  v.real("geometry_leaf_m", c.geometry_leaf_m, "m", 0.0, 0.05,
         "Steps 4-7: voxel leaf of the copy of the cloud the C-shape is tested against "
         "(the paper's Step 1 down-sampling, leaf unspecified); 0 = every point. Normals (Step 2) "
         "always use every point");
  v.real("rotation_step_rad", c.rotation_step_rad, "rad", 0.01, M_PI,
         "Step 4: increment delta of the C-shape axis about the normal (paper: unspecified, 60 deg "
         "called big in Fig. 9; 15 deg gives 12 axes over [0, pi), X and -X being the same C-shape)");
  v.real("local_radius_m", c.local_radius_m, "m", 0.0, 1.0,
         "Step 4: radius of the local cloud whose principal axis is the first C-shape axis; 0 = r2");
  v.integer("max_normals", c.max_normals, 0, 1000000,
            "Fig. 4: budget of normals tried (first) or evaluated (all); 0 = every down-sampled "
            "normal (the paper sets none)");
  v.boolean("unseen_enabled", c.unseen_enabled,
            "Step 4, eq. 6: add C_unseen (camera rays extended behind the boundary points) to the "
            "collision checks");
  v.real("unseen_ray_length_m", c.unseen_ray_length_m, "m", 0.0, 2.0,
         "Eq. 6: length of each boundary ray behind its point, cut at the table plane when known "
         "(paper: unspecified)");
  v.real("unseen_step_m", c.unseen_step_m, "m", 0.0005, 0.1, "Eq. 6: spacing of the samples along each extended ray");
  v.real("boundary_cell_m", c.boundary_cell_m, "m", 0.0, 0.1,
         "Boundary points: angular grid cell as a length at the median depth; 0 = 3x the estimated "
         "point spacing");
  v.real("boundary_depth_jump_m", c.boundary_depth_jump_m, "m", 0.001, 1.0,
         "Boundary points: a neighbour cell this much deeper is an occlusion edge");
  v.choice("centre_method", c.centre_method, {{"direct", CentreMethod::direct}, {"hull", CentreMethod::hull}},
           "Step 5: hull = the paper's convex hull then eq. 7; direct = eq. 7 over every projected "
           "point (exact earliest contact, no sort; the same Z_c,max on every object tested)");
  v.real("collision_margin_m", c.collision_margin_m, "m", 0.0, 0.01,
         "Step 6: points this close to the inner circle are contacts, not collisions");
  v.integer("side_bins", c.side_bins, 2, 100,
            "Step 7: bins along X from which the grasp sides' extreme points are taken");
  v.integer("min_side_points", c.min_side_points, 2, 100,
            "Step 7: fewest side points (filled bins) per finger; fewer = no contact");
  v.real("variance_max_m", c.variance_max_m, "m", 0.0, 1.0,
         "Step 7: threshold on v = sum of side-point distances to the fitted side lines (paper: set "
         "by the system; 2 cm)");
  v.integer("min_points", c.min_points, 3, 1000000, "fewer finite object points than this is invalid input");
  v.real("r1_m", c.r1_m, "m", 0.0, 1.0,
         "C-shape inner radius override (eq. 1); 0 = the gripper file's plugins.cshape.r1_m");
  v.real("r2_m", c.r2_m, "m", 0.0, 1.0,
         "C-shape outer radius override (eq. 1); 0 = the gripper file's plugins.cshape.r2_m");
  v.real("width_m", c.width_m, "m", 0.0, 1.0, "C-shape width override (eq. 1); 0 = plugins.cshape.width_m, else the gripper's fingers.width_m");
  v.integer("max_grasps", c.max_grasps, 0, 1000000, "most grasps returned, best first; 0 = all");
  // Extension beyond the paper (docs/cshape.md, "Extension: reachability"): these checks run after
  // Step 7 on the paper's survivors, so they only ever remove grasps.
  v.boolean("reach_table_check", c.reach_table_check,
            "extension: reject grasps whose fingers (hull of C_c), palm box or their sweep from the "
            "pre-grasp pose come closer than reach_table_clearance_m to the table plane (skipped "
            "when the request has no table plane)");
  v.boolean("reach_stop_at_table", c.reach_stop_at_table,
            "extension: a C-shape coming from above stops where the gripper reaches the table "
            "clearance (centre raised above Step 5's contact by at most r2) instead of being "
            "rejected; needs reach_table_check");
  v.real("reach_table_clearance_m", c.reach_table_clearance_m, "m", -0.1, 0.2,
         "extension: smallest signed distance of the gripper volume above the table plane");
  v.real("reach_pregrasp_offset_m", c.reach_pregrasp_offset_m, "m", 0.0, 1.0,
         "extension: the approach starts this far back along -z_G (bullet_check's pregrasp_offset_m)");
  v.real("reach_max_approach_elevation_rad", c.reach_max_approach_elevation_rad, "rad", -M_PI / 2, M_PI / 2,
         "extension: largest angle of the approach direction z_G above the table plane (0: never "
         "from below the horizontal; pi/2: no limit); needs the table plane");
  v.boolean("reach_palm_check", c.reach_palm_check,
            "extension: reject grasps whose palm box (palm_size_m at palm_offset_m behind the "
            "centre) contains object points (seen or unseen) at the grasp pose");
  v.boolean("reach_sweep_check", c.reach_sweep_check,
            "extension: reject grasps whose palm or fingers pass through object points (seen or "
            "unseen) on the approach from the pre-grasp pose");
  v.real("reach_object_clearance_m", c.reach_object_clearance_m, "m", 0.0, 0.05,
         "extension: the palm box is inflated by this on every side for the object checks");
  // Extension beyond the paper (docs/cshape.md, "Extension: gripper fit").
  v.boolean("fit_check", c.fit_check,
            "extension: reject C-shapes whose seen object chord along the closing axis exceeds the "
            "opening 2 r1 minus fit_margin_m (after Step 6)");
  v.real("fit_margin_m", c.fit_margin_m, "m", 0.0, 0.1, "extension: clearance the open fingers need around the object");
  v.real("fit_depth_m", c.fit_depth_m, "m", 0.0, 1.0,
         "extension: the chord is measured from r2 above the C-shape centre down to this depth below "
         "it; 0 = 2 r2");
  // Extension beyond the paper (docs/cshape.md, "Extension: ranking by expected hold"): weights
  // fitted to bullet_check outcomes of 1118 checked grasps.
  v.choice("rank", c.rank, {{"sigma", Rank::sigma}, {"hold", Rank::hold}},
           "sigma: the paper's Step 8 (largest sigma first); hold: extension, the largest expected "
           "hold of the logistic model hold_* first");
  v.real("hold_bias", c.hold_bias, "-", -100.0, 100.0, "extension: hold model intercept");
  v.real("hold_w_sigma", c.hold_w_sigma, "-", -100.0, 100.0, "extension: hold model weight of sigma / pi");
  v.real("hold_w_variance", c.hold_w_variance, "1/cm", -100.0, 100.0, "extension: hold model weight of v in cm");
  v.real("hold_w_fit", c.hold_w_fit, "-", -100.0, 100.0,
         "extension: hold model weight of the object chord / the opening 2 r1");
  v.real("hold_w_depth", c.hold_w_depth, "-", -100.0, 100.0,
         "extension: hold model weight of the insertion depth / (r1 + r2)");
  v.real("hold_w_offset_approach", c.hold_w_offset_approach, "1/cm", -100.0, 100.0,
         "extension: hold model weight of |visible centroid - centre| along the approach, cm");
  v.real("hold_w_offset_closing", c.hold_w_offset_closing, "1/cm", -100.0, 100.0,
         "extension: hold model weight of |visible centroid - centre| along the closing axis, cm");
  v.real("hold_w_gravity", c.hold_w_gravity, "-", -100.0, 100.0,
         "extension: hold model weight of cos(approach, gravity), 1 = top-down");
  v.real("hold_w_support", c.hold_w_support, "-", -100.0, 100.0,
         "extension: hold model weight of the touched fraction of the poorer side's bins");
}

std::vector<graspbench::ParamSpec> cshape_param_specs() { return graspbench::param_specs(describe); }

CShapeConfig config_from_params(const graspbench::ParamSet& p) {
  const CShapeConfig c = graspbench::read_config(describe, p);
  if (c.min_side_points > c.side_bins)
    throw graspbench::Error("cshape: min_side_points (" + std::to_string(c.min_side_points) +
                            ") exceeds side_bins (" + std::to_string(c.side_bins) + ")");
  return c;
}

}  // namespace cshape
