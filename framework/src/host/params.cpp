#include <graspbench/error.hpp>
#include <graspbench/params.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace graspbench {

const char* to_string(ParamType type) {
  switch (type) {
    case ParamType::boolean: return "boolean";
    case ParamType::integer: return "integer";
    case ParamType::real: return "real";
    case ParamType::string: return "string";
    case ParamType::real_list: return "real_list";
    case ParamType::string_map: return "string_map";
  }
  return "unknown";
}

namespace {
std::string format_real(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}
}  // namespace

std::string to_string(const ParamValue& value) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return format_real(d); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const std::vector<double>& list) const {
      std::string out = "[";
      for (std::size_t i = 0; i < list.size(); ++i) out += (i ? ", " : "") + format_real(list[i]);
      return out + "]";
    }
    std::string operator()(const StringMap& map) const {
      std::string out = "{";
      bool first = true;
      for (const auto& [k, v] : map) {
        out += (first ? "" : ", ") + k + ": " + v;
        first = false;
      }
      return out + "}";
    }
  };
  return std::visit(Visitor{}, value);
}

ParamSpec real_param(std::string name, double default_value, std::string unit, std::optional<double> min,
                     std::optional<double> max, std::string doc) {
  return ParamSpec{std::move(name), ParamType::real, default_value, std::move(unit), min, max, {}, std::move(doc)};
}
ParamSpec int_param(std::string name, std::int64_t default_value, std::optional<double> min,
                    std::optional<double> max, std::string doc) {
  return ParamSpec{std::move(name), ParamType::integer, default_value, "", min, max, {}, std::move(doc)};
}
ParamSpec bool_param(std::string name, bool default_value, std::string doc) {
  return ParamSpec{std::move(name), ParamType::boolean, default_value, "", {}, {}, {}, std::move(doc)};
}
ParamSpec string_param(std::string name, std::string default_value, std::vector<std::string> choices,
                       std::string doc) {
  return ParamSpec{std::move(name), ParamType::string, std::move(default_value), "", {}, {}, std::move(choices),
                   std::move(doc)};
}
ParamSpec list_param(std::string name, std::vector<double> default_value, std::string unit, std::string doc) {
  return ParamSpec{std::move(name), ParamType::real_list, std::move(default_value), std::move(unit), {}, {}, {},
                   std::move(doc)};
}
ParamSpec map_param(std::string name, std::string doc) {
  return ParamSpec{std::move(name), ParamType::string_map, StringMap{}, "", {}, {}, {}, std::move(doc)};
}

const ParamValue& ParamSet::at(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw Error("parameter '" + name + "' is not set (was it declared?)");
  return it->second;
}

namespace {
template <class T>
const T& get_as(const ParamSet& set, const std::string& name, const char* type) {
  const ParamValue& value = set.at(name);
  if (const T* typed = std::get_if<T>(&value)) return *typed;
  throw Error("parameter '" + name + "' = " + to_string(value) + " is not a " + type);
}
}  // namespace

bool ParamSet::get_bool(const std::string& name) const { return get_as<bool>(*this, name, "boolean"); }
std::int64_t ParamSet::get_int(const std::string& name) const { return get_as<std::int64_t>(*this, name, "integer"); }
double ParamSet::get_real(const std::string& name) const {
  const ParamValue& value = at(name);
  if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<double>(*i);
  return get_as<double>(*this, name, "real");
}
const std::string& ParamSet::get_string(const std::string& name) const {
  return get_as<std::string>(*this, name, "string");
}
const std::vector<double>& ParamSet::get_list(const std::string& name) const {
  return get_as<std::vector<double>>(*this, name, "list of reals");
}
const StringMap& ParamSet::get_map(const std::string& name) const { return get_as<StringMap>(*this, name, "map"); }

namespace {
std::string check_range(const ParamSpec& spec, double v) {
  if (!std::isfinite(v)) return "must be finite";
  std::string unit = spec.unit.empty() ? "" : " " + spec.unit;
  if (spec.min && v < *spec.min) return "is below the minimum " + format_real(*spec.min) + unit;
  if (spec.max && v > *spec.max) return "is above the maximum " + format_real(*spec.max) + unit;
  return "";
}
bool type_matches(ParamType type, const ParamValue& value) {
  switch (type) {
    case ParamType::boolean: return std::holds_alternative<bool>(value);
    case ParamType::integer: return std::holds_alternative<std::int64_t>(value);
    case ParamType::real: return std::holds_alternative<double>(value) || std::holds_alternative<std::int64_t>(value);
    case ParamType::string: return std::holds_alternative<std::string>(value);
    case ParamType::real_list: return std::holds_alternative<std::vector<double>>(value);
    case ParamType::string_map: return std::holds_alternative<StringMap>(value);
  }
  return false;
}
}  // namespace

std::string check_param_value(const ParamSpec& spec, const ParamValue& value) {
  if (!type_matches(spec.type, value)) return std::string("must be of type ") + to_string(spec.type);
  switch (spec.type) {
    case ParamType::integer: return check_range(spec, static_cast<double>(std::get<std::int64_t>(value)));
    case ParamType::real:
      return check_range(spec, std::holds_alternative<double>(value)
                                   ? std::get<double>(value)
                                   : static_cast<double>(std::get<std::int64_t>(value)));
    case ParamType::real_list:
      for (double v : std::get<std::vector<double>>(value)) {
        std::string problem = check_range(spec, v);
        if (!problem.empty()) return "element " + format_real(v) + " " + problem;
      }
      return "";
    case ParamType::string: {
      const auto& s = std::get<std::string>(value);
      if (spec.choices.empty() || std::find(spec.choices.begin(), spec.choices.end(), s) != spec.choices.end())
        return "";
      std::string allowed;
      for (const auto& c : spec.choices) allowed += (allowed.empty() ? "" : ", ") + c;
      return "must be one of: " + allowed;
    }
    default: return "";
  }
}

ParamSet default_params(const std::vector<ParamSpec>& specs) {
  ParamSet set;
  for (const auto& spec : specs) set.set(spec.name, spec.default_value);
  return set;
}

void ParamVisitor::real(const char* name, double& field, const char* unit, std::optional<double> min,
                        std::optional<double> max, const char* doc) {
  if (params_) field = params_->get_real(name);
  else specs_->push_back(real_param(name, field, unit, min, max, doc));
}

void ParamVisitor::integer(const char* name, std::int64_t& field, std::optional<double> min, std::optional<double> max,
                           const char* doc) {
  if (params_) field = params_->get_int(name);
  else specs_->push_back(int_param(name, field, min, max, doc));
}

void ParamVisitor::integer(const char* name, int& field, std::optional<double> min, std::optional<double> max,
                           const char* doc) {
  std::int64_t wide = field;
  integer(name, wide, min, max, doc);
  field = static_cast<int>(wide);  // the declared range keeps it within int
}

void ParamVisitor::boolean(const char* name, bool& field, const char* doc) {
  if (params_) field = params_->get_bool(name);
  else specs_->push_back(bool_param(name, field, doc));
}

void ParamVisitor::text(const char* name, std::string& field, std::vector<std::string> choices, const char* doc) {
  if (params_) field = params_->get_string(name);
  else specs_->push_back(string_param(name, field, std::move(choices), doc));
}

void ParamVisitor::list(const char* name, std::vector<double>& field, const char* unit, const char* doc) {
  if (params_) field = params_->get_list(name);
  else specs_->push_back(list_param(name, field, unit, doc));
}

void ParamVisitor::map(const char* name, StringMap& field, const char* doc) {
  if (params_) {
    field = params_->get_map(name);
  } else {
    ParamSpec spec = map_param(name, doc);
    spec.default_value = field;
    specs_->push_back(std::move(spec));
  }
}

}  // namespace graspbench
