// The flange-wrinkling analysis (fe/flange_wrinkling.hpp) as a coupled run calls it at every
// record point: the search over N = 2 ... 1000 wave numbers, four Ritz terms, on a flange of
// 90 elements from the die edge (r = 40 mm) to the rim (58 mm), radial tension falling and
// hoop compression rising outwards (the shape of the default part's flange half-way through
// the stroke; the numbers only set how much work a call does).  Reports analyses per second.
//   build/bench/bench_flange_wrinkling
#include <benchmark/benchmark.h>

#include <vector>

#include "fe/flange_wrinkling.hpp"

namespace {

std::vector<hgmf::fe::FlangeElement> compressed_flange(const int n_elements) {
  std::vector<hgmf::fe::FlangeElement> flange;
  for (int e = 0; e < n_elements; ++e) {
    const double share = static_cast<double>(e) / static_cast<double>(n_elements);
    hgmf::fe::FlangeElement element;
    element.inner_radius_m = 0.040 + 0.0002 * e;
    element.outer_radius_m = element.inner_radius_m + 0.0002;
    element.thickness_m = 1.0e-3 + 1e-6 * e;
    element.radial_force_N_per_m = 2e5 * (1.0 - share);
    element.hoop_force_N_per_m = -3e5 * (0.3 + share);
    element.bending_stiffness_N_m = 2.0 + 0.01 * e;
    flange.push_back(element);
  }
  return flange;
}

void BM_FlangeWrinklingSearch(benchmark::State& bench) {
  const std::vector<hgmf::fe::FlangeElement> flange = compressed_flange(90);
  for (auto _ : bench) {
    auto result = hgmf::fe::analyse_flange_wrinkling(flange, 0.040, 1.15e-3, 0.33, 1000);
    benchmark::DoNotOptimize(result);
  }
  bench.counters["analyses_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FlangeWrinklingSearch)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
