#include "command.hpp"

#include <graspbench/config.hpp>

#include <algorithm>

namespace graspbench::cli {

namespace {
std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace

bool register_command(Command command) {
  registry().push_back(std::move(command));
  std::sort(registry().begin(), registry().end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  return true;
}

const std::vector<Command>& commands() { return registry(); }

Args::Args(const std::vector<std::string>& args, const std::vector<std::string>& value_flags,
           const std::vector<std::string>& switch_flags) {
  auto is = [](const std::vector<std::string>& list, const std::string& flag) {
    return std::find(list.begin(), list.end(), flag) != list.end();
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      help_ = true;
    } else if (a.rfind("--", 0) == 0) {
      std::string flag = a, value;
      const auto eq = a.find('=');
      const bool inline_value = eq != std::string::npos;
      if (inline_value) {
        flag = a.substr(0, eq);
        value = a.substr(eq + 1);
      }
      if (is(switch_flags, flag) && !inline_value) {
        values_.emplace_back(flag, "");
      } else if (is(value_flags, flag)) {
        if (!inline_value) {
          if (i + 1 >= args.size()) throw UsageError(flag + " needs a value");
          // "--out --quiet" is a forgotten value, not a folder named --quiet (--out=--x still works).
          if (args[i + 1].rfind("--", 0) == 0) throw UsageError(flag + " needs a value, got the option " + args[i + 1]);
          value = args[++i];
        }
        values_.emplace_back(flag, value);
      } else {
        throw UsageError("unknown option " + flag);
      }
    } else {
      positional_.push_back(a);
    }
  }
}

bool Args::has(const std::string& flag) const {
  return std::any_of(values_.begin(), values_.end(), [&](const auto& v) { return v.first == flag; });
}

std::string Args::value(const std::string& flag, const std::string& fallback) const {
  for (auto it = values_.rbegin(); it != values_.rend(); ++it)
    if (it->first == flag) return it->second;
  return fallback;
}

std::filesystem::path input_path(const std::string& text) {
  return text.empty() ? std::filesystem::path() : graspbench::resolve_data_path(text, {});
}

std::filesystem::path Args::input_path(const std::string& flag) const {
  return has(flag) ? cli::input_path(value(flag)) : std::filesystem::path();
}

std::vector<std::string> Args::values(const std::string& flag) const {
  std::vector<std::string> out;
  for (const auto& v : values_)
    if (v.first == flag) out.push_back(v.second);
  return out;
}

double Args::real(const std::string& flag, double fallback) const {
  if (!has(flag)) return fallback;
  const std::string text = value(flag);
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size()) throw std::invalid_argument(text);
    return v;
  } catch (const std::exception&) {
    throw UsageError(flag + " '" + text + "' is not a number");
  }
}

long long Args::integer(const std::string& flag, long long fallback) const {
  if (!has(flag)) return fallback;
  const std::string text = value(flag);
  try {
    std::size_t used = 0;
    const long long v = std::stoll(text, &used);
    if (used != text.size()) throw std::invalid_argument(text);
    return v;
  } catch (const std::exception&) {
    throw UsageError(flag + " '" + text + "' is not an integer");
  }
}

long long Args::non_negative(const std::string& flag, long long fallback) const {
  const long long v = integer(flag, fallback);
  if (v < 0) throw UsageError(flag + " must be >= 0");
  return v;
}

}  // namespace graspbench::cli
