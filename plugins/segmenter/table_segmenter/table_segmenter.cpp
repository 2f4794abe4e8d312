#include "table_segmenter.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <graspbench/rng.hpp>
#include <numeric>

namespace graspbench::table_segmenter {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// Open-addressing hash map from a packed 64-bit key to a dense index. The frame's voxel grid
/// has ~10^5 keys; std::unordered_map's node allocations would dominate the segmenter's time.
/// It grows (doubling, at half load), so it stays small and cache-friendly for dense frames and
/// still never fills when every point is a voxel of its own.
class FlatIndex {
 public:
  void reset(std::size_t expected) {
    std::size_t capacity = 1024;
    while (capacity < 2 * expected) capacity <<= 1;
    keys_.assign(capacity, kEmpty);
    values_.resize(capacity);
    mask_ = capacity - 1;
    size_ = 0;
  }
  /// Index of `key`, inserting `next` when absent; `inserted` tells which.
  int find_or_insert(std::uint64_t key, int next, bool* inserted) {
    if (2 * (size_ + 1) > keys_.size()) grow();
    std::size_t slot = hash(key) & mask_;
    while (keys_[slot] != kEmpty) {
      if (keys_[slot] == key) {
        *inserted = false;
        return values_[slot];
      }
      slot = (slot + 1) & mask_;
    }
    keys_[slot] = key;
    values_[slot] = next;
    ++size_;
    *inserted = true;
    return next;
  }
  int find(std::uint64_t key) const {
    std::size_t slot = hash(key) & mask_;
    while (keys_[slot] != kEmpty) {
      if (keys_[slot] == key) return values_[slot];
      slot = (slot + 1) & mask_;
    }
    return -1;
  }

 private:
  static constexpr std::uint64_t kEmpty = ~0ULL;
  static std::size_t hash(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }
  void grow() {
    std::vector<std::uint64_t> keys = std::move(keys_);
    std::vector<int> values = std::move(values_);
    reset(keys.size());  // doubles: reset() sizes for 2x the expected count
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (keys[i] == kEmpty) continue;
      std::size_t slot = hash(keys[i]) & mask_;
      while (keys_[slot] != kEmpty) slot = (slot + 1) & mask_;
      keys_[slot] = keys[i];
      values_[slot] = values[i];
      ++size_;
    }
  }
  std::vector<std::uint64_t> keys_;
  std::vector<int> values_;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
};

/// Packs integer cell coordinates (each within ±2^20 cells) into one key.
std::uint64_t cell_key(long x, long y, long z) {
  constexpr long kOffset = 1L << 20;
  return (static_cast<std::uint64_t>(x + kOffset) << 42) | (static_cast<std::uint64_t>(y + kOffset) << 21) |
         static_cast<std::uint64_t>(z + kOffset);
}

struct UnionFind {
  std::vector<int> parent;
  void reset(int n) {
    parent.resize(n);
    std::iota(parent.begin(), parent.end(), 0);
  }
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // smallest index as root: deterministic
  }
};

}  // namespace

struct Workspace {
  std::vector<int> point_voxel;           // per input point: voxel index or -1
  std::vector<Eigen::Vector3d> voxel_sum;
  std::vector<int> voxel_count;
  std::vector<Eigen::Vector3f> centroid;  // per voxel
  FlatIndex voxels, cells;
  std::vector<int> above;                 // voxels above the plane
  std::vector<std::pair<std::uint64_t, int>> cell_of;  // (cell key, index into above), sorted
  UnionFind clusters;
};

Segmenter::Segmenter(Config config) : config_(std::move(config)), ws_(std::make_unique<Workspace>()) {}
Segmenter::~Segmenter() = default;

namespace {

Segmentation fail(Segmentation s, Status status, std::string message) {
  s.status = status;
  s.message = std::move(message);
  return s;
}

/// Step 1a + 1b: crop and voxelise; returns the number of points kept.
std::size_t crop_and_voxelise(const Config& c, const SensorFrame& frame, Workspace& ws) {
  const auto& pts = frame.cloud_camera.points;
  ws.point_voxel.assign(pts.size(), -1);
  ws.voxel_sum.clear();
  ws.voxel_count.clear();
  ws.voxels.reset(pts.size() / 16 + 16);  // grows as needed
  const bool box = c.crop_min_world_m.size() == 3 && c.crop_max_world_m.size() == 3;
  const Eigen::Isometry3f T = frame.T_world_camera.cast<float>();
  const double inv_leaf = c.voxel_leaf_m > 0 ? 1.0 / c.voxel_leaf_m : 0.0;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3f& p = pts[i];
    if (!p.allFinite() || p.z() < c.min_range_m || p.z() > c.max_range_m) continue;
    if (box) {
      const Eigen::Vector3f w = T * p;
      bool inside = true;
      for (int a = 0; a < 3; ++a) inside &= w[a] >= c.crop_min_world_m[a] && w[a] <= c.crop_max_world_m[a];
      if (!inside) continue;
    }
    ++kept;
    int v;
    if (inv_leaf > 0) {
      bool inserted = false;
      const auto key = cell_key(static_cast<long>(std::floor(p.x() * inv_leaf)), static_cast<long>(std::floor(p.y() * inv_leaf)),
                                static_cast<long>(std::floor(p.z() * inv_leaf)));
      v = ws.voxels.find_or_insert(key, static_cast<int>(ws.voxel_count.size()), &inserted);
      if (inserted) {
        ws.voxel_sum.emplace_back(Eigen::Vector3d::Zero());
        ws.voxel_count.push_back(0);
      }
    } else {
      v = static_cast<int>(ws.voxel_count.size());
      ws.voxel_sum.emplace_back(Eigen::Vector3d::Zero());
      ws.voxel_count.push_back(0);
    }
    ws.voxel_sum[v] += p.cast<double>();
    ++ws.voxel_count[v];
    ws.point_voxel[i] = v;
  }
  ws.centroid.resize(ws.voxel_count.size());
  for (std::size_t v = 0; v < ws.voxel_count.size(); ++v) {
    ws.centroid[v] = (ws.voxel_sum[v] / ws.voxel_count[v]).cast<float>();
  }
  return kept;
}

/// Least-squares plane through `points` (normal = least-variance direction).
Eigen::Vector4d fit_plane(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& inliers) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : inliers) mean += points[i].cast<double>();
  mean /= static_cast<double>(inliers.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : inliers) {
    const Eigen::Vector3d d = points[i].cast<double>() - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d n = eig.eigenvectors().col(0);
  return Eigen::Vector4d(n.x(), n.y(), n.z(), -n.dot(mean));
}

/// Step 1c: RANSAC for the table plane among voxel centroids, constrained to be horizontal.
bool find_table_plane(const Config& c, const Eigen::Vector3d& up_camera, const std::vector<Eigen::Vector3f>& pts,
                      Rng& rng, Eigen::Vector4d* plane, int* inlier_count) {
  const int n = static_cast<int>(pts.size());
  if (n < 3) return false;
  auto pick = [&](Rng& r) { return static_cast<int>(uniform_index(r, static_cast<std::uint64_t>(n))); };
  const double min_cos = std::cos(c.max_plane_tilt_rad);
  int best = 0;
  Eigen::Vector4d best_plane = Eigen::Vector4d::Zero();
  for (int it = 0; it < c.plane_iterations; ++it) {
    const Eigen::Vector3d a = pts[pick(rng)].cast<double>(), b = pts[pick(rng)].cast<double>(),
                          d = pts[pick(rng)].cast<double>();
    Eigen::Vector3d normal = (b - a).cross(d - a);
    if (normal.norm() < 1e-12) continue;
    normal.normalize();
    if (std::abs(normal.dot(up_camera)) < min_cos) continue;
    const double offset = -normal.dot(a);
    int count = 0;
    for (const auto& p : pts) count += std::abs(normal.dot(p.cast<double>()) + offset) <= c.plane_threshold_m;
    if (count > best) {
      best = count;
      best_plane << normal, offset;
    }
  }
  if (best < 3) return false;
  std::vector<int> inliers;
  for (int i = 0; i < n; ++i) {
    if (std::abs(best_plane.head<3>().dot(pts[i].cast<double>()) + best_plane[3]) <= c.plane_threshold_m) inliers.push_back(i);
  }
  *plane = fit_plane(pts, inliers);
  if (std::abs(plane->head<3>().dot(up_camera)) < min_cos) *plane = best_plane;  // refit tilted: keep the hypothesis
  if ((*plane)[3] < 0) *plane = -*plane;  // normal towards the camera (the camera is at the origin)
  *inlier_count = static_cast<int>(inliers.size());
  return true;
}

/// Step 1d: connected components of the voxels above the plane at cluster_tolerance_m.
void cluster_above(const Config& c, Workspace& ws) {
  const double inv = 1.0 / c.cluster_tolerance_m;
  const int n = static_cast<int>(ws.above.size());
  ws.cell_of.clear();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = ws.centroid[ws.above[i]];
    ws.cell_of.emplace_back(cell_key(static_cast<long>(std::floor(p.x() * inv)), static_cast<long>(std::floor(p.y() * inv)),
                                     static_cast<long>(std::floor(p.z() * inv))),
                            i);
  }
  std::sort(ws.cell_of.begin(), ws.cell_of.end());
  ws.cells.reset(ws.cell_of.size() + 16);
  for (int s = 0; s < n; ++s) {
    bool inserted = false;
    ws.cells.find_or_insert(ws.cell_of[s].first, s, &inserted);  // first slot of each cell's run
  }
  ws.clusters.reset(n);
  const float tol2 = static_cast<float>(c.cluster_tolerance_m * c.cluster_tolerance_m);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = ws.centroid[ws.above[i]];
    const long cx = static_cast<long>(std::floor(p.x() * inv)), cy = static_cast<long>(std::floor(p.y() * inv)),
               cz = static_cast<long>(std::floor(p.z() * inv));
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const std::uint64_t key = cell_key(cx + dx, cy + dy, cz + dz);
          for (int s = ws.cells.find(key); s >= 0 && s < n && ws.cell_of[s].first == key; ++s) {
            const int j = ws.cell_of[s].second;
            if (j > i && (ws.centroid[ws.above[j]] - p).squaredNorm() <= tol2) ws.clusters.unite(i, j);
          }
        }
  }
}

}  // namespace

Segmentation Segmenter::segment(const SensorFrame& frame, Rng& rng) {
  Segmentation out;
  out.object_cloud_camera.frame = frame.cloud_camera.frame;
  const auto& c = config_;
  Workspace& ws = *ws_;
  const auto& pts = frame.cloud_camera.points;
  out.diagnostics.values["input_points"] = static_cast<double>(pts.size());
  if (pts.empty()) return fail(std::move(out), Status::invalid_input, "the cloud is empty");
  const std::size_t finite = frame.cloud_camera.count_finite();
  out.diagnostics.values["finite_points"] = static_cast<double>(finite);
  if (finite == 0) return fail(std::move(out), Status::invalid_input, "the cloud has no finite point (all NaN)");

  auto t = Clock::now();
  const std::size_t kept = crop_and_voxelise(c, frame, ws);
  out.diagnostics.add_time("crop_and_voxelise", since(t));
  out.diagnostics.values["cropped_points"] = static_cast<double>(kept);
  out.diagnostics.values["voxels"] = static_cast<double>(ws.centroid.size());
  if (kept == 0) {
    return fail(std::move(out), Status::no_result,
                "no point within the range [" + std::to_string(c.min_range_m) + ", " + std::to_string(c.max_range_m) + "] m and crop box");
  }

  t = Clock::now();
  const Eigen::Vector3d up_camera = frame.T_world_camera.linear().transpose() * Eigen::Vector3d::UnitZ();
  int inliers = 0;
  if (!find_table_plane(c, up_camera, ws.centroid, rng, &out.table_plane_camera, &inliers)) {
    out.diagnostics.add_time("ransac_plane", since(t));
    return fail(std::move(out), Status::no_result, "no horizontal table plane found");
  }
  out.has_table_plane = true;
  out.diagnostics.add_time("ransac_plane", since(t));
  out.diagnostics.values["plane_inlier_voxels"] = inliers;

  t = Clock::now();
  ws.above.clear();
  const Eigen::Vector3f n = out.table_plane_camera.head<3>().cast<float>();
  const float d = static_cast<float>(out.table_plane_camera[3]);
  for (int v = 0; v < static_cast<int>(ws.centroid.size()); ++v) {
    const float h = n.dot(ws.centroid[v]) + d;
    if (h >= c.min_height_m && h <= c.max_height_m) ws.above.push_back(v);
  }
  cluster_above(c, ws);
  // Cluster sizes in full-resolution points, indexed by root.
  std::vector<int> root_points(ws.above.size(), 0);
  std::vector<Eigen::Vector3d> root_sum(ws.above.size(), Eigen::Vector3d::Zero());
  for (int i = 0; i < static_cast<int>(ws.above.size()); ++i) {
    const int r = ws.clusters.find(i), v = ws.above[i];
    root_points[r] += ws.voxel_count[v];
    root_sum[r] += ws.voxel_sum[v];
  }
  int target = -1;
  double best = 0;
  for (int r = 0; r < static_cast<int>(ws.above.size()); ++r) {
    if (root_points[r] < c.min_cluster_points) continue;
    ++out.cluster_count;
    const Eigen::Vector3d centroid = root_sum[r] / root_points[r];
    // Target rule: the most points; or the nearest centroid; or the one closest to the optical axis.
    const double score = c.target == "largest"   ? root_points[r]
                         : c.target == "nearest" ? -centroid.norm()
                                                 : -std::atan2(centroid.head<2>().norm(), centroid.z());
    if (target < 0 || score > best) {
      target = r;
      best = score;
    }
  }
  out.diagnostics.add_time("cluster", since(t));
  out.diagnostics.values["clusters"] = out.cluster_count;
  if (target < 0) {
    return fail(std::move(out), Status::no_result,
                "no object above the table (no cluster of >= " + std::to_string(c.min_cluster_points) + " points)");
  }

  t = Clock::now();
  std::vector<char> in_target(ws.centroid.size(), 0);
  for (int i = 0; i < static_cast<int>(ws.above.size()); ++i)
    if (ws.clusters.find(i) == target) in_target[ws.above[i]] = 1;
  auto& object = out.object_cloud_camera.points;
  if (c.full_resolution) {
    object.reserve(root_points[target]);
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (ws.point_voxel[i] >= 0 && in_target[ws.point_voxel[i]]) object.push_back(pts[i]);
  } else {
    for (std::size_t v = 0; v < ws.centroid.size(); ++v)
      if (in_target[v]) object.push_back(ws.centroid[v]);
  }
  out.object_cloud_camera.width = static_cast<std::uint32_t>(object.size());
  out.object_cloud_camera.height = 1;
  out.diagnostics.add_time("extract", since(t));
  out.diagnostics.values["object_points"] = static_cast<double>(object.size());
  return out;
}

}  // namespace graspbench::table_segmenter
