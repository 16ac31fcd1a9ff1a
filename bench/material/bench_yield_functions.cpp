// Per-call cost of the three yield functions as the hot loops call them:
//  - update: the FE's return mapping per integration point per time step, elastic
//    (unloading) and plastic (loading from a point on the yield surface), with the flow
//    curve frozen once per rate bucket as the FE does (a shared slice);
//  - equivalent_strain: the dual norm (work-conjugate equivalent strain), and its cheap
//    approximation that the FE takes for the point's strain rate;
//  - inverse_flow: the M-K groove's stress direction and equivalent strain per residual.
// Hill-48 is closed form; Hosford and Yld2000-2d (a = 8) search along the locus (Newton).
#include <benchmark/benchmark.h>

#include <variant>

#include "material/yield_locus.hpp"
#include "support/material_defaults.hpp"

namespace {

using hgmf::material::MaterialPointState;
using hgmf::material::SheetMaterial;
using hgmf::material::StrainIncrement;
using hgmf::material::YieldFunctionKind;

constexpr double kT = 250.0;
constexpr double kRate = 0.01;

SheetMaterial sheet(const YieldFunctionKind kind) {
  SheetMaterial material = hgmf::testing::sheet_material();
  material.yield.kind = kind;
  return material;
}

template <class Body>
void with_locus(benchmark::State& bench, const YieldFunctionKind kind, const Body& body) {
  const SheetMaterial material = sheet(kind);
  const auto slice = material.flow_at(kRate, kT);
  const auto elasticity = hgmf::material::elasticity_at(material, kT);
  std::visit([&](const auto& locus) { body(bench, locus, slice, elasticity); },
             hgmf::material::yield_locus_at(material, kT));
  bench.counters["calls_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}

void update(benchmark::State& bench, const YieldFunctionKind kind, const StrainIncrement& d) {
  with_locus(bench, kind, [&](auto& state, const auto& locus, const auto& slice, const auto& e) {
    // A point on the yield surface after 5 % stretching, so that loading steps are plastic.
    const MaterialPointState start = locus.update(e, slice, {}, {0.05, -0.02, 0.01}).state;
    for (auto _ : state) {
      auto result = locus.update(e, slice, start, d);
      benchmark::DoNotOptimize(result);
    }
  });
}

void BM_UpdateElastic(benchmark::State& bench, const YieldFunctionKind kind) {
  update(bench, kind, {-1e-5, -1e-5, 0});
}
void BM_UpdatePlastic(benchmark::State& bench, const YieldFunctionKind kind) {
  update(bench, kind, {2e-4, -1e-4, 5e-5});
}
void BM_UpdatePlasticSmall(benchmark::State& bench, const YieldFunctionKind kind) {
  update(bench, kind, {2e-6, -1e-6, 5e-7});  // an explicit FE step's size
}
void BM_EquivalentStrain(benchmark::State& bench, const YieldFunctionKind kind) {
  with_locus(bench, kind, [&](auto& state, const auto& locus, const auto&, const auto&) {
    StrainIncrement d{2e-6, -1e-6, 5e-7};
    for (auto _ : state) {
      benchmark::DoNotOptimize(d);
      auto value = locus.equivalent_strain(d);
      benchmark::DoNotOptimize(value);
    }
  });
}
void BM_ApproximateEquivalentStrain(benchmark::State& bench, const YieldFunctionKind kind) {
  with_locus(bench, kind, [&](auto& state, const auto& locus, const auto&, const auto&) {
    StrainIncrement d{2e-6, -1e-6, 5e-7};
    for (auto _ : state) {
      benchmark::DoNotOptimize(d);
      auto value = locus.approximate_equivalent_strain(d);
      benchmark::DoNotOptimize(value);
    }
  });
}
void BM_InverseFlow(benchmark::State& bench, const YieldFunctionKind kind) {
  with_locus(bench, kind, [&](auto& state, const auto& locus, const auto&, const auto&) {
    StrainIncrement d{1e-3, 4e-4, 2e-4};
    for (auto _ : state) {
      benchmark::DoNotOptimize(d);
      auto value = locus.inverse_flow(d);
      benchmark::DoNotOptimize(value);
    }
  });
}

#define HGMF_YIELD_BENCH(function)                                     \
  BENCHMARK_CAPTURE(function, hill48, YieldFunctionKind::hill48);      \
  BENCHMARK_CAPTURE(function, hosford_a8, YieldFunctionKind::hosford); \
  BENCHMARK_CAPTURE(function, yld2000_a8, YieldFunctionKind::yld2000)

HGMF_YIELD_BENCH(BM_UpdateElastic);
HGMF_YIELD_BENCH(BM_UpdatePlastic);
HGMF_YIELD_BENCH(BM_UpdatePlasticSmall);
HGMF_YIELD_BENCH(BM_EquivalentStrain);
HGMF_YIELD_BENCH(BM_ApproximateEquivalentStrain);
HGMF_YIELD_BENCH(BM_InverseFlow);

}  // namespace

BENCHMARK_MAIN();
