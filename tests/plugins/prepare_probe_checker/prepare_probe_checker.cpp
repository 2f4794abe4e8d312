// A grasp checker that reports where its prepare() ran, to test that the host prepares every
// scene once before forking the trials: each check's diagnostics say how many scenes this
// process (or an ancestor it was forked from) prepared, and whether that was another process.
#include <graspbench/grasp_checker.hpp>

#include <unistd.h>

#include <atomic>

namespace {

// Inherited by forked workers, like any cache a real checker fills; atomic because the host
// prepares scenes on several threads.
std::atomic<pid_t> prepared_by_pid{0};
std::atomic<int> prepared_scenes{0};

class PrepareProbe final : public graspbench::GraspChecker {
 public:
  void prepare(const graspbench::Scene& scene) override {
    if (scene.objects.empty()) return;
    prepared_by_pid = ::getpid();
    ++prepared_scenes;
  }
  graspbench::CheckResult check(const graspbench::CheckRequest&, graspbench::Rng&) override {
    graspbench::CheckResult r;
    r.outcome = graspbench::CheckOutcome::success;
    const pid_t by = prepared_by_pid.load();
    r.diagnostics.values["prepared_scenes"] = prepared_scenes.load();
    r.diagnostics.values["prepared_in_an_ancestor"] = by != 0 && by != ::getpid() ? 1 : 0;
    return r;
  }
};

struct Config {};
void describe(graspbench::ParamVisitor&, Config&) {}
graspbench::Plugin* create(const graspbench::ParamSet&) { return new PrepareProbe(); }

graspbench::PluginDescriptor make_descriptor() {
  return graspbench::describe_plugin(graspbench::PluginKind::grasp_checker, "prepare_probe_checker",
                                     "Test plugin that reports where its prepare() ran", describe, &create);
}

}  // namespace

GRASPBENCH_EXPORT_PLUGIN(make_descriptor)
