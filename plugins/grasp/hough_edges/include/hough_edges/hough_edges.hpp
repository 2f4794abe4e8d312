#pragma once
// hough_edges: Baumgartl & Henrich 2012 (the seed's ref. 2), docs/baselines.md. A 2-D image of the
// view, its edges, Hough lines; pairs of near-parallel edges long enough and as far apart as the
// opening allows give a top-down parallel grasp across the pair. Without RGB here, the edges are
// the depth image's (object outline and depth steps).

#include <graspbench/grasp_synthesizer.hpp>
#include <graspbench/params.hpp>

namespace hough_edges {

struct Config {
  double depth_step_m = 0.01;          ///< a depth jump between neighbour pixels that makes an edge
  int theta_bins = 180;                ///< Hough angle bins over [0, pi)
  int min_votes = 15;                  ///< edge pixels a Hough line needs
  int max_lines = 24;                  ///< strongest lines kept (after suppression)
  double line_tolerance_px = 1.5;      ///< an edge pixel belongs to a line within this distance
  double min_edge_length_m = 0.02;     ///< shortest edge (on the table plane) used
  double parallel_tolerance_rad = 0.17;///< largest angle between the two edges of a pair (10 deg)
  double min_overlap_m = 0.015;        ///< shortest common stretch of the two edges
  double clearance_m = 0.01;           ///< opening beyond the pair's distance on each side
  double table_clearance_m = 0.005;    ///< finger tips stop this far above the support
  double bite_m = 0.04;                ///< finger tips go this far below the object's top
  bool check_hand_collision = false;   ///< the paper has no depth: off keeps it; on rejects hands in the cloud
  int max_grasps = 5;
};

/// The parameter bindings (params.hpp): name, unit, range and doc of every Config field.
void describe(graspbench::ParamVisitor& v, Config& c);
graspbench::GraspResult synthesize(const Config& config, const graspbench::GraspRequest& request, graspbench::Rng& rng);

}  // namespace hough_edges
