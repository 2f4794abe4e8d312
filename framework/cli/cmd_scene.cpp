// graspbench scene render: one view of a scene file through a sensor plugin (docs/scenes.md).
// The sensor is loaded by name through the registry; the framework names no plugin except as
// the default of --sensor.
#include "command.hpp"

#include <graspbench/cloud_io.hpp>
#include <graspbench/config.hpp>
#include <graspbench/depth_image.hpp>
#include <graspbench/pipeline.hpp>
#include <graspbench/registry.hpp>
#include <graspbench/scene.hpp>
#include <graspbench/segmenter.hpp>
#include <graspbench/sensor.hpp>

#include <iostream>

namespace graspbench::cli {
namespace {

namespace fs = std::filesystem;

const char* const kSceneRenderUsage =
    "usage: graspbench scene render SCENE.yaml --out cloud.pcd [--depth-png depth.png] [--seed S]\n"
    "                               [--trial T] [--object OBJECT.yaml] [--label L] [--camera I]\n"
    "                               [--frame camera|world]\n"
    "                               [--sensor NAME] [--params PARAMS.yaml]\n"
    "                               [--segmenter NAME] [--segmenter-params PARAMS.yaml] [--object-out object.pcd]\n\n"
    "Samples the scene like trial T of an experiment with seed S (poses from\n"
    "make_rng(S, T, \"scene@<label>\"), sensor noise from make_rng(S, T, \"sensor@<label>\"), the\n"
    "label being the experiment's: the scene file's stem, plus /<object> with --object) and writes\n"
    "the organized cloud (PCD, or PLY by extension; NaN where there is no return).\n\n"
    "  --out FILE        the cloud (.pcd or .ply), in the camera's optical frame unless --frame world\n"
    "  --depth-png FILE  a colour depth image (near yellow, far blue, no return black)\n"
    "  --seed S          experiment seed (default 0)\n"
    "  --trial T         trial index (default 0)\n"
    "  --object FILE     replace the scene's target object (an object.yaml or a mesh file)\n"
    "  --label L         the scene label of the experiment entry, when it sets `label:`\n"
    "  --camera I        which of the scene's cameras (default 0)\n"
    "  --frame F         camera (default) or world\n"
    "  --sensor NAME     sensor plugin (default depth_camera)\n"
    "  --params FILE     YAML mapping of the sensor's parameters (default: declared defaults)\n"
    "  --segmenter NAME  also run a segmenter (e.g. table_segmenter) and print the object's points\n"
    "  --segmenter-params FILE  YAML mapping of the segmenter's parameters (enclosed scenes such as\n"
    "                    shelf.yaml want target: central or a crop box; docs/scenes.md)\n"
    "  --object-out FILE write the segmented object cloud (in the --frame frame)\n\n"
    "Exit 0 when the cloud was written, 1 when the sensor or segmenter returned a non-ok status,\n"
    "2 on a usage or configuration error.";

template <class Interface>
Stage<Interface> load(const Registry& registry, const std::string& name, PluginKind kind,
                      const std::string& params_file) {
  const PluginInfo& info = registry.info(name);
  if (info.descriptor.kind != kind) {
    throw UsageError("plugin '" + name + "' is a " + to_string(info.descriptor.kind) + ", not a " + to_string(kind));
  }
  ParamSet params = default_params(info.descriptor.params);
  if (!params_file.empty()) {
    params = read_params(info.descriptor.params, ConfigMap(load_yaml_file(params_file), params_file, "params"));
  }
  return make_stage<Interface>(registry, name, params);
}

int render(const std::vector<std::string>& argv) {
  const Args args(argv,
                  {"--out", "--depth-png", "--seed", "--trial", "--object", "--camera", "--frame", "--sensor",
                   "--params", "--segmenter", "--segmenter-params", "--object-out", "--label"},
                  {});
  if (args.positional().size() != 1) throw UsageError("give exactly one SCENE.yaml");
  if (!args.has("--out")) throw UsageError("--out cloud.pcd is required");
  const long long seed = args.non_negative("--seed", 0);
  const long long trial = args.non_negative("--trial", 0);
  const long long camera = args.non_negative("--camera", 0);
  const std::string frame_name = args.value("--frame", "camera");
  if (frame_name != "camera" && frame_name != "world") throw UsageError("--frame must be camera or world");
  if ((args.has("--object-out") || args.has("--segmenter-params")) && !args.has("--segmenter")) {
    throw UsageError("--object-out and --segmenter-params need --segmenter");
  }
  const fs::path out = args.value("--out");
  const std::string ext = out.extension().string();
  if (ext != ".pcd" && ext != ".ply") throw UsageError("--out must end in .pcd or .ply");

  std::optional<fs::path> object;
  if (args.has("--object")) object = args.input_path("--object");
  const fs::path scene_path = input_path(args.positional()[0]);
  const SceneFile scene_file(scene_path, object);
  // The experiment runner's scene label, so --seed/--trial reproduce a trial's view.
  TrialId id;
  id.seed = static_cast<std::uint64_t>(seed);
  id.trial = static_cast<int>(trial);
  id.scene_label = args.has("--label") ? args.value("--label") : default_scene_label(scene_path, object);
  const std::string& label = id.scene_label;
  {
    Rng scene_rng = stage_rng(id, "scene", "");
    const Scene preview = scene_file.sample(scene_rng);
    if (camera >= static_cast<long long>(preview.cameras.size())) {
      throw UsageError("--camera " + std::to_string(camera) + ": scene '" + preview.name + "' has " +
                       std::to_string(preview.cameras.size()) + " camera(s)");
    }
  }

  const Registry registry;
  const std::string sensor_name = args.value("--sensor", "depth_camera");
  const auto sensor = load<Sensor>(registry, sensor_name, PluginKind::sensor, args.value("--params"));
  Stage<Segmenter> segmenter;
  if (args.has("--segmenter")) {
    segmenter = load<Segmenter>(registry, args.value("--segmenter"), PluginKind::segmenter,
                                args.value("--segmenter-params"));
  }
  TrialRecord record("scene_render", id, "-");
  Perception perception;
  perceive(sensor, segmenter, &scene_file, static_cast<int>(camera), id, record, &perception);
  const SensorFrame& frame = perception.frame;
  if (!perception.scene || frame.status != Status::ok) {
    std::cerr << "graspbench: sensor " << sensor_name << ": " << record.json().value("message", "") << "\n";
    return kTrialsFailed;
  }
  const Scene& scene = *perception.scene;
  const SceneObject& target = scene.objects[scene.target_object];
  const Eigen::Vector3d p = target.T_world_object.translation();
  std::cout << "scene '" << label << "' (seed " << seed << ", trial " << trial << "): target " << target.model.name
            << " at [" << p.x() << ", " << p.y() << ", " << p.z() << "] m, camera '" << scene.cameras[camera].name
            << "' " << (frame.T_world_camera.inverse() * p).norm() << " m away\n";
  std::cout << "  " << frame.cloud_camera.count_finite() << " of " << frame.cloud_camera.size() << " pixels ("
            << frame.cloud_camera.width << "x" << frame.cloud_camera.height << ") have a point";
  for (const auto& [step, s] : frame.diagnostics.step_times_s) std::cout << "; " << step << " " << s * 1e3 << " ms";
  std::cout << "\n";

  const PointCloud cloud =
      frame_name == "world" ? transform_cloud(frame.cloud_camera, frame.T_world_camera, "world") : frame.cloud_camera;
  write_cloud(out, cloud);
  const Eigen::Vector3d eye = frame.T_world_camera.translation();
  std::cout << "  wrote " << out.string() << " (" << frame_name << " frame; camera at world [" << eye.x() << ", "
            << eye.y() << ", " << eye.z() << "] m)\n";
  if (args.has("--depth-png")) {
    const fs::path png = args.value("--depth-png");
    write_depth_png(png, frame.cloud_camera);
    std::cout << "  wrote " << png.string() << "\n";
  }

  if (segmenter) {
    const std::string& seg_name = segmenter.name;
    const Segmentation& seg = perception.segmentation;
    std::cout << "  " << seg_name << ": " << to_string(seg.status);
    if (!seg.message.empty()) std::cout << " (" << seg.message << ")";
    std::cout << ", object cloud " << seg.object_cloud_camera.count_finite() << " points, " << seg.cluster_count
              << " cluster(s)\n";
    if (seg.status != Status::ok) return kTrialsFailed;
    if (args.has("--object-out")) {
      write_cloud(args.value("--object-out"),
                  frame_name == "world" ? transform_cloud(seg.object_cloud_camera, frame.T_world_camera, "world")
                                        : seg.object_cloud_camera);
      std::cout << "  wrote " << args.value("--object-out") << "\n";
    }
  }
  return kOk;
}

}  // namespace

GRASPBENCH_COMMAND({"scene render", "render a scene file through a sensor into a cloud (and a depth PNG)",
                    kSceneRenderUsage, render});

}  // namespace graspbench::cli
