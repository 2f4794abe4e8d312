// Speed of hough_edges on a rendered 10k-point object cloud (graspbench::bench_box_spec()).
//   build/bench/hough_edges_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <hough_edges/hough_edges.hpp>

#include <graspbench/synthesizer_bench.hpp>

namespace {

void BM_HoughEdges(benchmark::State& state) {
  graspbench::bench_synthesizer(state, &hough_edges::synthesize, hough_edges::Config{},
                                GRASPBENCH_SOURCE_DIR "/configs/grippers/franka_hand_like.yaml", std::size_t(state.range(0)));
}
BENCHMARK(BM_HoughEdges)->Arg(10000)->ArgName("points")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
