#pragma once
/// \file json_io.hpp
/// The one JSON vocabulary of graspbench's outputs (results.jsonl, grasps.json, verdicts,
/// physics traces, planner runs), all written through nlohmann-json:
///   - a pose is `{"position_m": [x, y, z], "rotation_matrix": [[r00, r01, r02], [r10, ...], [...]]}`:
///     the translation in metres and the rotation matrix row by row, p_parent = R p_child + position.
///     A matrix rather than a quaternion because it reads back to the same doubles bit for bit
///     (a quaternion does not), so a re-check of a written pose is the check that was run;
///   - a non-finite number is written as `null` (never `nan`, which is not JSON) and read back
///     as NaN;
///   - diagnostics are `{"values": {key: number}, "step_times_s": [{"step": name, "time_s": s}]}`.
/// Documented in docs/results.md and docs/grasps_json.md.

#include <graspbench/diagnostics.hpp>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <string>

namespace graspbench {

using Json = nlohmann::json;

/// `value`, or null when it is not finite.
Json json_number(double value);
/// [x, y, z]; a non-finite component is null.
Json vector_to_json(const Eigen::Vector3d& v);
/// The pose encoding above.
Json pose_to_json(const Eigen::Isometry3d& T);
Json diagnostics_to_json(const Diagnostics& diagnostics);

/// A number written by json_number: null reads as NaN; throws Error "`where`: ..." otherwise.
double real_from_json(const Json& value, const std::string& where);
/// Reads a pose written by pose_to_json; also accepts the two older encodings
/// (`{"xyz", "rotation"}` of grasps.json v1 and `{"position_m", "quaternion_wxyz"}` of old
/// records). Throws Error "`where`: problem" for a missing field, a non-finite number or a matrix
/// that is not a rotation (|R^T R - I| > 1e-6 or det < 0).
Eigen::Isometry3d pose_from_json(const Json& pose, const std::string& where);
/// Reads diagnostics written by diagnostics_to_json (also the old `[[name, s], ...]` step list).
Diagnostics diagnostics_from_json(const Json& diagnostics, const std::string& where);

/// One compact line of JSON Lines (no trailing newline); invalid UTF-8 in strings is replaced
/// rather than thrown on, so a plugin's message can never make a record unwritable.
std::string json_line(const Json& value);
/// Indented, for files people read (grasps.json, verdicts.json).
std::string json_pretty(const Json& value);

}  // namespace graspbench
