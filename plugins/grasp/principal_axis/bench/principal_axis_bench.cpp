// Speed of principal_axis on a rendered 10k-point object cloud (graspbench::bench_box_spec()).
//   build/bench/principal_axis_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <principal_axis/principal_axis.hpp>

#include <graspbench/synthesizer_bench.hpp>

namespace {

void BM_PrincipalAxis(benchmark::State& state) {
  graspbench::bench_synthesizer(state, &principal_axis::synthesize, principal_axis::Config{},
                                GRASPBENCH_SOURCE_DIR "/configs/grippers/franka_hand_like.yaml", std::size_t(state.range(0)));
}
BENCHMARK(BM_PrincipalAxis)->Arg(10000)->ArgName("points")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
