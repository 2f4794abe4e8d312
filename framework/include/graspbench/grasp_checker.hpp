#pragma once
/// \file grasp_checker.hpp
/// Grasp checker plugins decide whether a grasp holds (e.g. in a physics engine).

#include <graspbench/diagnostics.hpp>
#include <graspbench/plugin.hpp>
#include <graspbench/status.hpp>
#include <graspbench/types.hpp>

#include <filesystem>
#include <iosfwd>
#include <string>

namespace graspbench {

/// What a check concluded about a grasp (meaningful when CheckResult::status is ok). The names
/// (to_string) are what results.jsonl, verdict files and traces carry.
enum class CheckOutcome {
  success,             ///< held through lift and shake, slip below the checker's threshold
  slipped,             ///< held, but the object moved in the hand more than the threshold
  dropped,             ///< the object left the hand during lift or shake
  pushed,              ///< the closing fingers pushed the object away instead of grasping it
  approach_collision,  ///< the gripper hit the scene on its way to the grasp pose
  no_contact,          ///< the fingers closed without touching the object
  no_force_closure,    ///< contacts exist but cannot resist every wrench (analytic checkers)
  insufficient_grip,   ///< force closure, but the grip force cannot hold the object's weight
};

/// "success", "slipped", ...
const char* to_string(CheckOutcome outcome);
/// Inverse of to_string; returns false for an unknown name.
bool parse_check_outcome(const std::string& text, CheckOutcome* outcome);
/// The object stayed in the hand: success or slipped.
bool held(CheckOutcome outcome);
std::ostream& operator<<(std::ostream& out, CheckOutcome outcome);

struct CheckRequest {
  const Scene* scene = nullptr;
  int object_index = 0;                ///< which scene object the grasp is for
  const Grasp* grasp = nullptr;        ///< in the world frame
  const GripperModel* gripper = nullptr;
  std::filesystem::path trace_file;    ///< when non-empty, write a replayable trajectory here
};

struct CheckResult {
  Status status = Status::ok;  ///< ok when `outcome` is meaningful
  std::string message;
  CheckOutcome outcome = CheckOutcome::no_contact;
  double slip_m = 0.0;         ///< object displacement relative to the gripper during lift + shake
  int contact_count = 0;       ///< finger-object contacts at the end of the hold
  Diagnostics diagnostics;     ///< phase times etc.

  bool success() const { return status == Status::ok && outcome == CheckOutcome::success; }
};

class GraspChecker : public Plugin {
 public:
  ~GraspChecker() override;
  virtual CheckResult check(const CheckRequest& request, Rng& rng) = 0;
  /// Called by the host once for every scene of a run, on a sample of it, before any trial's
  /// worker is forked. Work that depends only on the scene's objects (their meshes, never their
  /// sampled poses), such as a convex decomposition, done here is inherited by every worker
  /// instead of being redone in each trial. It must leave check() with the same results and draw
  /// no randomness; it may be slow, and is called from up to --jobs threads at once (for
  /// different scenes). What it throws is ignored (the trials meet the same error and record it).
  /// The default does nothing.
  virtual void prepare(const Scene& scene);
};

}  // namespace graspbench
