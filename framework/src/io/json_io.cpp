// The pose, number and diagnostics encodings of every JSON output (json_io.hpp).
#include <graspbench/error.hpp>
#include <graspbench/json_io.hpp>

#include <cmath>
#include <limits>

namespace graspbench {

Json json_number(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

Json vector_to_json(const Eigen::Vector3d& v) {
  return Json::array({json_number(v.x()), json_number(v.y()), json_number(v.z())});
}

Json pose_to_json(const Eigen::Isometry3d& T) {
  Json rows = Json::array();
  for (int r = 0; r < 3; ++r) rows.push_back(vector_to_json(T.linear().row(r).transpose()));
  return {{"position_m", vector_to_json(T.translation())}, {"rotation_matrix", rows}};
}

Json diagnostics_to_json(const Diagnostics& d) {
  Json values = Json::object();
  for (const auto& [key, v] : d.values) values[key] = json_number(v);
  Json steps = Json::array();
  for (const auto& [name, seconds] : d.step_times_s) steps.push_back({{"step", name}, {"time_s", json_number(seconds)}});
  return {{"values", values}, {"step_times_s", steps}};
}

namespace {
[[noreturn]] void fail(const std::string& where, const std::string& problem);
}  // namespace

double real_from_json(const Json& v, const std::string& where) {
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!v.is_number()) fail(where, "must be a number");
  return v.get<double>();
}

namespace {

[[noreturn]] void fail(const std::string& where, const std::string& problem) { throw Error(where + ": " + problem); }

const Json& field(const Json& object, const char* key, const std::string& where) {
  if (!object.is_object()) fail(where, "must be an object");
  auto it = object.find(key);
  if (it == object.end()) fail(where + "." + key, "is missing");
  return *it;
}

double real(const Json& v, const std::string& where) { return real_from_json(v, where); }

Eigen::VectorXd reals(const Json& v, int n, const std::string& where) {
  if (!v.is_array() || v.size() != std::size_t(n)) fail(where, "must be a list of " + std::to_string(n) + " numbers");
  Eigen::VectorXd out(n);
  for (int i = 0; i < n; ++i) out[i] = real(v[std::size_t(i)], where + "[" + std::to_string(i) + "]");
  return out;
}

Eigen::Matrix3d matrix_rows(const Json& v, const std::string& where) {
  if (!v.is_array() || v.size() != 3) fail(where, "must be 3 rows of 3 numbers");
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r) R.row(r) = reals(v[std::size_t(r)], 3, where + "[" + std::to_string(r) + "]").transpose();
  return R;
}

}  // namespace

Eigen::Isometry3d pose_from_json(const Json& pose, const std::string& where) {
  if (!pose.is_object()) fail(where, "must be an object");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  std::string rotation_key = "rotation_matrix";
  if (pose.contains("xyz")) {  // grasps.json version 1
    T.translation() = reals(field(pose, "xyz", where), 3, where + ".xyz");
    T.linear() = matrix_rows(field(pose, "rotation", where), where + ".rotation");
    rotation_key = "rotation";
  } else if (pose.contains("quaternion_wxyz")) {  // records before the one pose encoding
    T.translation() = reals(field(pose, "position_m", where), 3, where + ".position_m");
    const Eigen::VectorXd q = reals(field(pose, "quaternion_wxyz", where), 4, where + ".quaternion_wxyz");
    if (!q.allFinite() || std::abs(q.norm() - 1.0) > 1e-6) fail(where + ".quaternion_wxyz", "is not a unit quaternion");
    T.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
    rotation_key = "quaternion_wxyz";
  } else {
    T.translation() = reals(field(pose, "position_m", where), 3, where + ".position_m");
    T.linear() = matrix_rows(field(pose, "rotation_matrix", where), where + ".rotation_matrix");
  }
  const Eigen::Matrix3d R = T.linear();
  if (!R.allFinite() || !T.translation().allFinite()) fail(where, "holds a non-finite number");
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0.0)
    fail(where + "." + rotation_key, "is not a rotation matrix");
  return T;
}

Diagnostics diagnostics_from_json(const Json& diagnostics, const std::string& where) {
  Diagnostics d;
  const Json& values = field(diagnostics, "values", where);
  if (!values.is_object()) fail(where + ".values", "must be an object");
  for (auto it = values.begin(); it != values.end(); ++it)
    d.values[it.key()] = real(it.value(), where + ".values." + it.key());
  const Json& steps = field(diagnostics, "step_times_s", where);
  if (!steps.is_array()) fail(where + ".step_times_s", "must be a list");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string at = where + ".step_times_s[" + std::to_string(i) + "]";
    const Json& s = steps[i];
    if (s.is_array() && s.size() == 2 && s[0].is_string()) {  // [name, seconds]: grasps.json version 1
      d.add_time(s[0].get<std::string>(), real(s[1], at));
      continue;
    }
    const Json& name = field(s, "step", at);
    if (!name.is_string()) fail(at + ".step", "must be a string");
    d.add_time(name.get<std::string>(), real(field(s, "time_s", at), at + ".time_s"));
  }
  return d;
}

std::string json_line(const Json& value) { return value.dump(-1, ' ', false, Json::error_handler_t::replace); }

std::string json_pretty(const Json& value) { return value.dump(2, ' ', false, Json::error_handler_t::replace); }

}  // namespace graspbench
