// A motion planner that dies with SIGSEGV when asked to plan, or (planner: hang) never returns
// (test-only).
#include <graspbench/motion_planner.hpp>

#include <chrono>
#include <csignal>
#include <string>
#include <thread>

namespace {

class CrashingPlanner : public graspbench::MotionPlanner {
 public:
  explicit CrashingPlanner(std::string mode) : mode_(std::move(mode)) {}
  graspbench::PlanResult plan(const graspbench::PlanRequest&, graspbench::Rng&) override {
    if (mode_ == "hang") {
      for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));  // a planner ignoring its time limit
    }
    std::raise(SIGSEGV);  // what a planner dereferencing a dangling pointer would do
    return {};
  }

 private:
  std::string mode_;
};

struct Config {
  std::string planner = "crash";
};

void describe(graspbench::ParamVisitor& v, Config& c) {
  v.text("planner", c.planner, {"crash", "hang"}, "crash: raise SIGSEGV in plan(); hang: never return from plan()");
}

graspbench::Plugin* create(const graspbench::ParamSet& params) {
  return new CrashingPlanner(graspbench::read_config(describe, params).planner);
}

graspbench::PluginDescriptor make_descriptor() {
  return graspbench::describe_plugin(graspbench::PluginKind::motion_planner, "crashing_planner",
                                     "Test-only planner that segfaults in plan()", describe, &create);
}

}  // namespace

GRASPBENCH_EXPORT_PLUGIN(make_descriptor)
