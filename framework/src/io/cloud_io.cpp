// Cloud files through graspbench's own codecs (cloud_format.hpp), not PCL's I/O: a reader that
// checks every count against the bytes present cannot be driven out of bounds by a header, and
// the host no longer loads VTK (which PCL's I/O library pulls in) at start-up.
#include <graspbench/cloud_io.hpp>
#include <graspbench/error.hpp>
#include <graspbench/safe_io.hpp>

#include "io/cloud_format.hpp"

#include <algorithm>
#include <cctype>

namespace graspbench {

namespace fs = std::filesystem;

namespace {
std::string lower_extension(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

void require_cloud_extension(const fs::path& file, const std::string& ext) {
  if (ext != ".pcd" && ext != ".ply") {
    throw Error(file.string() + ": unknown cloud format '" + ext + "' (expected .pcd or .ply)");
  }
}
}  // namespace

PointCloud read_cloud(const fs::path& file) {
  const std::string ext = lower_extension(file);
  require_cloud_extension(file, ext);
  const std::string bytes = read_input_file(file, "cloud file", detail::kMaxCloudFileBytes);
  if (bytes.empty()) throw Error(file.string() + ": cloud file is empty");
  return ext == ".pcd" ? detail::decode_pcd(file, bytes) : detail::decode_ply(file, bytes);
}

void write_cloud(const fs::path& file, const PointCloud& cloud) {
  const std::string ext = lower_extension(file);
  require_cloud_extension(file, ext);
  if (cloud.organized() && static_cast<std::size_t>(cloud.width) * cloud.height != cloud.size()) {
    throw Error("write_cloud: width x height != number of points");
  }
  if (!cloud.normals.empty() && !cloud.has_normals()) {
    throw Error("write_cloud: " + std::to_string(cloud.normals.size()) + " normals for " + std::to_string(cloud.size()) +
                " points");
  }
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  write_file_atomic(file, ext == ".pcd" ? detail::encode_pcd(cloud) : detail::encode_ply(cloud));
}

PointCloud transform_cloud(const PointCloud& cloud, const Eigen::Isometry3d& T_to_from, const std::string& to_frame) {
  PointCloud out = cloud;
  out.frame = to_frame;
  const Eigen::Isometry3f T = T_to_from.cast<float>();
  for (auto& p : out.points) p = T * p;
  for (auto& n : out.normals) n = T.linear() * n;
  return out;
}

}  // namespace graspbench
