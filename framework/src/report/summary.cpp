// summary.md and summary*.csv from results.jsonl: the headline table (per synthesiser, overall
// and per scene), the paired comparisons, then the per (scene, synthesiser) details.
#include "report/results_model.hpp"
#include "run/runner_internal.hpp"

#include <graspbench/safe_io.hpp>
#include <graspbench/csv.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <tuple>

namespace graspbench {

namespace fs = std::filesystem;
using detail::json;
using report::format_fixed;

namespace {

/// A table as rows of cells, written as Markdown or CSV.
struct TextTable {
  std::vector<std::string> header;
  std::vector<bool> right;  ///< right-aligned (numbers) in Markdown
  std::vector<std::vector<std::string>> rows;

  void markdown(std::ostream& out) const {
    out << '|';
    for (const auto& h : header) out << ' ' << h << " |";
    out << "\n|";
    for (std::size_t i = 0; i < header.size(); ++i) out << (right[i] ? " ---: |" : " --- |");
    out << '\n';
    for (const auto& row : rows) {
      out << '|';
      for (const auto& cell : row) out << ' ' << cell << " |";
      out << '\n';
    }
  }
  void csv(const fs::path& file) const {  // the one CSV writer: RFC 4180 quoting
    CsvWriter out(file, header);
    for (const auto& row : rows) {
      for (const auto& cell : row) out << cell;
      out.end_row();
    }
    out.close();
  }
};

std::string pct(const Proportion& p) { return p.trials ? format_fixed(100 * p.estimate, 1) : ""; }

/// The headline: Markdown merges value and interval, median and p90 into one cell each; the CSV
/// keeps every number in its own column.
TextTable headline_table(const report::ResultsModel& m, bool for_csv) {
  TextTable t;
  auto col = [&](const std::string& name, bool right) {
    t.header.push_back(name);
    t.right.push_back(right);
  };
  col("synthesizer", false);
  col("scene", false);
  col("attempts", true);
  col("grasp_found_pct", true);
  if (m.checked) {
    if (for_csv) {
      col("success_pct", true);
      col("success_ci95_low_pct", true);
      col("success_ci95_high_pct", true);
      col("held_pct", true);
      col("held_ci95_low_pct", true);
      col("held_ci95_high_pct", true);
    } else {
      col("success_pct [95 % CI]", true);
      col("held_pct [95 % CI]", true);
    }
  }
  for (const auto& o : m.outcomes) col(o, true);
  for (const auto& s : m.stages) {
    if (for_csv) {
      col(s + "_time_median_s", true);
      col(s + "_time_p90_s", true);
    } else {
      col(s + " median / p90 [s]", true);
    }
  }
  for (const auto& g : m.headline) {
    std::vector<std::string> row = {g.synthesizer, g.scene, std::to_string(g.attempts), pct(g.grasp_found)};
    if (m.checked) {
      for (const Proportion* p : {&g.success, &g.held}) {
        if (for_csv) {
          row.push_back(pct(*p));
          row.push_back(format_fixed(100 * p->low, 1));
          row.push_back(format_fixed(100 * p->high, 1));
        } else {
          row.push_back(report::format_proportion(*p));
        }
      }
    }
    for (const auto& o : m.outcomes) {
      auto it = g.outcomes.find(o);
      row.push_back(std::to_string(it == g.outcomes.end() ? 0 : it->second));
    }
    for (const auto& s : m.stages) {
      auto it = g.stage_times.find(s);
      const bool has = it != g.stage_times.end();
      const std::string median = has ? format_fixed(it->second.median_s, 4) : "";
      const std::string p90 = has ? format_fixed(it->second.p90_s, 4) : "";
      if (for_csv) {
        row.push_back(median);
        row.push_back(p90);
      } else {
        row.push_back(has ? median + " / " + p90 : "");
      }
    }
    if (!for_csv && g.scene == report::kAllScenes) row[0] = "**" + row[0] + "**";
    t.rows.push_back(row);
  }
  return t;
}

TextTable paired_table(const report::ResultsModel& m) {
  TextTable t;
  t.header = {"first", "second", "scene", "pairs", "wins", "losses", "ties", "both_success", "both_failure",
              "mcnemar_exact_p"};
  t.right = {false, false, false, true, true, true, true, true, true, true};
  for (const auto& p : m.pairs) {
    const auto& c = p.comparison;
    t.rows.push_back({p.first, p.second, p.scene, std::to_string(c.pairs()), std::to_string(c.wins),
                      std::to_string(c.losses), std::to_string(c.ties()), std::to_string(c.both_success),
                      std::to_string(c.both_failure), report::format_p_value(c.p_value)});
  }
  return t;
}

// The details: one row per (scene, synthesiser) with the run's bookkeeping.
struct Group {
  std::string scene, synthesizer;
  int records = 0, ok = 0, no_result = 0, invalid_input = 0, failed = 0;
  int reached = 0, executed = 0, success = 0, checked = 0;
  std::vector<double> cloud_points, object_points;
};

void add(Group& g, const json& r) {
  ++g.records;
  const std::string status = r.value("status", "");
  if (status == "ok") ++g.ok;
  else if (status == "no_result") ++g.no_result;
  else if (status == "invalid_input") ++g.invalid_input;
  else ++g.failed;
  if (r.contains("cloud_points")) g.cloud_points.push_back(r["cloud_points"].get<double>());
  if (r.contains("object_points")) g.object_points.push_back(r["object_points"].get<double>());
  if (r.contains("execution_outcome")) {
    ++g.executed;
    g.reached += r["execution_outcome"] == "reached" ? 1 : 0;
  }
  if (r.contains("check_success")) {
    ++g.checked;
    g.success += r["check_success"].get<bool>() ? 1 : 0;
  }
}

std::string ratio_pct(int num, int den) { return den > 0 ? format_fixed(100.0 * num / den, 1) : ""; }

TextTable details_table(const Experiment& e, const std::vector<json>& records) {
  std::vector<Group> groups;
  std::map<std::pair<std::string, std::string>, std::size_t> index;
  for (const auto& r : records) {
    const auto key = std::make_pair(r.value("scene", ""), r.value("synthesizer", ""));
    auto it = index.find(key);
    if (it == index.end()) {
      it = index.emplace(key, groups.size()).first;
      Group g;
      g.scene = key.first;
      g.synthesizer = key.second;
      groups.push_back(std::move(g));
    }
    add(groups[it->second], r);
  }
  const bool any_execution = std::any_of(groups.begin(), groups.end(), [](const Group& g) { return g.executed; });
  const bool any_check = std::any_of(groups.begin(), groups.end(), [](const Group& g) { return g.checked; });
  std::vector<std::string> reference_names;
  for (const auto& [scene, figures] : e.reference)
    for (const auto& [name, value] : figures)
      if (std::find(reference_names.begin(), reference_names.end(), name) == reference_names.end())
        reference_names.push_back(name);

  TextTable t;
  t.header = {"scene", "synthesizer", "records", "ok", "no_result", "invalid_input", "failed",
              "cloud_points_median", "object_points_median"};
  if (any_execution) t.header.push_back("reached_pct");
  if (any_check) {
    t.header.push_back("checked");
    t.header.push_back("success_of_checked_pct");
  }
  for (const auto& name : reference_names) t.header.push_back("reference_" + name);
  t.right.assign(t.header.size(), true);
  t.right[0] = t.right[1] = false;
  for (const auto& g : groups) {
    std::vector<std::string> row = {g.scene,
                                    g.synthesizer,
                                    std::to_string(g.records),
                                    std::to_string(g.ok),
                                    std::to_string(g.no_result),
                                    std::to_string(g.invalid_input),
                                    std::to_string(g.failed),
                                    format_fixed(quantile(g.cloud_points, 0.5), 0),
                                    format_fixed(quantile(g.object_points, 0.5), 0)};
    if (any_execution) row.push_back(ratio_pct(g.reached, g.executed));
    if (any_check) {
      row.push_back(std::to_string(g.checked));
      row.push_back(ratio_pct(g.success, g.checked));
    }
    for (const auto& name : reference_names) {
      std::string value;
      auto scene = e.reference.find(g.scene);
      if (scene != e.reference.end()) {
        auto v = scene->second.find(name);
        if (v != scene->second.end()) value = format_fixed(v->second, 3);
      }
      row.push_back(value);
    }
    t.rows.push_back(row);
  }
  return t;
}

void write_markdown(const Experiment& e, const report::ResultsModel& m, const TextTable& details, const fs::path& file) {
  std::ostringstream md;
  md << "# " << e.name << "\n\n";
  if (!e.description.empty()) md << e.description << "\n\n";
  md << "Results of `" << e.file.filename().string() << "`. Every percentage is of attempts (records); "
     << "success = the primary checker's verdict `success`, held = success + slipped, "
     << "[95 % CI] = Wilson score interval; times are median / p90 over records. Columns: docs/results.md.\n\n";
  headline_table(m, false).markdown(md);
  md << "\n## Paired comparisons\n\n";
  if (m.synthesizers.size() < 2 || !m.checked) {
    md << (m.checked ? "One synthesiser: nothing to pair.\n" : "No physics verdicts: nothing to pair.\n");
  } else {
    md << "Each pair of synthesisers on the same (scene, trial): wins = the first succeeded and the second "
       << "did not, losses the reverse, ties = both or neither; p = exact two-sided McNemar test on wins vs "
       << "losses.\n\n";
    paired_table(m).markdown(md);
  }
  md << "\n## Details\n\n";
  if (!e.reference_source.empty()) md << "Reference columns: " << e.reference_source << ".\n\n";
  details.markdown(md);
  write_file_atomic(file, md.str());
}

/// What the summaries read of a record: its top-level values and each stage's time. Kept alone,
/// so a folder of 10^6 records (a merged sweep) is summarised in a few hundred MB, not tens of GB.
json summary_fields(json&& r) {
  json kept = json::object();
  for (auto& [key, value] : r.items()) {
    if (!value.is_structured()) kept[key] = std::move(value);
  }
  if (r.contains("stages") && r["stages"].is_object()) {
    for (const auto& [stage, details] : r["stages"].items()) {
      if (details.is_object() && details.contains("time_s")) kept["stages"][stage]["time_s"] = details["time_s"];
    }
  }
  return kept;
}

/// Records in the experiment's order (scene, trial, synthesiser), whatever order the workers
/// finished in: the tables' rows then come out the same for every --jobs, shard split and merge.
void sort_in_experiment_order(const Experiment& e, std::vector<json>& records) {
  std::map<std::string, std::size_t> scene_rank, synthesizer_rank;
  for (std::size_t i = 0; i < e.scenes.size(); ++i) scene_rank.emplace(e.scenes[i].label, i);
  for (std::size_t i = 0; i < e.grasp.size(); ++i) synthesizer_rank.emplace(e.grasp[i].label, i);
  auto rank = [](const std::map<std::string, std::size_t>& ranks, const std::string& name) {
    const auto it = ranks.find(name);
    return it == ranks.end() ? ranks.size() : it->second;
  };
  auto key = [&](const json& r) {
    return std::make_tuple(rank(scene_rank, r.value("scene", "")), r.value("trial", 0),
                           rank(synthesizer_rank, r.value("synthesizer", "")));
  };
  std::stable_sort(records.begin(), records.end(), [&](const json& a, const json& b) { return key(a) < key(b); });
}

}  // namespace

void write_summaries(const Experiment& e, const fs::path& out_dir) {
  std::vector<json> records;
  detail::for_each_result(out_dir / "results.jsonl",
                          [&](json&& r, const detail::ResultLocation&) { records.push_back(summary_fields(std::move(r))); });
  sort_in_experiment_order(e, records);
  const report::ResultsModel model = report::build_model(records);
  const TextTable details = details_table(e, records);
  headline_table(model, true).csv(out_dir / "summary.csv");
  paired_table(model).csv(out_dir / "summary_paired.csv");
  details.csv(out_dir / "summary_details.csv");
  write_markdown(e, model, details, out_dir / "summary.md");
}

}  // namespace graspbench
