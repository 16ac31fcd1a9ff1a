// Cost of the forming limit diagram of `hgmf fld --temperature 200 --temperature 250
// --temperature 300`: M-K at 16 path ratios (groove-angle search on the left side) and
// Hill's line, at the default options; and one M-K run at plane strain.
#include <benchmark/benchmark.h>

#include "flc/fld.hpp"
#include "flc/marciniak_kuczynski.hpp"
#include "support/flc_defaults.hpp"
#include "support/material_defaults.hpp"

namespace {

void BM_FldThreeTemperatures(benchmark::State& bench) {
  const hgmf::material::SheetMaterial material = hgmf::testing::sheet_material();
  const hgmf::flc::MkOptions options = hgmf::testing::mk_options();
  for (auto _ : bench) {
    auto curves = hgmf::flc::compute_fld(material, {200.0, 250.0, 300.0}, options);
    benchmark::DoNotOptimize(curves);
  }
}

void BM_MkPlaneStrainRun(benchmark::State& bench) {
  const hgmf::material::SheetMaterial material = hgmf::testing::sheet_material();
  const hgmf::flc::MkOptions options = hgmf::testing::mk_options();
  for (auto _ : bench) {
    auto point = hgmf::flc::marciniak_kuczynski_point(material, 250.0, 0.0, 0.0, options);
    benchmark::DoNotOptimize(point);
  }
}

BENCHMARK(BM_FldThreeTemperatures)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MkPlaneStrainRun)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
