#pragma once
/// \file config.hpp
/// Every number the C-shape synthesiser uses, with its unit and where its default comes from
/// (the paper's value, or a documented choice where the paper gives none; docs/cshape.md).

#include <graspbench/params.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace cshape {

enum class Mode {
  first,  ///< the paper's (Fig. 4): random normals until one yields a grasp
  all,    ///< every down-sampled normal; every valid grasp, ranked
  sample, ///< extension: sample_normals random normals (without replacement); every valid grasp, ranked
};

/// How the survivors are ordered (docs/cshape.md, "Extension: ranking by expected hold").
enum class Rank {
  sigma,  ///< the paper's Step 8: the largest sigma first (ties: smaller v)
  hold,   ///< extension: the largest expected hold (a logistic model over sigma, v and the hold terms)
};

enum class CentreMethod {
  hull,    ///< the paper's Step 5: convex hull of the YOZ projection, then eq. (7)
  direct,  ///< eq. (7) over every projected point: the exact earliest contact, no sort
};

/// The synthesiser's parameters. Unit, range, meaning and the paper's reference of each are
/// declared once, in describe() (src/config.cpp), and printed by `graspbench plugins cshape`.
struct CShapeConfig {
  Mode mode = Mode::sample;
  int sample_normals = 64;
  int normal_k = 20;
  double downsample_leaf_m = 0.01;
  double geometry_leaf_m = 0.003;
  double rotation_step_rad = 0.2617993877991494;  // 15 deg
  double local_radius_m = 0.0;
  int max_normals = 0;
  bool unseen_enabled = true;
  double unseen_ray_length_m = 0.15;
  double unseen_step_m = 0.004;
  double boundary_cell_m = 0.0;
  double boundary_depth_jump_m = 0.02;
  CentreMethod centre_method = CentreMethod::direct;
  double collision_margin_m = 0.0005;
  int side_bins = 8;
  int min_side_points = 3;
  double variance_max_m = 0.02;
  int min_points = 10;
  double r1_m = 0.0;  // 0: the gripper's
  double r2_m = 0.0;
  double width_m = 0.0;
  int max_grasps = 0;
  // Extension beyond the paper: reachability of the real gripper (docs/cshape.md).
  bool reach_table_check = true;
  bool reach_stop_at_table = true;
  double reach_table_clearance_m = 0.005;
  double reach_pregrasp_offset_m = 0.08;
  double reach_max_approach_elevation_rad = 0.5235987755982988;  // 30 deg
  bool reach_palm_check = true;
  bool reach_sweep_check = true;
  double reach_object_clearance_m = 0.0;

  // ---- Extension beyond the paper: gripper fit (docs/cshape.md, "Extension: gripper fit").
  /// Reject, after Step 6, C-shapes whose seen object chord along Y_c (the slab |x| <= w/2, from
  /// r2 above the centre to fit_depth_m below it) exceeds the opening 2 r1 minus fit_margin_m.
  bool fit_check = true;
  /// Clearance the open fingers need around the object [m] (measured: docs/cshape.md).
  double fit_margin_m = 0.01;
  /// How far below the C-shape centre the chord is measured [m]; 0 = 2 r2. An object that widens
  /// beyond the opening within this depth wedges the closing fingers open (a rim, an edge).
  double fit_depth_m = 0.0;

  // ---- Extension beyond the paper: ranking by expected hold (docs/cshape.md).
  Rank rank = Rank::hold;
  /// Weights of the logistic hold model, fitted to bullet_check's success on 1118 checked grasps
  /// (docs/cshape.md, "Extension: ranking by expected hold", with the data and the fit).
  /// Terms: sigma / pi, v [cm], chord / opening, insertion depth / (r1 + r2), visible-centroid
  /// offset from the centre along the approach and the closing axis [cm], cosine of the approach
  /// with gravity (1 = top-down), fraction of the side bins touched on the poorer side.
  double hold_bias = -1.711;
  double hold_w_sigma = 3.561;
  double hold_w_variance = -0.443;
  double hold_w_fit = -3.072;
  double hold_w_depth = 0.759;
  double hold_w_offset_approach = -0.083;
  double hold_w_offset_closing = -0.255;
  double hold_w_gravity = -1.06;
  double hold_w_support = 2.512;
};

/// The plugin's declared parameters (from describe(); defaults = CShapeConfig's initialisers).
std::vector<graspbench::ParamSpec> cshape_param_specs();

/// Reads a complete ParamSet (every declared parameter present). Throws graspbench::Error for
/// combinations the declarations cannot express.
CShapeConfig config_from_params(const graspbench::ParamSet& params);

}  // namespace cshape
