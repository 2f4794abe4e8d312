// What a run's records depend on (graspbench/experiment.hpp: ExperimentFingerprint), so that
// --resume can refuse a folder whose records came from another experiment.
#include <graspbench/experiment.hpp>
#include <graspbench/plugin.hpp>

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#ifndef GRASPBENCH_VERSION
#define GRASPBENCH_VERSION "unknown"
#endif

namespace graspbench {

namespace fs = std::filesystem;

namespace {

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : text) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return h;
}

std::string hex(std::uint64_t h) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

/// A file's contents, hashed; "missing" when it cannot be read.
std::string file_hash(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "missing";
  std::ostringstream text;
  text << in.rdbuf();
  return hex(fnv1a(text.str()));
}

/// An object file and the mesh it names (objects/<name>/object.yaml: `mesh:` beside it).
std::string object_hash(const fs::path& file) {
  std::string h = file_hash(file);
  if (file.extension() == ".yaml") {
    try {
      const YAML::Node node = YAML::LoadFile(file.string());
      if (node["mesh"]) h += "+" + file_hash(file.parent_path() / node["mesh"].as<std::string>());
    } catch (const std::exception&) {
      // an unreadable object file already failed when the scene was loaded
    }
  }
  return h;
}

std::string stage_text(const StageConfig& stage) {
  std::string text = stage.plugin;
  for (const auto& [name, value] : stage.params.values()) text += " " + name + "=" + to_string(value);
  if (stage.role == "checker") text += " top_n=" + std::to_string(stage.top_n);
  return text;
}

}  // namespace

std::string ExperimentFingerprint::hash() const {
  std::string text;
  for (const auto& [key, value] : parts) text += key + "\x1f" + value + "\x1e";
  return hex(fnv1a(text));
}

std::vector<std::string> ExperimentFingerprint::differences(const ExperimentFingerprint& other) const {
  std::vector<std::string> out;
  for (const auto& [key, value] : parts) {
    const auto it = other.parts.find(key);
    if (it == other.parts.end()) {
      out.push_back(key + ": added (" + value + ")");
    } else if (it->second != value) {
      out.push_back(key + ": " + it->second + " -> " + value);
    }
  }
  for (const auto& [key, value] : other.parts) {
    if (!parts.count(key)) out.push_back(key + ": removed (was " + value + ")");
  }
  return out;
}

const char* graspbench_version() { return GRASPBENCH_VERSION; }

ExperimentFingerprint fingerprint(const Experiment& e, std::uint64_t seed) {
  ExperimentFingerprint f;
  f.parts["graspbench_version"] = graspbench_version();
  f.parts["plugin_abi"] = std::to_string(GRASPBENCH_ABI_VERSION);
  f.parts["name"] = e.name;
  f.parts["seed"] = std::to_string(seed);
  auto stage = [&](const std::optional<StageConfig>& s, const std::string& key) {
    if (s) f.parts["pipeline." + key] = stage_text(*s);
  };
  stage(e.sensor, "sensor");
  stage(e.segmenter, "segmenter");
  stage(e.robot, "robot");
  stage(e.planner, "planner");
  for (const auto& g : e.grasp) {
    f.parts["pipeline.grasp." + g.label] = stage_text(g);
    if (g.gripper_file) f.parts["gripper." + g.label] = g.gripper_file->filename().string() + " " + file_hash(*g.gripper_file);
  }
  for (const auto& c : e.checkers) f.parts["pipeline.checker." + c.label] = stage_text(c);
  for (const auto& s : e.scenes) {
    std::string text = s.file.filename().string() + " " + file_hash(s.file);
    if (s.object_file) text += " object " + s.object_file->filename().string() + " " + object_hash(*s.object_file);
    f.parts["scene." + s.label] = text;
  }
  if (e.robot) {
    char text[96];
    std::snprintf(text, sizeof text, "pregrasp_offset_m=%.17g plan_time_limit_s=%.17g", e.pregrasp_offset_m,
                  e.plan_time_limit_s);
    f.parts["execution"] = text;
  }
  return f;
}

}  // namespace graspbench
