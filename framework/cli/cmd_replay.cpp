// graspbench replay: re-runs one record of a results folder and says whether it came out the same.
#include "command.hpp"

#include <graspbench/pipeline.hpp>

#include <iostream>

namespace graspbench::cli {
namespace {

const char* const kReplayUsage =
    "usage: graspbench replay RESULTS_DIR --record ID [--trace FILE] [--draw PNG]\n\n"
    "Re-runs record ID of a results folder (the record's \"id\" field, e.g. table_single+mug.t0.cshape)\n"
    "from what the folder stores: the experiment file and hash in RESULTS_DIR/experiment_hash.json,\n"
    "the record's seed, scene label and trial. Perception, synthesis, execution and every check run\n"
    "again in this process with the run's random streams, and the new record is compared with the\n"
    "recorded one field by field (timings left out). An experiment, gripper or scene file changed\n"
    "since the run is refused, naming what changed.\n\n"
    "  --record ID    the record to replay\n"
    "  --trace FILE   write the primary checker's trace of the best grasp (docs/physics_check.md)\n"
    "  --draw PNG     draw the object cloud with the grasps (as `graspbench draw`)\n\n"
    "exit: 0 reproduced bit for bit, 1 it differs (each difference printed), 2 bad usage/config";

int replay(const std::vector<std::string>& argv) {
  const Args args(argv, {"--record", "--trace", "--draw"}, {});
  if (args.positional().size() != 1) throw UsageError("expected one RESULTS_DIR");
  if (!args.has("--record")) throw UsageError("--record ID is required");
  ReplayOptions options;
  options.trace_file = args.value("--trace");
  options.draw_png = args.value("--draw");
  const Registry registry;
  const ReplayResult r = replay_record(args.positional()[0], args.value("--record"), registry, options);
  std::cout << "record " << args.value("--record") << ": status " << r.replayed.value("status", "?");
  if (r.replayed.contains("check_outcome")) std::cout << ", check " << r.replayed["check_outcome"].get<std::string>();
  std::cout << "\n";
  if (!options.trace_file.empty()) std::cout << "  trace: " << options.trace_file.string() << "\n";
  if (!options.draw_png.empty()) std::cout << "  picture: " << options.draw_png.string() << "\n";
  if (r.differences.empty()) {
    std::cout << "  reproduced: identical to the recorded record (timings aside)\n";
    return kOk;
  }
  std::cout << "  differs from the recorded record in " << r.differences.size() << " field(s):\n";
  for (const auto& d : r.differences) std::cout << "    " << d << "\n";
  return kTrialsFailed;
}

}  // namespace

GRASPBENCH_COMMAND({"replay", "re-run one record of a results folder and compare it", kReplayUsage, replay});

}  // namespace graspbench::cli
