// The FE solver's shortcuts into the return mapping give the full update's bits:
// update(..., yield_before) with the flow value supplied equals update() that evaluates it,
// and elastic_update() against a lower yield bound returns exactly update()'s elastic step
// (and declines every plastic one), for Hill-48, Hosford (a = 8, the unrolled power, and
// a = 6, 16) and Yld2000-2d, in plane stress and under a through-thickness stress.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "material/hosford.hpp"
#include "material/normal_stress_update.hpp"
#include "material/yield_locus.hpp"
#include "material/yld2000.hpp"
#include "support/material_defaults.hpp"

namespace hgmf::material {
namespace {

constexpr double kT = 250.0;
const PlaneStressElasticity kElastic{62e9, 0.33};

std::vector<YieldLocus> loci() {
  return {Hill48Locus{0.7207}, hosford_locus(0.7207, 8.0), hosford_locus(1.6, 6.0),
          hosford_locus(0.7207, 16.0), yld2000_locus(0.7207, 8.0, 1.0)};
}

bool same_bits(const double a, const double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same(const StressUpdate& a, const StressUpdate& b) {
  EXPECT_TRUE(same_bits(a.state.stress.s11_Pa, b.state.stress.s11_Pa));
  EXPECT_TRUE(same_bits(a.state.stress.s22_Pa, b.state.stress.s22_Pa));
  EXPECT_TRUE(same_bits(a.state.stress.s12_Pa, b.state.stress.s12_Pa));
  EXPECT_TRUE(same_bits(a.state.eq_plastic_strain, b.state.eq_plastic_strain));
  EXPECT_TRUE(same_bits(a.thickness_strain_increment, b.thickness_strain_increment));
  EXPECT_TRUE(same_bits(a.eq_plastic_strain_increment, b.eq_plastic_strain_increment));
  EXPECT_EQ(a.plastic, b.plastic);
}

/// Points before an increment: unstressed, and loaded along a few paths to 0-3 % strain.
template <class Locus>
std::vector<MaterialPointState> states(const Locus& locus, const FlowCurveSlice& flow) {
  std::vector<MaterialPointState> out{MaterialPointState{}};
  for (const StrainIncrement d : {StrainIncrement{5e-4, 2e-4, 1e-4},
                                  StrainIncrement{4e-4, -3e-4, 0}, StrainIncrement{0, 0, 6e-4}}) {
    MaterialPointState state;
    for (int i = 0; i < 60; ++i) {
      state = locus.update(kElastic, flow, state, d).state;
      if (i % 15 == 3) out.push_back(state);
    }
  }
  return out;
}

std::vector<StrainIncrement> increments() {
  std::vector<StrainIncrement> out;
  for (const double size : {1e-7, 2e-6, 1e-4, 3e-3}) {
    for (const StrainIncrement d :
         {StrainIncrement{1, 0, 0}, StrainIncrement{1, 1, 0}, StrainIncrement{1, -1, 0},
          StrainIncrement{-1, 0.2, 0.5}, StrainIncrement{0, 0, 1}, StrainIncrement{-1, -1, 0}}) {
      out.push_back({size * d.e11, size * d.e22, size * d.g12});
    }
  }
  return out;
}

TEST(UpdateShortcuts, SuppliedFlowValueGivesTheSameUpdate) {
  const SheetMaterial material = hgmf::testing::sheet_material();
  const FlowCurveSlice flow = material.flow_at(0.01, kT);
  for (const YieldLocus& variant : loci()) {
    std::visit(
        [&](const auto& locus) {
          for (const MaterialPointState& before : states(locus, flow)) {
            for (const StrainIncrement& d : increments()) {
              expect_same(
                  locus.update(kElastic, flow, before, d, flow.evaluate(before.eq_plastic_strain)),
                  locus.update(kElastic, flow, before, d));
            }
          }
        },
        variant);
  }
}

TEST(UpdateShortcuts, ElasticUpdateIsTheElasticStepAndDeclinesPlasticOnes) {
  const SheetMaterial material = hgmf::testing::sheet_material();
  const FlowCurveSlice low = material.flow_at(1e-3, kT);
  const FlowCurveSlice high = material.flow_at(10.0, kT);  // a higher yield stress
  int n_settled = 0, n_declined = 0;
  for (const YieldLocus& variant : loci()) {
    std::visit(
        [&](const auto& locus) {
          for (const MaterialPointState& before : states(locus, low)) {
            const double bound_Pa = low.evaluate(before.eq_plastic_strain).stress_Pa;
            for (const StrainIncrement& d : increments()) {
              for (const double normal_stress_Pa : {0.0, -40e6}) {
                const StressUpdate full =
                    update_with_normal_stress(locus, kElastic, high, before, d, normal_stress_Pa);
                StressUpdate shortcut;
                shortcut.state.eq_plastic_strain = -1.0;  // must stay untouched when declined
                if (elastic_update_with_normal_stress(locus, kElastic, before, d, normal_stress_Pa,
                                                      bound_Pa, shortcut)) {
                  ++n_settled;
                  EXPECT_FALSE(full.plastic);
                  expect_same(shortcut, full);
                } else {
                  ++n_declined;
                  EXPECT_EQ(shortcut.state.eq_plastic_strain, -1.0);
                  // Declined: outside the low curve's surface, so plastic there.
                  EXPECT_TRUE(
                      update_with_normal_stress(locus, kElastic, low, before, d, normal_stress_Pa)
                          .plastic);
                }
              }
            }
          }
        },
        variant);
  }
  // Both branches were taken.
  EXPECT_GT(n_settled, 100);
  EXPECT_GT(n_declined, 100);
}

}  // namespace
}  // namespace hgmf::material
