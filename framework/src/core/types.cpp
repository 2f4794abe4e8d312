#include <graspbench/error.hpp>
#include <graspbench/grasp_checker.hpp>
#include <graspbench/grasp_synthesizer.hpp>
#include <graspbench/motion_planner.hpp>
#include <graspbench/robot_backend.hpp>
#include <graspbench/segmenter.hpp>
#include <graspbench/sensor.hpp>

#include <cmath>
#include <ostream>

namespace graspbench {

std::size_t PointCloud::count_finite() const {
  std::size_t n = 0;
  for (const auto& p : points) n += p.allFinite() ? 1 : 0;
  return n;
}

double Trajectory::length() const {
  double total = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) total += (waypoints[i] - waypoints[i - 1]).norm();
  return total;
}

// Out-of-line destructors anchor each interface's type information in this library, so
// dynamic_cast from a plugin's object works across the library boundary.
Plugin::~Plugin() = default;
Sensor::~Sensor() = default;
Segmenter::~Segmenter() = default;
GraspSynthesizer::~GraspSynthesizer() = default;
MotionPlanner::~MotionPlanner() = default;
RobotBackend::~RobotBackend() = default;
GraspChecker::~GraspChecker() = default;
void GraspChecker::prepare(const Scene& /*scene*/) {}

const char* to_string(Status status) {
  switch (status) {
    case Status::ok: return "ok";
    case Status::no_result: return "no_result";
    case Status::invalid_input: return "invalid_input";
    case Status::error: return "error";
    case Status::timeout: return "timeout";
    case Status::crash: return "crash";
  }
  return "unknown";
}

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::exact: return "exact";
    case PlanStatus::approximate: return "approximate";
    case PlanStatus::timeout: return "timeout";
    case PlanStatus::invalid_start: return "invalid_start";
    case PlanStatus::invalid_goal: return "invalid_goal";
    case PlanStatus::crash: return "crash";
    case PlanStatus::error: return "error";
  }
  return "unknown";
}

namespace {
constexpr std::pair<CheckOutcome, const char*> kCheckOutcomeNames[] = {
    {CheckOutcome::success, "success"},
    {CheckOutcome::slipped, "slipped"},
    {CheckOutcome::dropped, "dropped"},
    {CheckOutcome::pushed, "pushed"},
    {CheckOutcome::approach_collision, "approach_collision"},
    {CheckOutcome::no_contact, "no_contact"},
    {CheckOutcome::no_force_closure, "no_force_closure"},
    {CheckOutcome::insufficient_grip, "insufficient_grip"},
};
}  // namespace

const char* to_string(CheckOutcome outcome) {
  for (const auto& [o, name] : kCheckOutcomeNames)
    if (o == outcome) return name;
  return "unknown";
}

bool parse_check_outcome(const std::string& text, CheckOutcome* outcome) {
  for (const auto& [o, name] : kCheckOutcomeNames) {
    if (text == name) {
      *outcome = o;
      return true;
    }
  }
  return false;
}

bool held(CheckOutcome outcome) { return outcome == CheckOutcome::success || outcome == CheckOutcome::slipped; }

std::ostream& operator<<(std::ostream& out, CheckOutcome outcome) { return out << to_string(outcome); }

namespace {
constexpr std::pair<PluginKind, const char*> kKindNames[] = {
    {PluginKind::sensor, "sensor"},
    {PluginKind::segmenter, "segmenter"},
    {PluginKind::grasp_synthesizer, "grasp_synthesizer"},
    {PluginKind::motion_planner, "motion_planner"},
    {PluginKind::robot_backend, "robot_backend"},
    {PluginKind::grasp_checker, "grasp_checker"},
};
}  // namespace

const char* to_string(PluginKind kind) {
  for (const auto& [k, name] : kKindNames)
    if (k == kind) return name;
  return "unknown";
}

bool parse_plugin_kind(const std::string& text, PluginKind* kind) {
  for (const auto& [k, name] : kKindNames) {
    if (text == name) {
      *kind = k;
      return true;
    }
  }
  return false;
}

ConfigError::ConfigError(std::filesystem::path file, int line, std::string key, std::string value,
                         std::string problem)
    : Error([&] {
        std::string where = file.string();
        if (line > 0) where += ":" + std::to_string(line);
        std::string text = where + ": ";
        if (!key.empty()) text += "key '" + key + "'";
        if (!value.empty()) text += (key.empty() ? "value '" : " = '") + value + "'";
        if (!key.empty() || !value.empty()) text += ": ";
        return text + problem;
      }()),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      value_(std::move(value)),
      problem_(std::move(problem)) {}

}  // namespace graspbench
