// The worker of one trial: perception once, each synthesiser in its own forked child.
#include "run/runner_internal.hpp"

#include <cstdio>

namespace graspbench::detail {

namespace {

/// Messages of a worker (or of a child, tagged with its synthesiser) to the host.
TrialRecord::Listener stage_sender(WorkerChannel& channel, const std::string& synthesizer, double slack_s) {
  return [&channel, synthesizer, slack_s](const std::string& stage, double limit_s, const Json& partial) {
    json m = {{"type", "stage"}, {"stage", stage}, {"limit_s", limit_s + slack_s}, {"partial", partial}};
    if (!synthesizer.empty()) m["synthesizer"] = synthesizer;
    channel.send(m.dump());
  };
}

void send_record(WorkerChannel& channel, const json& record, double wall_time_s) {
  json r = record;
  r["wall_time_s"] = wall_time_s;
  channel.send(json{{"type", "record"}, {"record", r}}.dump());
}

/// Grasp stage `g` in a forked child of the trial's worker. The child inherits the perception
/// result (the same cloud for every synthesiser, by construction) and the plugins' state.
void run_child(const Experiment& e, const PipelinePlugins& plugins, int g, const Perception& perception,
               const TrialRecord& perception_record, const TrialId& id, double perception_s, bool isolate,
               const std::filesystem::path& artifacts_root, WorkerChannel& channel) {
  const std::string label = synthesizer_label(e, g);
  json partial = perception_record.json();
  partial["synthesizer"] = label;
  std::string stage = "grasp";
  double limit_s = e.grasp[g].time_limit_s;
  json record;
  auto on_message = [&](const std::string& line) -> std::optional<double> {
    json m;
    try {
      m = json::parse(line);
    } catch (const json::exception&) {
      return std::nullopt;  // "worker-exception: ..." lines are handled after the child ends
    }
    if (m.value("type", "") == "stage") {
      stage = m.value("stage", "?");
      partial = m["partial"];
      limit_s = m.value("limit_s", 60.0) - kChildLimitSlack_s;
      channel.send(line);  // the host moves its (later) deadline along
      return limit_s;
    }
    if (m.value("type", "") == "record") record = m["record"];
    return std::nullopt;
  };
  const WorkerOutcome outcome = run_in_worker(
      [&](WorkerChannel& child) {
        TrialRecord r(perception_record.json(), stage_sender(child, label, kChildLimitSlack_s));
        r.json()["synthesizer"] = label;
        SynthesiserOutputs outputs;
        if (!artifacts_root.empty()) outputs.artifacts_dir = artifacts_root / record_id(id.scene_label, id.trial, label);
        run_synthesiser(e, plugins, static_cast<std::size_t>(g), perception, id, r, outputs);
        child.send(json{{"type", "record"}, {"record", r.json()}}.dump());
      },
      limit_s, on_message, isolate);
  const double wall_s = perception_s + outcome.wall_time_s;
  if (outcome.kind == WorkerOutcome::Kind::crashed) {
    record = failure_record(partial, stage, "crash",
                            "worker died with " + signal_name(outcome.signal) + " during stage " + stage);
  } else if (outcome.kind == WorkerOutcome::Kind::timed_out) {
    char text[128];
    std::snprintf(text, sizeof text, "stage %s exceeded its time limit of %.3g s", stage.c_str(), limit_s);
    record = failure_record(partial, stage, "timeout", text);
  } else if (record.is_null()) {
    std::string why = "worker ended without a record";
    if (!outcome.messages.empty() && outcome.messages.back().rfind("worker-exception: ", 0) == 0) {
      why = outcome.messages.back().substr(18);
    }
    record = failure_record(partial, stage, "error", why);
  }
  send_record(channel, record, wall_s);
}

}  // namespace

void run_trial(const Experiment& e, std::uint64_t seed, const PipelinePlugins& plugins, const TrialUnit& unit,
               bool isolate, const std::filesystem::path& artifacts_root, WorkerChannel& channel) {
  const auto start = std::chrono::steady_clock::now();
  const TrialId id = trial_id(unit, seed);
  TrialRecord record(e.name, id, "-", stage_sender(channel, "", 0.0));
  Perception perception;
  const bool perceived = perceive(plugins.sensor, plugins.segmenter, unit.scene_file, 0, id, record, &perception);
  const double perception_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (unit.grasp_indices.empty()) {
    send_record(channel, record.json(), perception_s);
    return;
  }
  for (int g : unit.grasp_indices) {
    if (!perceived) {
      // Every synthesiser of the trial gets the perception failure as its record.
      json r = record.json();
      r["synthesizer"] = synthesizer_label(e, g);
      send_record(channel, r, perception_s);
      continue;
    }
    run_child(e, plugins, g, perception, record, id, perception_s, isolate, artifacts_root, channel);
  }
}

}  // namespace graspbench::detail
