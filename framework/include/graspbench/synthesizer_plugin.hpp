#pragma once
/// \file synthesizer_plugin.hpp
/// The plugin entry of a grasp synthesiser written as a free function over its Config
/// (docs/writing_plugins.md): the algorithm lives in a static library that tests and benchmarks
/// link directly, and the plugin's whole entry file is
///
///     graspbench::PluginDescriptor make_descriptor() {
///       return graspbench::synthesizer_descriptor<my::Config, &my::describe, &my::synthesize>(
///           "my_name", "One-line summary");
///     }
///     GRASPBENCH_EXPORT_PLUGIN(make_descriptor)
///
/// The adapter reads the Config once from the validated parameters (params.hpp bindings) and
/// turns any exception into Status::error, so none crosses the plugin boundary.

#include <graspbench/grasp_synthesizer.hpp>
#include <graspbench/plugin.hpp>

#include <exception>
#include <string>
#include <utility>

namespace graspbench {

/// A synthesiser function: config, request, the trial's Rng -> ranked grasps.
template <class Config>
using SynthesizeFunction = GraspResult (*)(const Config&, const GraspRequest&, Rng&);

/// A GraspSynthesizer that calls `Synthesize` with the Config it was built from.
template <class Config, SynthesizeFunction<Config> Synthesize>
class FunctionSynthesizer final : public GraspSynthesizer {
 public:
  explicit FunctionSynthesizer(Config config) : config_(std::move(config)) {}

  GraspResult synthesize(const GraspRequest& request, Rng& rng) override {
    try {
      return Synthesize(config_, request, rng);
    } catch (const std::exception& e) {
      return failure(std::string("synthesizer threw: ") + e.what());
    } catch (...) {
      return failure("synthesizer threw a non-standard exception");
    }
  }

 private:
  static GraspResult failure(std::string message) {
    GraspResult r;
    r.status = Status::error;
    r.message = std::move(message);
    return r;
  }
  Config config_;
};

/// The descriptor of a synthesiser plugin: parameters from `Describe`'s bindings, objects that
/// call `Synthesize`.
template <class Config, void (*Describe)(ParamVisitor&, Config&), SynthesizeFunction<Config> Synthesize>
PluginDescriptor synthesizer_descriptor(std::string name, std::string summary) {
  return describe_plugin(PluginKind::grasp_synthesizer, std::move(name), std::move(summary), Describe,
                         &create_from_params<FunctionSynthesizer<Config, Synthesize>, Config, Describe>);
}

}  // namespace graspbench
