// graspbench draw: a PNG of the object cloud as the camera sees it with the top grasps of a
// grasps.json drawn over it, to judge grasps by eye (drawing: framework/src/report/grasp_picture.cpp).
#include "command.hpp"

#include <graspbench/cloud_io.hpp>
#include <graspbench/config.hpp>
#include <graspbench/error.hpp>
#include <graspbench/grasp_io.hpp>
#include <graspbench/grasp_picture.hpp>
#include <graspbench/gripper.hpp>
#include <graspbench/scene.hpp>

#include <iostream>
#include <optional>

namespace graspbench::cli {
namespace {

const char* const kDrawUsage =
    "usage: graspbench draw --grasps grasps.json --out PICTURE.png [--cloud CLOUD.pcd|.ply] [--top N]\n"
    "                       [--intrinsics CAMERA.yaml] [--gripper FILE] [--width PX] [--height PX]\n\n"
    "Draws the cloud as the camera sees it (pinhole projection, coloured by depth, zoomed onto the\n"
    "object) with the best N grasps over it: centre dot, approach axis z_G as an arrow, closing axis\n"
    "y_G with both finger positions at +-opening/2 and, for an under-actuated gripper, the C-shape\n"
    "(circles r1, r2 in the y_G-z_G plane). The best grasp is red and drawn thickest; the legend\n"
    "lists rank, score and opening.\n\n"
    "  --grasps FILE      grasps.json written by `graspbench grasp --out` (docs/grasps_json.md)\n"
    "  --cloud FILE       the cloud the grasps were computed on, in the same frame as the grasps\n"
    "                     (the file given to `graspbench grasp`); default: the file's cloud_file\n"
    "  --out FILE         the PNG to write\n"
    "  --top N            grasps drawn, best first (default 3; 0 = the cloud only)\n"
    "  --intrinsics FILE  camera intrinsics YAML (default configs/cameras/xtion_pro_live.yaml,\n"
    "                     built-in Xtion 640x480, f = 570.3 px, when that file is not found)\n"
    "  --gripper FILE     gripper file for the C-shape (default: the file's gripper_file)\n"
    "  --width PX         picture width (default 800)\n"
    "  --height PX        picture height (default: width x the camera's aspect)\n\n"
    "exit: 0 written, 2 bad usage/config";

/// A path recorded in grasps.json: as written (relative to where `graspbench grasp` ran) when it
/// exists, else relative to the grasps.json's folder or a data root.
std::filesystem::path recorded_path(const std::filesystem::path& path, const std::filesystem::path& grasps_dir) {
  return std::filesystem::exists(path) ? path : resolve_data_path(path, grasps_dir);
}

int draw(const std::vector<std::string>& argv) {
  const Args args(argv, {"--grasps", "--cloud", "--out", "--top", "--intrinsics", "--gripper", "--width", "--height"},
                  {});
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  if (!args.has("--grasps")) throw UsageError("--grasps is required");
  if (!args.has("--out")) throw UsageError("--out is required");
  const std::filesystem::path grasps_file = args.input_path("--grasps");
  const std::filesystem::path grasps_dir = std::filesystem::absolute(grasps_file).parent_path();
  const GraspFile file = read_grasp_file(grasps_file);

  GraspPictureOptions options;
  options.top_n = static_cast<std::size_t>(args.non_negative("--top", 3));
  const long long width = args.integer("--width", 800), height = args.integer("--height", 0);
  if (width < 64 || width > 8192) throw UsageError("--width must be in [64, 8192]");
  if (height != 0 && (height < 64 || height > 8192)) throw UsageError("--height must be in [64, 8192]");
  options.width_px = int(width);
  options.height_px = int(height);

  std::filesystem::path cloud_file;
  if (args.has("--cloud")) cloud_file = args.input_path("--cloud");
  else if (!file.cloud_file.empty()) cloud_file = recorded_path(file.cloud_file, grasps_dir);
  else throw UsageError("--cloud is required: " + grasps_file.string() + " does not name its cloud");
  options.title = cloud_file.filename().string() + "  +  " + grasps_file.filename().string() + "  (" +
                  file.synthesizer + ", status " + to_string(file.result.status) + ")";

  CameraIntrinsics intrinsics;  // defaults: Xtion Pro Live 640x480
  if (args.has("--intrinsics")) {
    intrinsics = load_camera_intrinsics(args.value("--intrinsics"));
  } else {
    const auto def = resolve_data_path("configs/cameras/xtion_pro_live.yaml", std::filesystem::current_path());
    if (std::filesystem::exists(def)) intrinsics = load_camera_intrinsics(def);
  }

  // The C-shape outline needs the gripper; a grasps.json whose gripper file moved still draws.
  std::optional<GripperModel> gripper;
  if (args.has("--gripper")) {
    gripper = load_gripper(args.input_path("--gripper"));
  } else if (!file.gripper_file.empty()) {
    try {
      gripper = load_gripper(recorded_path(file.gripper_file, grasps_dir));
    } catch (const std::exception& e) {
      std::cerr << "warning: no C-shape outline: " << e.what() << "\n";
    }
  }

  // grasps.json poses and the cloud share its "world" frame (the camera frame itself unless
  // `graspbench grasp --camera` was used); the picture needs both in the camera frame.
  const Eigen::Isometry3d T_camera_world = file.T_world_camera.inverse();
  const PointCloud cloud_camera = transform_cloud(read_cloud(cloud_file), T_camera_world, "camera");
  std::vector<Grasp> grasps_camera = file.result.grasps;
  for (Grasp& g : grasps_camera) g.T_world_grasp = T_camera_world * g.T_world_grasp;

  const GraspPictureView view = draw_grasp_picture(cloud_camera, grasps_camera, gripper ? &*gripper : nullptr,
                                                   intrinsics, options, args.value("--out"));
  std::cout << "wrote " << args.value("--out") << " (" << view.width_px << "x" << view.height_px << " px, "
            << std::min(options.top_n, grasps_camera.size()) << " of " << grasps_camera.size()
            << " grasps, zoom " << view.scale << "x)\n";
  return kOk;
}

}  // namespace

GRASPBENCH_COMMAND({"draw", "draw a cloud and its grasps (grasps.json) as a PNG to judge by eye", kDrawUsage, draw});

}  // namespace graspbench::cli
