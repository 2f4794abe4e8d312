// Plugin entry of bullet_check: the descriptor and a thin GraspChecker over run_check().
#include "bullet_checker.hpp"

#include <graspbench/grasp_checker.hpp>
#include <graspbench/plugin.hpp>

namespace graspbench::bullet_check {
namespace {

class BulletCheck final : public GraspChecker {
 public:
  explicit BulletCheck(const ParamSet& params) : config_(config_from_params(params)) {}
  void prepare(const Scene& scene) override { prepare_scene(config_, scene); }

  CheckResult check(const CheckRequest& request, Rng& rng) override {
    // run_check catches everything itself; this guard is for allocation failures around it.
    try {
      return run_check(config_, request, rng);
    } catch (const std::exception& e) {
      CheckResult r;
      r.status = Status::error;
      r.message = std::string("bullet_check: ") + e.what();
      return r;
    }
  }

 private:
  CheckConfig config_;
};

Plugin* create(const ParamSet& params) { return new BulletCheck(params); }

PluginDescriptor make_descriptor() {
  PluginDescriptor d;
  d.kind = PluginKind::grasp_checker;
  d.name = "bullet_check";
  d.summary = "Bullet physics grasp check: approach, close until stall, lift, shake, hold (docs/physics_check.md)";
  d.params = param_specs();
  d.create = &create;
  return d;
}

}  // namespace
}  // namespace graspbench::bullet_check

GRASPBENCH_EXPORT_PLUGIN(graspbench::bullet_check::make_descriptor)
