// hill48_update throughput: the FE calls it once per integration point per time step
// (7 points x ~250 elements x 1e5..1e6 steps).  Reports calls per second for an elastic
// step, a plastic step with the power law (eq. 1) and a plastic step with a table.
#include <benchmark/benchmark.h>

#include <vector>

#include "material/hill48.hpp"
#include "support/material_defaults.hpp"

namespace {

using hgmf::material::FlowCurve;
using hgmf::material::FlowTablePoint;
using hgmf::material::MaterialPointState;
using hgmf::material::SheetMaterial;
using hgmf::material::StrainIncrement;

constexpr double kT = 250.0;
constexpr double kRate = 0.01;

MaterialPointState on_yield_surface(const SheetMaterial& material) {
  return hgmf::material::hill48_update(material, {}, {0.05, -0.02, 0.01}, kRate, kT).state;
}

void run(benchmark::State& bench, const SheetMaterial& material, const StrainIncrement& d) {
  // A point on the yield surface after 5 % stretching, so that loading steps are plastic.
  const MaterialPointState state = on_yield_surface(material);
  for (auto _ : bench) {
    // Reset to the same start so every call does the same work.
    auto update = hgmf::material::hill48_update(material, state, d, kRate, kT);
    benchmark::DoNotOptimize(update);
  }
  bench.counters["calls_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}

void BM_Hill48Elastic(benchmark::State& bench) {
  run(bench, hgmf::testing::sheet_material(), {-1e-5, -1e-5, 0});
}
void BM_Hill48PlasticPowerLaw(benchmark::State& bench) {
  run(bench, hgmf::testing::sheet_material(), {2e-4, -1e-4, 5e-5});
}
void BM_Hill48PlasticTable(benchmark::State& bench) {
  SheetMaterial material = hgmf::testing::sheet_material();
  const FlowCurve law = FlowCurve::power_law(hgmf::testing::power_flow_law());
  std::vector<FlowTablePoint> points;
  for (const double t : {200.0, 250.0, 300.0}) {
    for (const double rate : {1e-3, 1e-1}) {
      for (int i = 0; i <= 50; ++i) {
        const double eps_p = 0.01 * i;
        points.push_back({t, rate, eps_p, law.flow_stress_Pa(eps_p, rate, t, 62e9)});
      }
    }
  }
  material.flow = FlowCurve::tabulated(points);
  run(bench, material, {2e-4, -1e-4, 5e-5});
}

void BM_Hill48PlasticPowerLawSharedSlice(benchmark::State& bench) {
  const SheetMaterial material = hgmf::testing::sheet_material();
  const auto slice = material.flow_at(kRate, kT);
  const MaterialPointState state = on_yield_surface(material);
  for (auto _ : bench) {
    auto update = hgmf::material::hill48_update(material, slice, state, {2e-4, -1e-4, 5e-5}, kT);
    benchmark::DoNotOptimize(update);
  }
  bench.counters["calls_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_Hill48Elastic);
BENCHMARK(BM_Hill48PlasticPowerLawSharedSlice);
BENCHMARK(BM_Hill48PlasticPowerLaw);
BENCHMARK(BM_Hill48PlasticTable);

}  // namespace

BENCHMARK_MAIN();
