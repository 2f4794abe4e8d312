#pragma once
/// \file plugin.hpp
/// The plugin ABI. A plugin is a shared library exporting two C symbols:
///   - `graspbench_plugin_abi_version` (const int), checked by the host before anything else;
///   - `graspbench_plugin_descriptor` (function returning the PluginDescriptor).
/// Use GRASPBENCH_EXPORT_PLUGIN(fn) once per library; see docs/writing_plugins.md.

#include <graspbench/params.hpp>

#include <boost/config.hpp>

#include <random>
#include <string>
#include <vector>

/// Bumped whenever a public type or interface used across the plugin boundary changes layout.
#define GRASPBENCH_ABI_VERSION 3

namespace graspbench {

/// Every random number a plugin draws comes from an Rng handed to it by the host,
/// seeded from (experiment seed, trial, stage): see rng.hpp.
using Rng = std::mt19937_64;

enum class PluginKind { sensor, segmenter, grasp_synthesizer, motion_planner, robot_backend, grasp_checker };

/// "sensor", "segmenter", "grasp_synthesizer", ...
const char* to_string(PluginKind kind);
/// Inverse of to_string; returns false for an unknown name.
bool parse_plugin_kind(const std::string& text, PluginKind* kind);

/// Base of every plugin object. Plugins are created by the host through the descriptor's factory
/// and destroyed by the host; the library stays loaded while any object it made is alive.
class Plugin {
 public:
  virtual ~Plugin();
};

/// Creates a plugin object from validated parameters (every declared parameter present).
/// May throw graspbench::Error for a combination of values the declaration cannot express.
using PluginFactory = Plugin* (*)(const ParamSet& params);

/// What a plugin library says about itself.
struct PluginDescriptor {
  PluginKind kind = PluginKind::sensor;
  std::string name;     ///< unique, snake_case; what experiments write after `plugin:`
  int abi_version = GRASPBENCH_ABI_VERSION;
  std::string summary;  ///< one line
  std::vector<ParamSpec> params;
  PluginFactory create = nullptr;
};

/// A plugin's descriptor in one call: kind, name, one-line summary, the declared parameters and
/// the factory.
inline PluginDescriptor describe_plugin(PluginKind kind, std::string name, std::string summary,
                                        std::vector<ParamSpec> params, PluginFactory create) {
  PluginDescriptor d;
  d.kind = kind;
  d.name = std::move(name);
  d.summary = std::move(summary);
  d.params = std::move(params);
  d.create = create;
  return d;
}

/// The same, with the parameters declared by `describe` (params.hpp: one binding per field).
template <class Config>
PluginDescriptor describe_plugin(PluginKind kind, std::string name, std::string summary,
                                 void (*describe)(ParamVisitor&, Config&), PluginFactory create) {
  return describe_plugin(kind, std::move(name), std::move(summary), param_specs(describe), create);
}

/// A factory building `Impl` from the Config that `Describe` reads, for plugins whose parameters
/// need no check beyond their declarations: `&create_from_params<MySynth, Config, describe>`.
template <class Impl, class Config, void (*Describe)(ParamVisitor&, Config&)>
Plugin* create_from_params(const ParamSet& params) {
  return new Impl(read_config(Describe, params));
}

}  // namespace graspbench

/// Exports the ABI version and the descriptor returned by `descriptor_fn` (a function taking no
/// arguments and returning a graspbench::PluginDescriptor).
#define GRASPBENCH_EXPORT_PLUGIN(descriptor_fn)                                             \
  extern "C" BOOST_SYMBOL_EXPORT const int graspbench_plugin_abi_version =                 \
      GRASPBENCH_ABI_VERSION;                                                              \
  extern "C" BOOST_SYMBOL_EXPORT const ::graspbench::PluginDescriptor*                     \
  graspbench_plugin_descriptor() {                                                         \
    static const ::graspbench::PluginDescriptor descriptor = descriptor_fn();              \
    return &descriptor;                                                                    \
  }
