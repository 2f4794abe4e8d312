#pragma once
// Sub-command registration for the graspbench CLI: each cli/cmd_*.cpp defines one command and
// registers it with a static GRASPBENCH_COMMAND, so main.cpp never lists commands by hand.

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace graspbench::cli {

/// Exit codes of every command.
enum ExitCode : int { kOk = 0, kTrialsFailed = 1, kUsage = 2 };

struct Command {
  std::string name;     ///< first word(s) after `graspbench`, e.g. "run" or "scene render"
  std::string summary;  ///< one line for `graspbench --help`
  std::string usage;    ///< full help text printed by `--help`
  std::function<int(const std::vector<std::string>& args)> run;
};

bool register_command(Command command);
const std::vector<Command>& commands();

/// Parsed `--flag value` / `--switch` arguments and positionals, strict: an unknown flag or a
/// missing value throws UsageError.
class Args {
 public:
  Args(const std::vector<std::string>& args, const std::vector<std::string>& value_flags,
       const std::vector<std::string>& switch_flags);
  bool has(const std::string& flag) const;
  std::string value(const std::string& flag, const std::string& fallback = "") const;
  double real(const std::string& flag, double fallback) const;
  long long integer(const std::string& flag, long long fallback) const;
  /// An integer that must be >= 0 (seeds, trial indices, counts).
  long long non_negative(const std::string& flag, long long fallback) const;
  /// The value of an input-file flag, looked up as a path in a YAML file is: as given (absolute
  /// or from the working folder), else under the data roots (resolve_data_path), so
  /// `--gripper configs/grippers/x.yaml` works from any folder. Empty when the flag is absent.
  std::filesystem::path input_path(const std::string& flag) const;
  /// Every value of a flag given several times (e.g. --param a=1 --param b=2).
  std::vector<std::string> values(const std::string& flag) const;
  const std::vector<std::string>& positional() const { return positional_; }
  bool help() const { return help_; }

 private:
  std::vector<std::pair<std::string, std::string>> values_;
  std::vector<std::string> positional_;
  bool help_ = false;
};

/// A command-line input file (a positional argument) looked up as Args::input_path does.
std::filesystem::path input_path(const std::string& text);

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace graspbench::cli

#define GRASPBENCH_CONCAT_INNER(a, b) a##b
#define GRASPBENCH_CONCAT(a, b) GRASPBENCH_CONCAT_INNER(a, b)
/// GRASPBENCH_COMMAND({"name", "summary", "usage", run_function});
#define GRASPBENCH_COMMAND(...) \
  static const bool GRASPBENCH_CONCAT(graspbench_command_, __LINE__) = \
      ::graspbench::cli::register_command(::graspbench::cli::Command __VA_ARGS__)
