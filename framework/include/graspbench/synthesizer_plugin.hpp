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
/// turns any exception into Status::error, so none crosses the plugin boundary. The function
/// itself starts from StepClock and accept_parallel_jaw_request, as the baselines do.

#include <graspbench/grasp_synthesizer.hpp>
#include <graspbench/parallel_jaw.hpp>
#include <graspbench/plugin.hpp>

#include <chrono>
#include <exception>
#include <string>
#include <utility>
#include <vector>

namespace graspbench {

/// A synthesiser function: config, request, the trial's Rng -> ranked grasps.
template <class Config>
using SynthesizeFunction = GraspResult (*)(const Config&, const GraspRequest&, Rng&);

/// Seconds since construction: a synthesiser's step times (Diagnostics::add_time) count from its start.
class StepClock {
 public:
  double elapsed_s() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// The check a parallel-jaw synthesiser starts with (read_parallel_jaw_request): true with the
/// finite object points (camera frame [m]) in `points_camera`, or false with `result` set to
/// invalid_input and the message "<plugin>: <what is wrong>".
inline bool accept_parallel_jaw_request(const char* plugin, const GraspRequest& request, std::size_t min_points,
                                        std::vector<Eigen::Vector3d>* points_camera, GraspResult* result) {
  const std::string why = read_parallel_jaw_request(request, min_points, points_camera);
  if (why.empty()) return true;
  result->status = Status::invalid_input;
  result->message = std::string(plugin) + ": " + why;
  return false;
}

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
