// Speed of grasp_rectangle on a rendered 10k-point object cloud (graspbench::bench_box_spec()).
//   build/bench/grasp_rectangle_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <grasp_rectangle/grasp_rectangle.hpp>

#include <graspbench/synthesizer_bench.hpp>

namespace {

void BM_GraspRectangle(benchmark::State& state) {
  graspbench::bench_synthesizer(state, &grasp_rectangle::synthesize, grasp_rectangle::Config{},
                                GRASPBENCH_SOURCE_DIR "/configs/grippers/franka_hand_like.yaml", std::size_t(state.range(0)));
}
BENCHMARK(BM_GraspRectangle)->Arg(10000)->ArgName("points")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
