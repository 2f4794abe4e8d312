// Speed of top_down on a rendered 10k-point object cloud (graspbench::bench_box_spec()).
//   build/bench/top_down_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <top_down/top_down.hpp>

#include <graspbench/synthesizer_bench.hpp>

namespace {

void BM_TopDown(benchmark::State& state) {
  graspbench::bench_synthesizer(state, &top_down::synthesize, top_down::Config{},
                                GRASPBENCH_SOURCE_DIR "/configs/grippers/franka_hand_like.yaml", std::size_t(state.range(0)));
}
BENCHMARK(BM_TopDown)->Arg(10000)->ArgName("points")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
