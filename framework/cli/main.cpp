// graspbench: the command-line entry point. Commands register themselves (command.hpp).
#include "command.hpp"

#include <graspbench/error.hpp>
#include <graspbench/experiment.hpp>
#include <graspbench/plugin.hpp>
#include <graspbench/safe_io.hpp>

#include <iostream>

namespace {

void print_overview() {
  std::cout << "graspbench — a workbench for grasping unknown objects\n\n"
               "usage: graspbench <command> [options]   (graspbench <command> --help for details)\n"
               "       graspbench --version\n\n"
               "commands:\n";
  for (const auto& c : graspbench::cli::commands()) {
    std::cout << "  " << c.name << std::string(c.name.size() < 20 ? 20 - c.name.size() : 1, ' ') << c.summary << "\n";
  }
  std::cout << "\nexit codes: 0 success, 1 some trials failed or a file could not be written, 2 usage or\n"
               "configuration error (or the output folder is in use)\n";
}

/// The command whose (possibly multi-word) name is the longest prefix of the arguments.
const graspbench::cli::Command* find_command(const std::vector<std::string>& args, std::size_t* words) {
  const graspbench::cli::Command* best = nullptr;
  for (const auto& c : graspbench::cli::commands()) {
    std::size_t n = 0, pos = 0;
    bool match = true;
    while (pos <= c.name.size()) {
      const std::size_t end = std::min(c.name.find(' ', pos), c.name.size());
      if (n >= args.size() || args[n] != c.name.substr(pos, end - pos)) {
        match = false;
        break;
      }
      ++n;
      pos = end + 1;
    }
    if (match && (!best || n > *words)) {
      best = &c;
      *words = n;
    }
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace graspbench::cli;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_overview();
    return args.empty() ? kUsage : kOk;
  }
  if (args[0] == "--version") {
    std::cout << "graspbench " << graspbench::graspbench_version() << " (plugin ABI " << GRASPBENCH_ABI_VERSION
              << ")\n";
    return kOk;
  }
  std::size_t words = 0;
  const Command* command = find_command(args, &words);
  if (!command) {
    std::cerr << "graspbench: unknown command '" << args[0] << "' (graspbench --help lists them)\n";
    return kUsage;
  }
  const std::vector<std::string> rest(args.begin() + static_cast<long>(words), args.end());
  try {
    for (const auto& a : rest) {
      if (a == "--help" || a == "-h") {
        std::cout << command->usage << "\n";
        return kOk;
      }
    }
    return command->run(rest);
  } catch (const UsageError& e) {
    std::cerr << "graspbench " << command->name << ": " << e.what() << "\n" << command->usage << "\n";
    return kUsage;
  } catch (const graspbench::IoError& e) {
    // The configuration was fine; the disk or the OS failed (what is on disk stays resumable).
    std::cerr << "graspbench " << command->name << ": " << e.what() << "\n";
    return kTrialsFailed;
  } catch (const graspbench::ConfigError& e) {
    std::cerr << "graspbench " << command->name << ": " << e.what() << "\n";
    return kUsage;
  } catch (const graspbench::Error& e) {
    std::cerr << "graspbench " << command->name << ": " << e.what() << "\n";
    return kUsage;
  } catch (const std::exception& e) {
    std::cerr << "graspbench " << command->name << ": unexpected error: " << e.what() << "\n";
    return kUsage;
  }
}
