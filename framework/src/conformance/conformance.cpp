#include <graspbench/config.hpp>
#include <graspbench/conformance.hpp>
#include <graspbench/pipeline.hpp>
#include <graspbench/grasp_checker.hpp>
#include <graspbench/grasp_synthesizer.hpp>
#include <graspbench/motion_planner.hpp>
#include <graspbench/primitives.hpp>
#include <graspbench/rng.hpp>
#include <graspbench/synthetic.hpp>
#include <graspbench/worker.hpp>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

namespace graspbench {

namespace fs = std::filesystem;

int ConformanceReport::failed() const {
  int n = 0;
  for (const auto& c : checks) n += c.passed ? 0 : 1;
  return n;
}

namespace {

/// Thrown inside a check to fail it with a reason.
struct CheckFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};
void expect(bool condition, const std::string& why) {
  if (!condition) throw CheckFailure(why);
}

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// ---- Synthetic inputs ---------------------------------------------------------------------------

/// 160x120 organized frame looking down at a table 0.8 m away with a 6 cm box on it.
SensorFrame synthetic_table_frame() {
  TableFrameSpec spec;
  spec.intrinsics.width_px = 160;
  spec.intrinsics.height_px = 120;
  spec.intrinsics.fx_px = spec.intrinsics.fy_px = 142.6;
  spec.intrinsics.cx_px = 79.5;
  spec.intrinsics.cy_px = 59.5;
  return make_table_frame(spec);
}

/// Single-view samples of a 6 x 10 x 6 cm box 0.6 m in front of the camera: front face and top.
PointCloud synthetic_object_cloud() {
  PointCloud cloud;
  for (float x = -0.03f; x <= 0.03f; x += 0.003f)
    for (float y = -0.05f; y <= 0.05f; y += 0.003f) cloud.points.emplace_back(x, y, 0.57f);
  for (float x = -0.03f; x <= 0.03f; x += 0.003f)
    for (float z = 0.57f; z <= 0.63f; z += 0.003f) cloud.points.emplace_back(x, -0.05f, z);
  cloud.width = static_cast<std::uint32_t>(cloud.points.size());
  return cloud;
}

GripperModel conformance_gripper(GripperType type) {
  GripperModel g;
  g.name = "conformance";
  g.type = type;
  // Generic dimensions only: plugin-specific sections (a C-shape's radii) are the plugin's own
  // tests' business; a synthesiser that needs one answers invalid_input here, as it must.
  g.width_m = 0.03;
  g.max_opening_m = 0.085;
  g.finger_depth_m = 0.04;
  g.proximal_length_m = 0.05;
  g.distal_length_m = 0.04;
  g.palm_offset_m = 0.045;
  return g;
}

/// A 5 cm box resting on a table at the world origin, and a top-down grasp across it.
Scene conformance_scene() {
  Scene scene;
  scene.name = "conformance";
  scene.table = Table{};
  SceneObject box;
  box.model = make_object("box_5cm", make_box_mesh(Eigen::Vector3d(0.05, 0.05, 0.05)), 0.1, 0.8);
  box.T_world_object.translation() = Eigen::Vector3d(0, 0, 0.025);
  scene.objects.push_back(box);
  return scene;
}

Grasp top_down_grasp() {
  Grasp g;
  g.T_world_grasp.linear().col(0) = Eigen::Vector3d(-1, 0, 0);
  g.T_world_grasp.linear().col(1) = Eigen::Vector3d(0, 1, 0);
  g.T_world_grasp.linear().col(2) = Eigen::Vector3d(0, 0, -1);
  g.T_world_grasp.translation() = Eigen::Vector3d(0, 0, 0.03);
  g.opening_width_m = 0.08;
  return g;
}

/// A point robot in the unit square [-1, 1]^2 with a wall at |x| <= 0.2, y <= 0.5.
class SquareRobot final : public RobotBackend {
 public:
  void set_scene(const Scene&) override {}
  void mount_gripper(const GripperModel&) override {}
  int dof() const override { return 2; }
  std::vector<std::string> joint_names() const override { return {"x", "y"}; }
  std::vector<JointLimit> joint_limits() const override { return {{-1, 1, 1}, {-1, 1, 1}}; }
  JointVector home_configuration() const override { return JointVector::Zero(2); }
  Eigen::Isometry3d forward_kinematics(const JointVector& q) const override {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(q[0], q[1], 0);
    return T;
  }
  std::vector<JointVector> inverse_kinematics(const Eigen::Isometry3d& T, const JointVector&) const override {
    return {Eigen::Vector2d(T.translation().x(), T.translation().y())};
  }
  bool in_collision(const JointVector& q) const override { return std::abs(q[0]) <= 0.2 && q[1] <= 0.5; }
  ExecutionResult execute(const Trajectory& path) override {
    ExecutionResult r;
    if (!path.waypoints.empty()) r.reached = path.waypoints.back();
    return r;
  }
};

bool same_cloud(const PointCloud& a, const PointCloud& b) {
  // memcmp's pointers must not be null even for zero bytes: an empty cloud compares by size alone.
  return a.size() == b.size() && a.width == b.width && a.height == b.height &&
         (a.size() == 0 || std::memcmp(a.points.data(), b.points.data(), a.size() * sizeof(Eigen::Vector3f)) == 0);
}

bool same_grasps(const GraspResult& a, const GraspResult& b) {
  if (a.status != b.status || a.grasps.size() != b.grasps.size()) return false;
  for (std::size_t i = 0; i < a.grasps.size(); ++i) {
    if (!a.grasps[i].T_world_grasp.isApprox(b.grasps[i].T_world_grasp, 0.0) || a.grasps[i].score != b.grasps[i].score)
      return false;
  }
  return true;
}

// ---- The checks -----------------------------------------------------------------------------------

struct Context {
  fs::path library;
  PluginInfo info;
  Registry registry;  // holds the library loaded
  std::shared_ptr<Plugin> make() const {
    Plugin* raw = info.descriptor.create(default_params(info.descriptor.params));
    expect(raw != nullptr, "factory returned null");
    return std::shared_ptr<Plugin>(raw);
  }
  template <class T>
  std::shared_ptr<T> make_as() const {
    auto typed = std::dynamic_pointer_cast<T>(make());
    expect(typed != nullptr, std::string("object does not implement the interface of kind ") +
                                 to_string(info.descriptor.kind));
    return typed;
  }
};

std::string check_undeclared_refused(const Context& c) {
  YAML::Node params;
  params["graspbench_conformance_undeclared"] = 1;
  try {
    read_params(c.info.descriptor.params, ConfigMap(params, "conformance.yaml", "params"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  throw CheckFailure("an undeclared parameter was accepted");
}

std::string check_wrong_type_refused(const Context& c) {
  for (const auto& spec : c.info.descriptor.params) {
    if (spec.type != ParamType::real && spec.type != ParamType::integer) continue;
    YAML::Node params;
    params[spec.name] = "not-a-number";
    try {
      read_params(c.info.descriptor.params, ConfigMap(params, "conformance.yaml", "params"));
    } catch (const ConfigError& e) {
      return e.what();
    }
    throw CheckFailure("'not-a-number' was accepted for numeric parameter " + spec.name);
  }
  return "no numeric parameter to try";
}

std::string check_cycles(const Context& c, int cycles) {
  for (int i = 0; i < cycles; ++i) c.make().reset();
  return std::to_string(cycles) + " create/destroy cycles";
}

std::string check_sensor(const Context& c) {
  auto a = c.make_as<Sensor>(), b = c.make_as<Sensor>();
  SensorRequest request;  // no scene: a sensor that needs one must say so
  Rng ra = make_rng(7, 0, "conformance"), rb = make_rng(7, 0, "conformance");
  const SensorFrame fa = a->capture(request, ra), fb = b->capture(request, rb);
  expect(fa.status == fb.status, "two captures with the same seed gave different statuses");
  expect(fa.status == Status::ok || !fa.message.empty(), "non-ok status without a message");
  expect(same_cloud(fa.cloud_camera, fb.cloud_camera), "two captures with the same seed differ");
  Scene scene = conformance_scene();
  scene.cameras.push_back(CameraView{});
  scene.cameras[0].T_world_camera.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  scene.cameras[0].T_world_camera.translation() = Eigen::Vector3d(0, 0, 0.8);
  request.scene = &scene;
  Rng rc = make_rng(7, 1, "conformance"), rd = make_rng(7, 1, "conformance");
  const SensorFrame fc = a->capture(request, rc), fd = b->capture(request, rd);
  expect(fc.status == fd.status && same_cloud(fc.cloud_camera, fd.cloud_camera),
         "two captures of a scene with the same seed differ");
  return std::string("without scene: ") + to_string(fa.status) + "; with scene: " + to_string(fc.status) + ", " +
         std::to_string(fc.cloud_camera.count_finite()) + " points";
}

std::string check_segmenter(const Context& c) {
  auto a = c.make_as<Segmenter>(), b = c.make_as<Segmenter>();
  Rng rng = make_rng(7, 0, "conformance");
  SensorFrame empty;
  const Segmentation e = a->segment(empty, rng);
  expect(e.status == Status::invalid_input && !e.message.empty(), "an empty cloud must give invalid_input with a message");
  SensorFrame nan = synthetic_table_frame();
  for (auto& p : nan.cloud_camera.points) p.setConstant(kNaN);
  const Segmentation n = a->segment(nan, rng);
  expect(n.status == Status::invalid_input && !n.message.empty(), "an all-NaN cloud must give invalid_input with a message");
  const SensorFrame frame = synthetic_table_frame();
  Rng ra = make_rng(7, 1, "conformance"), rb = make_rng(7, 1, "conformance");
  const Segmentation sa = a->segment(frame, ra), sb = b->segment(frame, rb);
  expect(sa.status == sb.status && same_cloud(sa.object_cloud_camera, sb.object_cloud_camera),
         "two segmentations with the same seed differ");
  return std::string("table frame: ") + to_string(sa.status) + ", " + std::to_string(sa.object_cloud_camera.size()) +
         " object points";
}

std::string check_synthesizer(const Context& c) {
  auto a = c.make_as<GraspSynthesizer>(), b = c.make_as<GraspSynthesizer>();
  std::string detail;
  for (GripperType type : {GripperType::under_actuated, GripperType::parallel_jaw}) {
    const GripperModel gripper = conformance_gripper(type);
    GraspRequest request;
    request.gripper = &gripper;
    Rng rng = make_rng(7, 0, "conformance");
    PointCloud empty;
    request.object_cloud_camera = &empty;
    const GraspResult e = a->synthesize(request, rng);
    expect(e.status == Status::invalid_input && !e.message.empty(), "an empty cloud must give invalid_input with a message");
    PointCloud nan = synthetic_object_cloud();
    for (auto& p : nan.points) p.setConstant(kNaN);
    request.object_cloud_camera = &nan;
    const GraspResult n = a->synthesize(request, rng);
    expect(n.status == Status::invalid_input && !n.message.empty(), "an all-NaN cloud must give invalid_input with a message");
    const PointCloud cloud = synthetic_object_cloud();
    request.object_cloud_camera = &cloud;
    Rng ra = make_rng(7, 1, "conformance"), rb = make_rng(7, 1, "conformance");
    const GraspResult ga = a->synthesize(request, ra), gb = b->synthesize(request, rb);
    // The host's own check of a result comes first: a NaN pose is reported as one, not as two
    // runs that differ (NaN != NaN).
    const std::string problem = grasp_result_problem(ga);
    expect(problem.empty(), "invalid result: " + problem);
    expect(same_grasps(ga, gb), "two runs with the same seed gave different grasps");
    detail += std::string(type == GripperType::parallel_jaw ? "parallel: " : "under-actuated: ") + to_string(ga.status) +
              ", " + std::to_string(ga.grasps.size()) + " grasps; ";
  }
  return detail;
}

std::string check_planner(const Context& c) {
  auto a = c.make_as<MotionPlanner>(), b = c.make_as<MotionPlanner>();
  SquareRobot robot;
  PlanRequest request;
  request.robot = &robot;
  request.start = Eigen::Vector2d(-0.8, 0.0);
  request.goal = Eigen::Vector2d(0.8, 0.0);
  request.time_limit_s = 5.0;
  Rng ra = make_rng(7, 0, "conformance"), rb = make_rng(7, 0, "conformance");
  const PlanResult pa = a->plan(request, ra), pb = b->plan(request, rb);
  expect(pa.status == PlanStatus::exact, std::string("around-the-wall query: status ") + to_string(pa.status) + " " + pa.message);
  expect(!pa.path.waypoints.empty() && (pa.path.waypoints.front() - request.start).norm() < 1e-6 &&
             (pa.path.waypoints.back() - request.goal).norm() < 1e-6,
         "the path must start at the start and end at the goal");
  for (const auto& q : pa.path.waypoints) expect(!robot.in_collision(q), "a waypoint is in collision");
  expect(std::abs(pa.path_length_rad - pa.path.length()) < 1e-6, "path_length_rad differs from the path's length");
  expect(pb.status == pa.status && pb.path.waypoints.size() == pa.path.waypoints.size() &&
             pb.path_length_rad == pa.path_length_rad,
         "two plans with the same seed differ");
  PlanRequest invalid = request;
  invalid.start = Eigen::Vector2d(0.0, 0.0);
  Rng rc = make_rng(7, 1, "conformance");
  const PlanResult pc = a->plan(invalid, rc);
  expect(pc.status == PlanStatus::invalid_start, std::string("a start in collision must give invalid_start, got ") + to_string(pc.status));
  return "exact, length " + std::to_string(pa.path_length_rad);
}

std::string check_robot(const Context& c) {
  auto robot = c.make_as<RobotBackend>();
  robot->set_scene(Scene{});
  const int n = robot->dof();
  expect(n > 0, "dof() must be positive");
  expect(static_cast<int>(robot->joint_limits().size()) == n && static_cast<int>(robot->joint_names().size()) == n,
         "joint_limits() and joint_names() must have dof() entries");
  const JointVector home = robot->home_configuration();
  expect(home.size() == n, "home_configuration() must have dof() entries");
  const Eigen::Isometry3d T = robot->forward_kinematics(home);
  expect(T.matrix().allFinite(), "forward_kinematics(home) is not finite");
  const auto solutions = robot->inverse_kinematics(T, home);
  expect(!solutions.empty(), "inverse_kinematics(forward_kinematics(home)) found no solution");
  expect((solutions.front() - home).norm() < 1e-3, "the first IK solution is not the one closest to the seed");
  for (const auto& q : solutions) {
    expect(robot->forward_kinematics(q).isApprox(T, 1e-4), "an IK solution does not reach the pose");
  }
  (void)robot->in_collision(home);
  return std::to_string(solutions.size()) + " IK solutions at home";
}

std::string check_checker(const Context& c) {
  auto a = c.make_as<GraspChecker>(), b = c.make_as<GraspChecker>();
  Rng rng = make_rng(7, 0, "conformance");
  CheckRequest request;
  const CheckResult none = a->check(request, rng);
  expect(none.status == Status::invalid_input && !none.message.empty(), "a request without scene must give invalid_input with a message");
  const Scene scene = conformance_scene();
  const Grasp grasp = top_down_grasp();
  const GripperModel gripper = conformance_gripper(GripperType::parallel_jaw);
  request.scene = &scene;
  request.grasp = &grasp;
  request.gripper = &gripper;
  Rng ra = make_rng(7, 1, "conformance"), rb = make_rng(7, 1, "conformance");
  const CheckResult ca = a->check(request, ra), cb = b->check(request, rb);
  expect(ca.status == cb.status && ca.outcome == cb.outcome && ca.slip_m == cb.slip_m,
         "two checks with the same seed differ");
  return std::string("top-down box grasp: ") + to_string(ca.outcome);
}

using CheckFn = std::function<std::string(const Context&)>;

ConformanceCheck run_check(const std::string& name, const Context& context, const CheckFn& fn) {
  ConformanceCheck check{name, false, ""};
  const WorkerOutcome outcome = run_in_worker(
      [&](WorkerChannel& channel) {
        try {
          channel.send("PASS " + fn(context));
        } catch (const CheckFailure& e) {
          channel.send(std::string("FAIL ") + e.what());
        } catch (const std::exception& e) {
          channel.send(std::string("FAIL exception: ") + e.what());
        }
      },
      300.0);
  if (outcome.kind == WorkerOutcome::Kind::crashed) {
    check.detail = "crashed with " + signal_name(outcome.signal);
  } else if (outcome.kind == WorkerOutcome::Kind::timed_out) {
    check.detail = "did not finish within 300 s";
  } else if (outcome.messages.empty()) {
    check.detail = "reported nothing";
  } else {
    const std::string& last = outcome.messages.back();
    check.passed = last.rfind("PASS ", 0) == 0;
    check.detail = last.substr(last.find(' ') + 1);
  }
  return check;
}

/// Loads the library once in a worker: a library that kills the process while loading (a
/// static constructor that crashes, a fault the ELF checks miss) fails this check instead of
/// ending the suite. Empty when it loaded.
std::string probe_load_in_worker(const fs::path& library) {
  const WorkerOutcome outcome = run_in_worker(
      [&](WorkerChannel& channel) {
        Registry(std::vector<fs::path>{}).load(library);
        channel.send("loaded");
      },
      120.0);
  if (outcome.kind == WorkerOutcome::Kind::crashed) return "loading it crashed with " + signal_name(outcome.signal);
  if (outcome.kind == WorkerOutcome::Kind::timed_out) return "loading it did not finish within 120 s";
  if (!outcome.messages.empty() && outcome.messages.back() == "loaded") return "";
  const std::string last = outcome.messages.empty() ? "" : outcome.messages.back();
  return last.rfind("worker-exception: ", 0) == 0 ? last.substr(18) : "loading it failed: " + last;
}

}  // namespace

ConformanceReport run_conformance(const fs::path& library, int create_cycles) {
  ConformanceReport report;
  report.library = library;
  Context context{library, {}, Registry(std::vector<fs::path>{})};
  const std::string load_problem = probe_load_in_worker(library);
  if (!load_problem.empty()) {
    report.checks.push_back({"loads, ABI matches, descriptor valid", false, load_problem});
    return report;
  }
  try {
    context.info = context.registry.load(library);
  } catch (const Error& e) {
    report.checks.push_back({"loads, ABI matches, descriptor valid", false, e.what()});
    return report;
  }
  report.plugin = context.info.descriptor.name;
  report.checks.push_back({"loads, ABI matches, descriptor valid", true,
                           std::string(to_string(context.info.descriptor.kind)) + " '" + report.plugin + "'"});
  report.checks.push_back(run_check("declared defaults create the plugin", context, [](const Context& c) {
    c.make();
    return std::string("ok");
  }));
  report.checks.push_back(run_check("undeclared parameter refused", context, check_undeclared_refused));
  report.checks.push_back(run_check("wrong parameter type refused", context, check_wrong_type_refused));
  report.checks.push_back(run_check("create/destroy cycles", context,
                                    [create_cycles](const Context& c) { return check_cycles(c, create_cycles); }));
  const std::pair<PluginKind, CheckFn> contracts[] = {
      {PluginKind::sensor, check_sensor},           {PluginKind::segmenter, check_segmenter},
      {PluginKind::grasp_synthesizer, check_synthesizer}, {PluginKind::motion_planner, check_planner},
      {PluginKind::robot_backend, check_robot},     {PluginKind::grasp_checker, check_checker},
  };
  for (const auto& [kind, fn] : contracts) {
    if (kind == context.info.descriptor.kind) {
      report.checks.push_back(run_check(std::string(to_string(kind)) + " contract (bad input, same seed same output)", context, fn));
    }
  }
  return report;
}

}  // namespace graspbench
