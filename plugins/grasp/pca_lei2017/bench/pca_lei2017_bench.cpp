// Speed of pca_lei2017 on a rendered 10k-point object cloud: a flat 4 x 15 x 3 cm box (the shared
// 5 x 9 x 16 cm box stands upright, and PCA then closes along 9 or 16 cm: nothing fits, nothing timed
// past the slices).
//   build/bench/pca_lei2017_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <pca_lei2017/pca_lei2017.hpp>

#include <graspbench/synthesizer_bench.hpp>

namespace {

void BM_PcaLei2017(benchmark::State& state) {
  graspbench::ObjectFrameSpec flat = graspbench::bench_box_spec();
  flat.size_m = {0.04, 0.15, 0.03};
  graspbench::bench_synthesizer(state, &pca_lei2017::synthesize, pca_lei2017::Config{},
                                GRASPBENCH_SOURCE_DIR "/configs/grippers/franka_hand_like.yaml", std::size_t(state.range(0)),
                                flat);
}
BENCHMARK(BM_PcaLei2017)->Arg(10000)->ArgName("points")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
