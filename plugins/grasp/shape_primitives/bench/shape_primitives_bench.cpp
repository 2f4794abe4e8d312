// Speed of shape_primitives on a rendered 10k-point object cloud (graspbench::bench_box_spec()).
//   build/bench/shape_primitives_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <shape_primitives/shape_primitives.hpp>

#include <graspbench/synthesizer_bench.hpp>

namespace {

void BM_ShapePrimitives(benchmark::State& state) {
  graspbench::bench_synthesizer(state, &shape_primitives::synthesize, shape_primitives::Config{},
                                GRASPBENCH_SOURCE_DIR "/configs/grippers/franka_hand_like.yaml", std::size_t(state.range(0)));
}
BENCHMARK(BM_ShapePrimitives)->Arg(10000)->ArgName("points")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
