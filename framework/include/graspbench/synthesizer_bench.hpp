#pragma once
/// \file synthesizer_bench.hpp
/// The Google Benchmark loop every synthesiser benchmark shares (header-only; include it from
/// benchmark targets only, which link benchmark::benchmark): one rendered object cloud of a given
/// size with 1 mm depth noise, the request the runner would build, a fresh Rng(1) per iteration,
/// and the counters `points` and `found_frac`.

#include <graspbench/gripper.hpp>
#include <graspbench/synthesizer_plugin.hpp>
#include <graspbench/synthetic.hpp>

#include <benchmark/benchmark.h>

#include <string>

namespace graspbench {

/// The benchmarks' object: a 5 x 9 x 16 cm box (fits an 8 cm opening across its 5 cm side) at
/// yaw 0.5 rad.
inline ObjectFrameSpec bench_box_spec() {
  ObjectFrameSpec spec;
  spec.size_m = {0.05, 0.09, 0.16};
  spec.yaw_rad = 0.5;
  spec.noise_sigma_m = 0.001;
  return spec;
}

/// Times `synthesize(config, request, rng)` on `spec` rendered with about `points` object points,
/// for the gripper file `gripper_path`.
template <class Config>
void bench_synthesizer(benchmark::State& state, SynthesizeFunction<Config> synthesize, const Config& config,
                       const std::string& gripper_path, std::size_t points,
                       const ObjectFrameSpec& spec = bench_box_spec()) {
  Rng noise(5);
  const ObjectFrame frame = make_object_frame_with_points(spec, points, &noise);
  const GripperModel gripper = load_gripper(gripper_path);
  const GraspRequest request = make_grasp_request(frame, &gripper);
  double found = 0;
  for (auto _ : state) {
    Rng rng(1);
    const GraspResult r = synthesize(config, request, rng);
    benchmark::DoNotOptimize(r.grasps.data());
    found += r.grasps.empty() ? 0 : 1;
  }
  state.counters["points"] = double(frame.object_cloud_camera.size());
  state.counters["found_frac"] = found / double(state.iterations());
}

}  // namespace graspbench
