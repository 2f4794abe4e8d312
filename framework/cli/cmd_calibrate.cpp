// graspbench calibrate: runs a grasp checker on a suite of grasps whose outcome follows from
// physics and geometry (configs/calibration/, docs/physics_check.md "Calibration"), and reports
// how often the checker agrees. The checker is a plugin name taken from the suite file (or
// --checker); this command knows no particular checker.
#include "command.hpp"

#include <graspbench/config.hpp>
#include <graspbench/grasp_checker.hpp>
#include <graspbench/gripper.hpp>
#include <graspbench/mesh.hpp>
#include <graspbench/registry.hpp>
#include <graspbench/rng.hpp>
#include <graspbench/safe_io.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <set>

namespace graspbench::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* const kCalibrateUsage =
    "usage: graspbench calibrate [--suite FILE] [--checker NAME] [--params FILE] [--gripper FILE...]\n"
    "                            [--every N] [--no-noise] [--out results.json] [--quiet]\n\n"
    "Runs a grasp checker on the calibration suite: per shipped gripper, clear holds, clear\n"
    "failures and borderline grasps, each with its expected outcome and quasi-static argument.\n"
    "Prints the agreement per gripper and per class, every disagreeing case, and the success of\n"
    "the clear holds under the suite's pose noise (docs/physics_check.md, \"Calibration\").\n\n"
    "  --suite FILE     suite file (default configs/calibration/suite.yaml from the data roots)\n"
    "  --checker NAME   grasp_checker plugin (default: the suite's `checker`)\n"
    "  --params FILE    YAML mapping of the checker's parameters (default: the suite's `params`)\n"
    "  --gripper FILE   only the case sets of this gripper file (repeatable; matched by path or name)\n"
    "  --every N        only every N-th case of each set (a quick subset; thresholds still apply)\n"
    "  --case TEXT      only the cases whose id contains TEXT\n"
    "  --no-noise       skip the pose-noise trials of the clear holds\n"
    "  --out FILE       write every case's verdict and the tallies as JSON\n"
    "  --quiet          print only the tables and the disagreements\n\n"
    "Exit 0 when every gripper meets the suite's thresholds, 1 when one does not (or a check\n"
    "could not run), 2 on a usage or configuration error.";

/// The suite file: checker, thresholds, pose noise, table and case sets.
struct Suite {
  std::string checker;
  YAML::Node params;  // may be undefined
  fs::path file;
  std::uint64_t seed = 0;
  double min_agreement = 0.95;
  double min_failure_agreement = 1.0;
  double min_noisy_hold_success = 0.9;
  double position_sigma_m = 0.005;
  double angle_sigma_rad = 0.05;
  int noisy_trials_per_hold = 1;
  Table table;
  std::vector<fs::path> case_files;
};

Suite read_suite(const fs::path& file) {
  const ConfigMap m(load_yaml_file(file), file);
  Suite s;
  s.file = file;
  s.checker = m.get_string("checker");
  s.params = m.optional_node("params");
  s.seed = static_cast<std::uint64_t>(m.get_int("seed", 0, 0, std::nullopt));
  const ConfigMap t = m.get_map("thresholds");
  s.min_agreement = t.get_real("agreement", 0.0, 1.0);
  s.min_failure_agreement = t.get_real("clear_failure_agreement", 0.0, 1.0);
  s.min_noisy_hold_success = t.get_real("noisy_hold_success", 0.0, 1.0);
  t.finish();
  const ConfigMap n = m.get_map("pose_noise");
  s.position_sigma_m = n.get_real("position_sigma_m", 0.0, 0.1);
  s.angle_sigma_rad = n.get_real("angle_sigma_rad", 0.0, 1.0);
  s.noisy_trials_per_hold = static_cast<int>(n.get_int("trials_per_hold", 0, 100));
  n.finish();
  const ConfigMap tb = m.get_map("table");
  s.table.T_world_top = tb.get_pose("pose", Eigen::Isometry3d::Identity());
  const auto size = tb.get_reals("size_m", 2);
  s.table.size_m = Eigen::Vector2d(size[0], size[1]);
  s.table.thickness_m = tb.get_real("thickness_m", 1e-3, 1.0);
  s.table.friction = tb.get_real("friction", 0.0, 5.0);
  tb.finish();
  const YAML::Node files = m.get_sequence("case_files");
  for (std::size_t i = 0; i < files.size(); ++i) {
    s.case_files.push_back(resolve_data_path(files[i].as<std::string>(), file.parent_path()));
  }
  m.finish();
  return s;
}

enum class CaseClass { hold, fail, borderline };
const char* to_string(CaseClass c) { return c == CaseClass::hold ? "hold" : c == CaseClass::fail ? "fail" : "borderline"; }

struct Case {
  std::string id;
  std::string object;
  Eigen::Isometry3d T_world_object = Eigen::Isometry3d::Identity();
  Grasp grasp;
  CaseClass cls = CaseClass::hold;
  std::set<std::string> expect;
  std::string why;
};

struct CaseSet {
  fs::path file;
  fs::path gripper_file;
  GripperModel gripper;
  std::map<std::string, ObjectModel> objects;
  std::vector<Case> cases;
};

/// A grasp frame from its centre, approach (+z_G) and closing (+y_G) directions (world frame).
Grasp grasp_from(const ConfigMap& g) {
  const Eigen::Vector3d centre = g.get_vector3("centre_m");
  const Eigen::Vector3d approach = g.get_vector3("approach");
  const Eigen::Vector3d closing = g.get_vector3("closing");
  if (!(approach.norm() > 0) || !(closing.norm() > 0) ||
      std::abs(approach.normalized().dot(closing.normalized())) > 1e-6) {
    throw g.error_here("approach and closing must be non-zero and perpendicular");
  }
  Grasp out;
  Eigen::Matrix3d R;
  R.col(2) = approach.normalized();
  R.col(1) = closing.normalized();
  R.col(0) = R.col(1).cross(R.col(2));
  out.T_world_grasp.linear() = R;
  out.T_world_grasp.translation() = centre;
  out.opening_width_m = g.get_real("opening_m", 0.0, 0.0, 2.0);
  out.score = 1.0;
  out.synthesizer = "calibration";
  g.finish();
  return out;
}

CaseClass class_from(const ConfigMap& c) {
  const std::string v = c.get_string("class");
  if (v == "hold") return CaseClass::hold;
  if (v == "fail") return CaseClass::fail;
  if (v == "borderline") return CaseClass::borderline;
  throw c.error("class", "must be hold, fail or borderline");
}

CaseSet read_case_set(const fs::path& file) {
  const ConfigMap m(load_yaml_file(file), file);
  CaseSet set;
  set.file = file;
  set.gripper_file = m.get_path("gripper");
  set.gripper = load_gripper(set.gripper_file);
  const ConfigMap objects = m.get_map("objects");
  for (const auto& kv : objects.yaml()) {
    const std::string name = kv.first.as<std::string>();
    set.objects.emplace(name, load_object(objects.get_path(name)));
  }
  objects.finish();
  const YAML::Node cases = m.get_sequence("cases");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const ConfigMap c(cases[i], file, "cases[" + std::to_string(i) + "]");
    Case k;
    k.id = c.get_string("id");
    if (!ids.insert(k.id).second) throw c.error("id", "is used twice in this file");
    k.object = c.get_string("object");
    if (!set.objects.count(k.object)) throw c.error("object", "is not listed under `objects`");
    k.T_world_object = c.get_pose("object_pose");
    k.grasp = grasp_from(c.get_map("grasp"));
    k.grasp.gripper = set.gripper.name;
    k.cls = class_from(c);
    const YAML::Node expect = c.get_sequence("expect");
    for (std::size_t e = 0; e < expect.size(); ++e) k.expect.insert(expect[e].as<std::string>());
    if (k.expect.empty()) throw c.error("expect", "must list at least one outcome");
    k.why = c.get_string("why");
    c.finish();
    set.cases.push_back(std::move(k));
  }
  m.finish();
  return set;
}

/// Wilson score interval (95 %) of k successes in n trials.
std::pair<double, double> wilson95(int k, int n) {
  if (n == 0) return {0.0, 1.0};
  const double z = 1.959964, p = static_cast<double>(k) / n, z2n = z * z / n;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2n / (4.0 * n)) / (1 + z2n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

/// The grasp perturbed by N(0, sigma_p^2) per axis and a rotation of N(0, sigma_a^2) about each
/// grasp axis, drawn from `rng`.
Grasp perturbed(const Grasp& g, double sigma_p, double sigma_a, Rng& rng) {
  Eigen::Vector3d dp, da;
  for (int i = 0; i < 3; ++i) dp[i] = normal(rng, 0.0, sigma_p);
  for (int i = 0; i < 3; ++i) da[i] = normal(rng, 0.0, sigma_a);
  Grasp out = g;
  out.T_world_grasp.translation() += dp;
  if (da.norm() > 0) out.T_world_grasp.linear() = g.T_world_grasp.linear() * Eigen::AngleAxisd(da.norm(), da.normalized()).toRotationMatrix();
  return out;
}

struct Tally {
  int holds = 0, holds_agreed = 0, fails = 0, fails_agreed = 0, borderline = 0;
  int noisy = 0, noisy_success = 0, not_run = 0;
  std::map<std::string, int> borderline_outcomes;
  double agreement() const { return holds + fails > 0 ? double(holds_agreed + fails_agreed) / (holds + fails) : 0.0; }
};

bool gripper_selected(const CaseSet& set, const std::vector<std::string>& wanted) {
  if (wanted.empty()) return true;
  std::error_code ec;
  for (const auto& w : wanted) {
    if (w == set.gripper.name) return true;
    if (fs::exists(w) && fs::equivalent(w, set.gripper_file, ec)) return true;
  }
  return false;
}

std::string fmt(const char* format, double a, double b = 0, double c = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

int calibrate(const std::vector<std::string>& argv) {
  const Args args(argv, {"--suite", "--checker", "--params", "--gripper", "--every", "--case", "--out"}, {"--no-noise", "--quiet"});
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  const fs::path suite_path = args.has("--suite") ? args.input_path("--suite")
                                                  : resolve_data_path("configs/calibration/suite.yaml", fs::current_path());
  const Suite suite = read_suite(suite_path);
  const long long every = args.integer("--every", 1);
  if (every < 1) throw UsageError("--every must be >= 1");
  const bool noise = !args.has("--no-noise");
  const bool quiet = args.has("--quiet");
  const std::string checker_name = args.value("--checker", suite.checker);

  const Registry registry;
  const PluginInfo& info = registry.info(checker_name);
  if (info.descriptor.kind != PluginKind::grasp_checker) {
    throw UsageError("plugin '" + checker_name + "' is a " + graspbench::to_string(info.descriptor.kind) + ", not a grasp_checker");
  }
  ParamSet params = default_params(info.descriptor.params);
  if (args.has("--params")) {
    const fs::path pf = args.input_path("--params");
    params = read_params(info.descriptor.params, ConfigMap(load_yaml_file(pf), pf, "params"));
  } else if (suite.params && suite.params.IsMap() && suite.params.size() > 0) {
    params = read_params(info.descriptor.params, ConfigMap(suite.params, suite.file, "params"));
  }
  const auto checker = registry.create<GraspChecker>(checker_name, params);

  std::vector<CaseSet> sets;
  for (const auto& f : suite.case_files) {
    CaseSet set = read_case_set(f);
    if (gripper_selected(set, args.values("--gripper"))) sets.push_back(std::move(set));
  }
  if (sets.empty()) throw UsageError("no case set of the suite uses the gripper(s) given with --gripper");

  std::cout << "calibrating " << checker_name << " on " << suite_path.string() << (every > 1 ? " (every " + std::to_string(every) + "th case)" : "")
            << "\n";
  json out_sets = json::array();
  bool pass = true;
  std::vector<std::string> table;
  for (const auto& set : sets) {
    Tally t;
    json out_cases = json::array();
    if (!quiet) std::cout << "\n" << set.gripper.name << " (" << set.file.filename().string() << ")\n";
    for (std::size_t i = 0; i < set.cases.size(); i += static_cast<std::size_t>(every)) {
      const Case& k = set.cases[i];
      if (args.has("--case") && k.id.find(args.value("--case")) == std::string::npos) continue;
      Scene scene;
      scene.name = "calibration";
      scene.table = suite.table;
      SceneObject so;
      so.model = set.objects.at(k.object);
      so.T_world_object = k.T_world_object;
      scene.objects.push_back(std::move(so));
      CheckRequest request;
      request.scene = &scene;
      request.object_index = 0;
      request.gripper = &set.gripper;
      request.grasp = &k.grasp;
      Rng rng = make_rng(suite.seed, 0, "calibrate#" + set.gripper.name + "#" + k.id);
      const CheckResult r = checker->check(request, rng);
      const bool ran = r.status == Status::ok;
      const bool agreed = ran && k.expect.count(to_string(r.outcome)) > 0;
      t.not_run += ran ? 0 : 1;
      if (k.cls == CaseClass::hold) {
        ++t.holds;
        t.holds_agreed += agreed;
      } else if (k.cls == CaseClass::fail) {
        ++t.fails;
        t.fails_agreed += agreed;
      } else {
        ++t.borderline;
        ++t.borderline_outcomes[ran ? std::string(to_string(r.outcome)) : std::string("status ") + graspbench::to_string(r.status)];
      }
      const std::string got = ran ? std::string(to_string(r.outcome)) : std::string("status ") + graspbench::to_string(r.status) + ": " + r.message;
      json jc = {{"id", k.id}, {"class", to_string(k.cls)}, {"expect", k.expect}, {"outcome", got},
                 {"agreed", agreed}, {"slip_m", r.slip_m}, {"contact_count", r.contact_count}, {"why", k.why},
                 {"diagnostics", r.diagnostics.values}};
      const bool show = !quiet || (k.cls != CaseClass::borderline && !agreed);
      if (show) {
        std::cout << "  " << (k.cls == CaseClass::borderline ? "  " : agreed ? "ok" : "XX") << " " << k.id << " ["
                  << to_string(k.cls) << "] -> " << got << (ran ? fmt(" (slip %.1f mm)", 1e3 * r.slip_m) : "") << "\n";
        if (quiet || (k.cls != CaseClass::borderline && !agreed)) std::cout << "       expected: " << k.why << "\n";
      }
      if (noise && k.cls == CaseClass::hold) {
        json noisy = json::array();
        for (int trial = 0; trial < suite.noisy_trials_per_hold; ++trial) {
          Rng noise_rng = make_rng(suite.seed, static_cast<std::uint64_t>(trial + 1), "calibrate-noise#" + set.gripper.name + "#" + k.id);
          const Grasp g = perturbed(k.grasp, suite.position_sigma_m, suite.angle_sigma_rad, noise_rng);
          CheckRequest nr = request;
          nr.grasp = &g;
          Rng check_rng = make_rng(suite.seed, static_cast<std::uint64_t>(trial + 1), "calibrate#" + set.gripper.name + "#" + k.id);
          const CheckResult n = checker->check(nr, check_rng);
          ++t.noisy;
          t.noisy_success += n.success() ? 1 : 0;
          noisy.push_back(n.status == Status::ok ? std::string(to_string(n.outcome)) : std::string("status ") + graspbench::to_string(n.status));
        }
        jc["noisy_outcomes"] = noisy;
      }
      out_cases.push_back(std::move(jc));
    }
    const bool ok = t.not_run == 0 && t.agreement() >= suite.min_agreement &&
                    (t.fails == 0 || double(t.fails_agreed) / t.fails >= suite.min_failure_agreement) &&
                    (!noise || t.noisy == 0 || double(t.noisy_success) / t.noisy >= suite.min_noisy_hold_success);
    pass = pass && ok;
    const auto [lo, hi] = wilson95(t.noisy_success, t.noisy);
    std::string line = set.gripper.name;
    line.resize(std::max<std::size_t>(line.size(), 18), ' ');
    line += fmt(" | %5.1f %% (%.0f", 100.0 * t.agreement(), t.holds_agreed + t.fails_agreed) +
            fmt("/%.0f)", t.holds + t.fails) + fmt(" | %.0f/%.0f", t.holds_agreed, t.holds) + fmt(" | %.0f/%.0f", t.fails_agreed, t.fails);
    line += noise && t.noisy > 0 ? fmt(" | %5.1f %% [%.1f, %.1f]", 100.0 * t.noisy_success / t.noisy, 100 * lo, 100 * hi) + fmt(" n=%.0f", t.noisy)
                                 : std::string(" | -");
    line += " | " + std::to_string(t.borderline) + ":";
    for (const auto& [o, c] : t.borderline_outcomes) line += " " + o + " " + std::to_string(c);
    line += ok ? " | pass" : " | FAIL";
    table.push_back(line);
    out_sets.push_back({{"gripper", set.gripper.name}, {"case_file", set.file.string()}, {"gripper_file", set.gripper_file.string()},
                        {"agreement", t.agreement()}, {"holds", t.holds}, {"holds_agreed", t.holds_agreed},
                        {"fails", t.fails}, {"fails_agreed", t.fails_agreed}, {"borderline", t.borderline},
                        {"noisy_trials", t.noisy}, {"noisy_success", t.noisy_success}, {"pass", ok}, {"cases", out_cases}});
  }
  std::cout << "\ngripper            | agreement (clear cases) | holds | failures | holds under pose noise "
            << fmt("(sigma %.0f mm, %.2f rad), Wilson 95 %%", 1e3 * suite.position_sigma_m, suite.angle_sigma_rad)
            << " | borderline | verdict\n";
  for (const auto& l : table) std::cout << l << "\n";
  std::cout << fmt("thresholds: agreement >= %.0f %%, clear failures >= %.0f %%, noisy holds >= %.0f %% success\n",
                   100 * suite.min_agreement, 100 * suite.min_failure_agreement, 100 * suite.min_noisy_hold_success);
  if (args.has("--out")) {
    const fs::path out = args.value("--out");
    write_file_atomic(out, json{{"format", "graspbench.calibration"}, {"version", 1}, {"suite", suite_path.string()},
                                {"checker", checker_name}, {"every", every}, {"noise", noise}, {"sets", out_sets}}
                                   .dump(2) + "\n");
    std::cout << "wrote " << out.string() << "\n";
  }
  return pass ? kOk : kTrialsFailed;
}

}  // namespace

GRASPBENCH_COMMAND({"calibrate", "agreement of a grasp checker with a physics-derived calibration suite", kCalibrateUsage,
                    calibrate});

}  // namespace graspbench::cli
