#pragma once
/// \file params.hpp
/// Declared plugin parameters (OMPL's declareParam, made strict): a plugin lists every parameter
/// it reads with type, default, unit and range; the host validates a YAML `params:` map against
/// that list before the plugin is created, and hands the plugin a complete ParamSet.
///
/// A plugin declares each parameter once, as a binding to a field of its config struct
/// (ParamVisitor below, after Drake's Serialize visitors): the field's in-class initialiser is the
/// default; the binding gives name, unit, range and doc. The ParamSpec list (what the host
/// validates YAML against and `graspbench plugins` prints) and the read of a ParamSet back into
/// the struct both come from that one function. See docs/writing_plugins.md.

#include <cstdint>
#include <map>
#include <type_traits>
#include <utility>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace graspbench {

enum class ParamType { boolean, integer, real, string, real_list, string_map };

/// "boolean", "integer", ...
const char* to_string(ParamType type);

using StringMap = std::map<std::string, std::string>;
using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>, StringMap>;

/// Renders a value the way it would be written in YAML.
std::string to_string(const ParamValue& value);

/// One declared parameter.
struct ParamSpec {
  std::string name;
  ParamType type = ParamType::real;
  ParamValue default_value = 0.0;
  std::string unit;                   ///< "m", "rad", "s", "" for dimensionless
  std::optional<double> min;          ///< inclusive; integers, reals and each list element
  std::optional<double> max;          ///< inclusive
  std::vector<std::string> choices;   ///< allowed values of a string parameter (empty: any)
  std::string doc;                    ///< one sentence: what it does, and where its default comes from
};

/// Helpers that make declarations read as a table.
ParamSpec real_param(std::string name, double default_value, std::string unit,
                     std::optional<double> min, std::optional<double> max, std::string doc);
ParamSpec int_param(std::string name, std::int64_t default_value, std::optional<double> min,
                    std::optional<double> max, std::string doc);
ParamSpec bool_param(std::string name, bool default_value, std::string doc);
ParamSpec string_param(std::string name, std::string default_value, std::vector<std::string> choices,
                       std::string doc);
ParamSpec list_param(std::string name, std::vector<double> default_value, std::string unit,
                     std::string doc);
ParamSpec map_param(std::string name, std::string doc);

/// A complete, validated set of parameter values (every declared parameter present).
class ParamSet {
 public:
  void set(const std::string& name, ParamValue value) { values_[name] = std::move(value); }
  bool contains(const std::string& name) const { return values_.count(name) != 0; }
  const ParamValue& at(const std::string& name) const;  ///< throws Error naming the parameter

  bool get_bool(const std::string& name) const;
  std::int64_t get_int(const std::string& name) const;
  double get_real(const std::string& name) const;  ///< also accepts an integer value
  const std::string& get_string(const std::string& name) const;
  const std::vector<double>& get_list(const std::string& name) const;
  const StringMap& get_map(const std::string& name) const;

  const std::map<std::string, ParamValue>& values() const { return values_; }

 private:
  std::map<std::string, ParamValue> values_;
};

/// Checks `value` against `spec`; returns an empty string when valid, else the problem.
std::string check_param_value(const ParamSpec& spec, const ParamValue& value);

/// The declared defaults as a ParamSet.
ParamSet default_params(const std::vector<ParamSpec>& specs);

/// Walks the parameter bindings of a config struct. A plugin writes one function
///
///     void describe(graspbench::ParamVisitor& v, MyConfig& c) {
///       v.real("leaf_m", c.leaf_m, "m", 0.001, 0.1, "Voxel leaf of the down-sampling.");
///       v.integer("k", c.k, 3, 200, "Neighbours per normal.");
///       v.choice("mode", c.mode, {{"first", Mode::first}, {"all", Mode::all}}, "...");
///     }
///
/// and gets `param_specs(describe)` for its descriptor and `read_config(describe, params)` in
/// its factory. The visitor either collects a ParamSpec per binding (default: the field's value
/// in a value-initialised struct) or assigns each field from a validated ParamSet.
class ParamVisitor {
 public:
  /// Collects the declarations into `specs`.
  explicit ParamVisitor(std::vector<ParamSpec>* specs) : specs_(specs) {}
  /// Assigns every bound field from `params` (validated against the same declarations).
  explicit ParamVisitor(const ParamSet* params) : params_(params) {}

  void real(const char* name, double& field, const char* unit, std::optional<double> min, std::optional<double> max,
            const char* doc);
  void integer(const char* name, int& field, std::optional<double> min, std::optional<double> max, const char* doc);
  void integer(const char* name, std::int64_t& field, std::optional<double> min, std::optional<double> max,
               const char* doc);
  void boolean(const char* name, bool& field, const char* doc);
  /// A free string (`choices` empty) or one of `choices`.
  void text(const char* name, std::string& field, std::vector<std::string> choices, const char* doc);
  void list(const char* name, std::vector<double>& field, const char* unit, const char* doc);
  void map(const char* name, StringMap& field, const char* doc);
  /// An enum (or any copyable value) written as one of the given names.
  template <class E>
  void choice(const char* name, E& field, const std::vector<std::pair<std::string, E>>& names, const char* doc);

  bool reading() const { return params_ != nullptr; }

 private:
  std::vector<ParamSpec>* specs_ = nullptr;
  const ParamSet* params_ = nullptr;
};

template <class E>
void ParamVisitor::choice(const char* name, E& field, const std::vector<std::pair<std::string, E>>& names,
                          const char* doc) {
  std::vector<std::string> choices;
  std::string text_value;
  for (const auto& [n, v] : names) {
    choices.push_back(n);
    if (v == field && text_value.empty()) text_value = n;
  }
  text(name, text_value, std::move(choices), doc);
  if (!reading()) return;
  for (const auto& [n, v] : names)
    if (n == text_value) field = v;
}

/// The declarations of `describe`'s bindings, defaults from a value-initialised Config.
template <class Config>
std::vector<ParamSpec> param_specs(void (*describe)(ParamVisitor&, Config&)) {
  std::vector<ParamSpec> specs;
  Config defaults{};
  ParamVisitor visitor(&specs);
  describe(visitor, defaults);
  return specs;
}

/// A Config whose bound fields come from `params` (a complete, validated set); unbound fields
/// keep their in-class defaults.
template <class Config>
Config read_config(void (*describe)(ParamVisitor&, Config&), const ParamSet& params) {
  Config config{};
  ParamVisitor visitor(&params);
  describe(visitor, config);
  return config;
}

}  // namespace graspbench
