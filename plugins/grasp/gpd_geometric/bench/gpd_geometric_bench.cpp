// Speed of gpd_geometric on a rendered 10k-point object cloud (graspbench::bench_box_spec()), at
// 30 (GPD's default) and 100 samples.
//   build/bench/gpd_geometric_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <gpd_geometric/gpd_geometric.hpp>

#include <graspbench/synthesizer_bench.hpp>

namespace {

void BM_GpdGeometric(benchmark::State& state) {
  gpd_geometric::Config config;
  config.num_samples = int(state.range(0));
  graspbench::bench_synthesizer(state, &gpd_geometric::synthesize, config,
                                GRASPBENCH_SOURCE_DIR "/configs/grippers/franka_hand_like.yaml", 10000);
}
BENCHMARK(BM_GpdGeometric)->Arg(30)->Arg(100)->ArgName("samples")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
