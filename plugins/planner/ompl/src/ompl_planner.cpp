#include "ompl_planner.hpp"

#include "planner_factory.hpp"

#include <graspbench/config.hpp>
#include <graspbench/error.hpp>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>

namespace graspbench::ompl_planner {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

bool parse_number(const std::string& text, double* value) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

/// The planner's parameters as it used them (after setup(), which fills defaults such as
/// `range`) and what its planner data says (graph states / motions, planner-specific
/// properties): diagnostics `param:<name>` and `property:<name TYPE>`, the names of OMPL's
/// benchmark logs, which the planner benchmark writes there.
void report_planner_state(const ob::Planner& planner, const ob::SpaceInformationPtr& si, Diagnostics& d) {
  std::map<std::string, std::string> params;
  planner.params().getParams(params);
  for (const auto& [name, text] : params) {
    double v = 0;
    if (parse_number(text, &v)) d.values["param:" + name] = v;
  }
  ob::PlannerData data(si);
  planner.getPlannerData(data);
  d.values["property:graph states INTEGER"] = static_cast<double>(data.numVertices());
  d.values["property:graph motions INTEGER"] = static_cast<double>(data.numEdges());
  for (const auto& [name, text] : data.properties) {
    double v = 0;
    if (parse_number(text, &v)) d.values["property:" + name] = v;
  }
}

/// Samples an anytime planner's progress properties ("best cost REAL", "iterations INTEGER")
/// every `period_s` while it solves, as OMPL's Benchmark does; diagnostics
/// `progress:<sample>:<name TYPE>` with "time REAL" the seconds since the solve began.
class ProgressSampler {
 public:
  ProgressSampler(const ob::Planner& planner, Diagnostics& d, double period_s)
      : properties_(planner.getPlannerProgressProperties()), d_(d), period_s_(period_s) {
    if (!properties_.empty()) thread_ = std::thread([this] { run(); });
  }
  ~ProgressSampler() { stop(); }
  void stop() {
    if (!thread_.joinable()) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    thread_.join();
    for (std::size_t k = 0; k < samples_.size(); ++k) {
      char index[24];
      std::snprintf(index, sizeof(index), "%04zu", k);
      for (const auto& [name, value] : samples_[k]) d_.values["progress:" + std::string(index) + ":" + name] = value;
    }
  }

 private:
  void run() {
    const auto start = std::chrono::steady_clock::now();
    std::unique_lock<std::mutex> lock(mutex_);
    constexpr std::size_t kMaxSamples = 1000;
    while (samples_.size() < kMaxSamples) {
      if (wake_.wait_for(lock, std::chrono::duration<double>(period_s_), [this] { return done_; })) break;
      std::map<std::string, double> sample;
      sample["time REAL"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      for (const auto& [name, get] : properties_) {
        double v = 0;
        if (parse_number(get(), &v)) sample[name] = v;  // "inf" before the first solution: left out
      }
      samples_.push_back(std::move(sample));
    }
  }

  ob::Planner::PlannerProgressProperties properties_;
  Diagnostics& d_;
  double period_s_;
  std::vector<std::map<std::string, double>> samples_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread thread_;
};

std::once_flag quiet_once;
void quiet_ompl() {
  // OMPL's informational chatter ("Created 42 states") would drown the benchmark's own output.
  std::call_once(quiet_once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
}

/// Sets OMPL's seed generator (every planner/sampler made afterwards draws its seed from it).
/// OMPL complains when reseeding after the first draw, though it does reseed; silence that one call.
void seed_ompl(Rng& rng) {
  const auto level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(rng() % 1000000000ULL) + 1);
  ompl::msg::setLogLevel(level);
}

std::shared_ptr<ob::RealVectorStateSpace> make_space(const std::vector<JointLimit>& limits,
                                                     const OmplPlannerConfig& config) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(limits.size()));
  ob::RealVectorBounds bounds(static_cast<unsigned>(limits.size()));
  for (std::size_t i = 0; i < limits.size(); ++i) {
    bounds.setLow(static_cast<unsigned>(i), limits[i].lower);
    bounds.setHigh(static_cast<unsigned>(i), limits[i].upper);
  }
  space->setBounds(bounds);
  // A projection on the proximal joints (they move the arm most); KPIECE/SBL/STRIDE/ProjEST use it.
  const unsigned k = std::min<unsigned>(static_cast<unsigned>(config.projection_joints),
                                        static_cast<unsigned>(limits.size()));
  std::vector<unsigned> components;
  std::vector<double> cells;
  for (unsigned i = 0; i < k; ++i) {
    components.push_back(i);
    cells.push_back((limits[i].upper - limits[i].lower) / config.projection_cells);
  }
  space->registerDefaultProjection(
      std::make_shared<ob::RealVectorOrthogonalProjectionEvaluator>(space.get(), cells, components));
  return space;
}

void apply_params(ob::Planner& planner, const StringMap& params, const std::string& name) {
  for (const auto& [key, value] : params) {
    if (!planner.params().hasParam(key)) {
      std::vector<std::string> known;
      planner.params().getParamNames(known);
      std::string message = "ompl: planner " + name + " has no parameter '" + key + "'; closest:";
      for (const auto& c : closest_matches(key, known, 3)) message += " " + c;
      message += " (all: ";
      for (std::size_t i = 0; i < known.size(); ++i) message += (i ? ", " : "") + known[i];
      throw Error(message + ")");
    }
    if (!planner.params().setParam(key, value))
      throw Error("ompl: planner " + name + " rejected " + key + " = '" + value + "'");
  }
}

PlanStatus to_plan_status(ob::PlannerStatus::StatusType status) {
  switch (status) {
    case ob::PlannerStatus::EXACT_SOLUTION: return PlanStatus::exact;
    case ob::PlannerStatus::APPROXIMATE_SOLUTION: return PlanStatus::approximate;
    case ob::PlannerStatus::TIMEOUT: return PlanStatus::timeout;
    case ob::PlannerStatus::INVALID_START: return PlanStatus::invalid_start;
    case ob::PlannerStatus::INVALID_GOAL: return PlanStatus::invalid_goal;
    case ob::PlannerStatus::CRASH: return PlanStatus::crash;
    default: return PlanStatus::error;
  }
}

JointVector to_joints(const ob::State* state, int n) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  return Eigen::Map<const Eigen::VectorXd>(values, n);
}

}  // namespace

StringMap merge_planner_params(const std::string& planner, const std::string& file, const StringMap& overrides) {
  StringMap merged;
  if (!file.empty()) {
    const std::filesystem::path path = resolve_data_path(file, std::filesystem::current_path());
    const YAML::Node root = load_yaml_file(path);
    if (!root.IsMap()) throw ConfigError(path, yaml_line(root), "", "", "expected a mapping planner -> parameters");
    for (const auto& entry : root) {
      const std::string name = entry.first.as<std::string>();
      if (canonical_planner_name(name) != planner) continue;
      if (!entry.second.IsMap())
        throw ConfigError(path, yaml_line(entry.second), name, "", "expected a mapping of OMPL parameters");
      for (const auto& kv : entry.second) merged[kv.first.as<std::string>()] = kv.second.as<std::string>();
    }
  }
  for (const auto& [k, v] : overrides) merged[k] = v;
  return merged;
}

OmplPlanner::OmplPlanner(OmplPlannerConfig config) : config_(std::move(config)) {
  quiet_ompl();
  config_.planner = canonical_planner_name(config_.planner);
  throw_unless(config_.objective == "path_length" || config_.objective == "planner_default",
               "ompl: objective must be path_length or planner_default, got '" + config_.objective + "'");
  // Validate the parameter names now, so a typo fails when the experiment loads, not mid-run.
  auto space = make_space(std::vector<JointLimit>(6), config_);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  auto planner = make_planner(config_.planner, si);
  apply_params(*planner, config_.planner_params, config_.planner);
}

PlanResult OmplPlanner::plan(const PlanRequest& request, Rng& rng) {
  PlanResult result;
  try {
    const RobotBackend* robot = request.robot;
    throw_unless(robot != nullptr, "ompl: PlanRequest.robot is null");
    const int n = robot->dof();
    throw_unless(request.start.size() == n && request.goal.size() == n,
                 "ompl: start/goal have " + std::to_string(request.start.size()) + "/" +
                     std::to_string(request.goal.size()) + " joints, the robot " + std::to_string(n));
    seed_ompl(rng);
    auto space = make_space(robot->joint_limits(), config_);
    og::SimpleSetup setup(space);  // a new setup per query: no state leaks between runs
    ob::SpaceInformationPtr si = setup.getSpaceInformation();
    // Called from several threads by PRM: RobotBackend::in_collision is thread-safe. The space
    // information owns this checker, so it is held by a plain pointer: a shared_ptr here was a
    // cycle that leaked the whole space, planner and its graph on every query (LeakSanitizer).
    const ob::SpaceInformation* space_info = si.get();
    setup.setStateValidityChecker([robot, n, space_info](const ob::State* state) {
      thread_local JointVector q;
      if (!space_info->satisfiesBounds(state)) return false;
      q = to_joints(state, n);
      return !robot->in_collision(q);
    });
    // OMPL's resolution is a fraction of the maximum extent (not radians): convert.
    si->setStateValidityCheckingResolution(config_.collision_check_resolution_rad / space->getMaximumExtent());
    ob::ScopedState<> start(space), goal(space);
    for (int i = 0; i < n; ++i) {
      start[i] = request.start[i];
      goal[i] = request.goal[i];
    }
    setup.setStartAndGoalStates(start, goal);
    if (config_.objective == "path_length")
      setup.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
    ob::PlannerPtr planner = make_planner(config_.planner, si);
    apply_params(*planner, config_.planner_params, config_.planner);
    setup.setPlanner(planner);
    setup.setup();
    result.diagnostics.values["resolution_fraction"] = si->getStateValidityCheckingResolution();
    if (!si->isValid(start.get())) {
      result.status = PlanStatus::invalid_start;
      result.message = "ompl: start configuration is in collision or out of bounds";
      return result;
    }
    if (!si->isValid(goal.get())) {
      result.status = PlanStatus::invalid_goal;
      result.message = "ompl: goal configuration is in collision or out of bounds";
      return result;
    }
    ProgressSampler progress(*planner, result.diagnostics, std::clamp(request.time_limit_s / 50, 0.02, 0.5));
    const ob::PlannerStatus status = setup.solve(request.time_limit_s);
    progress.stop();
    result.planning_time_s = setup.getLastPlanComputationTime();
    report_planner_state(*planner, si, result.diagnostics);
    result.status = to_plan_status(status);
    result.message = std::string("ompl ") + config_.planner + ": " + status.asString();
    if (result.status == PlanStatus::exact || result.status == PlanStatus::approximate) {
      og::PathGeometric path = setup.getSolutionPath();
      result.diagnostics.values["raw_path_length_rad"] = path.length();
      result.diagnostics.values["raw_path_states"] = static_cast<double>(path.getStateCount());
      if (config_.simplify && result.status == PlanStatus::exact) {
        const auto t0 = std::chrono::steady_clock::now();
        og::PathSimplifier simplifier(si);
        simplifier.simplify(path, ob::timedPlannerTerminationCondition(config_.simplification_time_limit_s));
        result.simplification_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      }
      for (std::size_t i = 0; i < path.getStateCount(); ++i)
        result.path.waypoints.push_back(to_joints(path.getState(i), n));
      result.path_length_rad = result.path.length();
    }
    result.diagnostics.add_time("solve", result.planning_time_s);
    result.diagnostics.add_time("simplify", result.simplification_time_s);
  } catch (const std::exception& e) {
    result.status = PlanStatus::error;
    result.message = e.what();
  }
  return result;
}

}  // namespace graspbench::ompl_planner
