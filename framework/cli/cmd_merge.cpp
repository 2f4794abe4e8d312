// graspbench merge / diff: results folders as a whole (graspbench/results_folder.hpp).
#include "command.hpp"

#include <graspbench/registry.hpp>
#include <graspbench/results_folder.hpp>

#include <iostream>

namespace graspbench::cli {
namespace {

const char* const kMergeUsage =
    "usage: graspbench merge DIR... --out DIR [--overwrite]\n\n"
    "Merges results folders of one experiment, normally the parts of a sharded run\n"
    "(`graspbench run --shard K/N`, `graspbench slurm`), into one folder holding what a single\n"
    "unsharded run with the same seed writes: results.jsonl in the run's order (scene, trial,\n"
    "synthesiser), experiment_hash.json, experiment.yaml, records/<id>/ artifacts and the\n"
    "summaries; merge.json lists the folders merged and every record missing or held twice.\n"
    "Folders of different experiments (their experiment hashes differ), seeds, trial counts or\n"
    "splits are refused, as is an experiment file changed since the folders were run.\n\n"
    "  --out DIR      the merged folder (not one of the inputs)\n"
    "  --overwrite    replace DIR/results.jsonl if it exists\n\n"
    "exit: 0 complete, 1 merged but records are missing, unexpected or held twice with different\n"
    "content (each listed), 2 bad usage, folders that do not belong together, or DIR already has results";

void print_list(const char* what, const std::vector<std::string>& items) {
  if (items.empty()) return;
  std::cout << "  " << items.size() << " " << what << ":\n";
  const std::size_t shown = std::min<std::size_t>(items.size(), 20);
  for (std::size_t i = 0; i < shown; ++i) std::cout << "    " << items[i] << "\n";
  if (shown < items.size()) std::cout << "    ... and " << items.size() - shown << " more (merge.json lists all)\n";
}

int merge(const std::vector<std::string>& argv) {
  const Args args(argv, {"--out"}, {"--overwrite"});
  if (args.positional().empty()) throw UsageError("expected one or more results folders");
  if (!args.has("--out")) throw UsageError("--out DIR is required");
  std::vector<std::filesystem::path> dirs(args.positional().begin(), args.positional().end());
  MergeOptions options;
  options.out_dir = args.value("--out");
  options.overwrite = args.has("--overwrite");
  const Registry registry;
  const MergeSummary s = merge_results(dirs, registry, options);
  std::cout << "merged " << s.folders << " folder(s): " << s.records_written << " of " << s.records_expected
            << " records to " << s.results_file.string() << "\n";
  print_list("shard(s) absent", s.shards_absent);
  print_list("record(s) missing", s.missing);
  print_list("record(s) held twice, same content (one kept)", s.duplicates);
  print_list("record(s) held twice, different content (the first kept)", s.conflicts);
  print_list("record(s) of no trial of the experiment (dropped)", s.unexpected);
  return s.complete() ? kOk : kTrialsFailed;
}

const char* const kDiffUsage =
    "usage: graspbench diff DIR_A DIR_B\n\n"
    "Compares two results folders record by record (by id): the experiment hash, records only one\n"
    "holds, and every field of the records both hold, timings and record order aside. Use it to\n"
    "check that a merged sharded run equals a local one, or to see what a change did to a run.\n\n"
    "exit: 0 the same records, 1 they differ (each difference printed), 2 bad usage or not results folders";

int diff(const std::vector<std::string>& argv) {
  const Args args(argv, {}, {});
  if (args.positional().size() != 2) throw UsageError("expected two results folders");
  const auto differences = compare_results_folders(args.positional()[0], args.positional()[1]);
  if (differences.empty()) {
    std::cout << "same records (timings and order aside)\n";
    return kOk;
  }
  std::cout << differences.size() << " difference(s):\n";
  for (const auto& d : differences) std::cout << "  " << d << "\n";
  return kTrialsFailed;
}

}  // namespace

GRASPBENCH_COMMAND({"merge", "merge the results folders of a sharded run into one", kMergeUsage, merge});
GRASPBENCH_COMMAND({"diff", "compare two results folders record by record", kDiffUsage, diff});

}  // namespace graspbench::cli
