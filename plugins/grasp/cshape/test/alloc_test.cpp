// The per-candidate loop (Steps 5-8, evaluate_candidate) must not touch the heap once the
// workspace is warm. This binary replaces the global operator new to count allocations.
#include <cshape/synthesizer.hpp>

#include "synthetic_clouds.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace cshape {
namespace {

TEST(Allocation, PerCandidateLoopAllocatesNothing) {
  const auto cloud = synthetic::render(synthetic::mug_like(0.55));
  Model model = synthetic::test_model();
  // The reachability extension runs too: a palm and a table plane under the mug (the scene's
  // bottom is 5 cm below its centre along the up axis).
  model.dims.palm_size_m = Eigen::Vector3d(0.09, 0.07, 0.06);
  model.dims.palm_offset_m = 0.055;
  const auto shapes = synthetic::mug_like(0.55);
  const Eigen::Vector3d up = shapes[0].T_camera_shape.linear().col(2);
  const Eigen::Vector3d base = shapes[0].T_camera_shape.translation() - 0.05 * up;
  for (CentreMethod method : {CentreMethod::hull, CentreMethod::direct}) {
    model.config.centre_method = method;
    Workspace ws;
    ASSERT_EQ(prepare_points(model, cloud, ws), "");
    compute_downsampled_normals(model, ws, Eigen::Vector3f::Zero());
    build_unseen(model, ws, std::nullopt);
    ws.table_plane_camera = Eigen::Vector4d(up.x(), up.y(), up.z(), -up.dot(base));
    ASSERT_FALSE(ws.normals.empty());
    gather_local(model, ws, ws.normals[0].p_camera, ws.normals[0].n_camera);  // warm-up
    long evaluated = 0, survived = 0, reach_rejected = 0;
    const long before = g_allocations.load();
    for (std::size_t i = 0; i < ws.normals.size(); ++i) {
      gather_local(model, ws, ws.normals[i].p_camera, ws.normals[i].n_camera);
      const long mid = g_allocations.load();
      for (int r = 0; r < 12; ++r) {
        const Candidate c = evaluate_candidate(model, ws, r * model.config.rotation_step_rad);
        ++evaluated;
        survived += c.reject == Reject::none;
        reach_rejected += c.reject == Reject::table || c.reject == Reject::palm ||
                          c.reject == Reject::sweep || c.reject == Reject::approach_angle ||
                          c.reject == Reject::fit || c.table_raise_m > 0.0;
      }
      EXPECT_EQ(g_allocations.load(), mid) << "evaluate_candidate allocated at normal " << i;
    }
    (void)before;
    EXPECT_GT(evaluated, 100);
    EXPECT_GT(survived, 0);
    EXPECT_GT(reach_rejected, 0);  // the extension's code path was exercised
  }
}

}  // namespace
}  // namespace cshape
