// Plugin entry of the C-shape grasp synthesiser (Lei et al. 2018). The algorithm lives in the
// cshape_core static library; this file only declares and creates it.
#include <cshape/config.hpp>
#include <cshape/synthesizer.hpp>

#include <graspbench/grasp_synthesizer.hpp>
#include <graspbench/plugin.hpp>

#include <exception>

namespace {

class CShapeSynthesizer final : public graspbench::GraspSynthesizer {
 public:
  explicit CShapeSynthesizer(const graspbench::ParamSet& params) {
    model_.config = cshape::config_from_params(params);
  }

  graspbench::GraspResult synthesize(const graspbench::GraspRequest& request,
                                     graspbench::Rng& rng) override {
    try {
      cshape::Model model = model_;
      if (std::string why = cshape::resolve_dims(model.config, request.gripper, &model.dims); !why.empty()) {
        graspbench::GraspResult r;
        r.status = graspbench::Status::invalid_input;
        r.message = "cshape: " + why;
        return r;
      }
      return cshape::synthesize(model, workspace_, request, rng);
    } catch (const std::exception& e) {
      graspbench::GraspResult r;
      r.status = graspbench::Status::error;
      r.message = std::string("cshape: ") + e.what();
      return r;
    } catch (...) {
      graspbench::GraspResult r;
      r.status = graspbench::Status::error;
      r.message = "cshape: unknown exception";
      return r;
    }
  }

 private:
  cshape::Model model_;
  cshape::Workspace workspace_;  // reused across calls: no allocation once warmed up
};

graspbench::Plugin* create(const graspbench::ParamSet& params) { return new CShapeSynthesizer(params); }

graspbench::PluginDescriptor make_descriptor() {
  return graspbench::describe_plugin(
      graspbench::PluginKind::grasp_synthesizer, "cshape",
      "Lei et al. 2018 C-shape grasp synthesis for under-actuated grippers (Steps 2-8, Fig. 4)",
      cshape::cshape_param_specs(), &create);
}

}  // namespace

GRASPBENCH_EXPORT_PLUGIN(make_descriptor)
