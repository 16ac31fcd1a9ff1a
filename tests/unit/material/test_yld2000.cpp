// Yld2000-2d (material/yld2000.hpp): the general eight-alpha function against the
// normal-anisotropy reduction, the conditions the reduction is solved for (uniaxial yield,
// r from the flow rule, equibiaxial yield) checked on the general formula with
// finite-difference gradients, Hosford and Hill-48 as special cases, convexity.
#include "material/yld2000.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "locus_test_tools.hpp"
#include "material/hill48.hpp"
#include "material/hosford.hpp"
#include "material/parameter_fields.hpp"

namespace hgmf::material {
namespace {

using testing::finite_difference_gradient;
using testing::rotated;
using testing::sample_stresses;
using testing::smallest_turn;

TEST(Yld2000, IsotropicAlphasGiveHersheyHosford) {
  for (const double a : {2.0, 6.0, 8.0}) {
    for (const PlaneStress& s : sample_stresses()) {
      const double reference = hosford_equivalent_stress(s, 1.0, a);
      EXPECT_NEAR(yld2000_equivalent_stress(s, Yld2000Alphas{}, a), reference, 1e-12 * reference);
    }
  }
}

TEST(Yld2000, ReducedFormEqualsTheGeneralFunctionAndIsRotationInvariant) {
  for (const double r : {0.5, 0.7207, 1.6}) {
    for (const double ratio : {0.95, 1.0, 1.05}) {
      const double a = 8.0;
      const Yld2000Alphas alphas = yld2000_normal_anisotropy_alphas(r, a, ratio);
      const NonQuadraticLocus locus = yld2000_locus(r, a, ratio);
      for (const PlaneStress& s : sample_stresses()) {
        const double general = yld2000_equivalent_stress(s, alphas, a);
        EXPECT_NEAR(locus.equivalent_stress(s), general, 1e-11 * general);
        EXPECT_NEAR(yld2000_equivalent_stress(rotated(s, 0.61), alphas, a), general,
                    1e-11 * general);
      }
    }
  }
}

TEST(Yld2000, ReductionMeetsItsConditionsOnTheGeneralFormula) {
  const double sigma = 1e8;
  for (const double r : {0.5, 0.6657, 0.7207, 0.7757, 1.6}) {
    for (const double a : {6.0, 8.0, 12.0}) {
      for (const double ratio : {0.95, 1.0, 1.05}) {
        const Yld2000Alphas alphas = yld2000_normal_anisotropy_alphas(r, a, ratio);
        const auto phi = [&](const PlaneStress& s) {
          return yld2000_equivalent_stress(s, alphas, a);
        };
        for (const double angle : {0.0, 0.7853981633974483, 1.5707963267948966}) {
          const PlaneStress uniaxial = rotated({sigma, 0, 0}, angle);
          EXPECT_NEAR(phi(uniaxial), sigma, 1e-9 * sigma);
          const PlaneStress g = finite_difference_gradient(phi, uniaxial);
          const PlaneStress back = rotated({g.s11_Pa, g.s22_Pa, 0.5 * g.s12_Pa}, -angle);
          EXPECT_NEAR(back.s22_Pa / -(back.s11_Pa + back.s22_Pa), r, 1e-6)
              << "r " << r << " a " << a << " ratio " << ratio;
        }
        EXPECT_NEAR(phi({ratio * sigma, ratio * sigma, 0}), sigma, 1e-9 * sigma);
      }
    }
  }
}

TEST(Yld2000, HosfordsBiaxialRatioGivesHosford) {
  for (const double r : {0.5, 0.7207, 1.6}) {
    const double a = 8.0;
    const double ratio = std::pow((1.0 + r) / 2.0, 1.0 / a);
    const NonQuadraticLocus yld = yld2000_locus(r, a, ratio);
    const NonQuadraticLocus hosford = hosford_locus(r, a);
    for (const PlaneStress& s : sample_stresses()) {
      EXPECT_NEAR(yld.equivalent_stress(s), hosford.equivalent_stress(s),
                  1e-10 * hosford.equivalent_stress(s));
    }
  }
}

TEST(Yld2000, ExponentTwoIsHill48AndOnlyWithHillsBiaxialRatio) {
  const double r = 0.7207;
  const double hill_ratio = std::sqrt((1.0 + r) / 2.0);
  const Yld2000Alphas alphas = yld2000_normal_anisotropy_alphas(r, 2.0, hill_ratio);
  const NonQuadraticLocus locus = yld2000_locus(r, 2.0, hill_ratio);
  for (const PlaneStress& s : sample_stresses()) {
    const double hill = hill48_equivalent_stress(s, r);
    EXPECT_NEAR(yld2000_equivalent_stress(s, alphas, 2.0), hill, 1e-12 * hill);
    EXPECT_NEAR(locus.equivalent_stress(s), hill, 1e-12 * hill);
  }
  EXPECT_THROW((void)yld2000_locus(r, 2.0, 1.0), InputError);
}

TEST(Yld2000, UnreachableConstantsAreInputErrors) {
  EXPECT_THROW((void)yld2000_locus(0.7, 8.0, 0.3), InputError);
  EXPECT_THROW((void)yld2000_locus(0.7, 8.0, -1.0), InputError);
  EXPECT_THROW((void)yld2000_locus(-0.2, 8.0, 1.0), InputError);
  try {
    (void)yld2000_locus(0.7, 8.0, 0.3);
    ADD_FAILURE() << "no error";
  } catch (const ParameterError<SheetMaterialField>& error) {
    EXPECT_EQ(error.fields().front(), SheetMaterialField::biaxial_yield_ratio);
  }
}

TEST(Yld2000, LocusIsConvexAndItsGradientMatchesFiniteDifferences) {
  for (const double ratio : {0.95, 1.0, 1.05}) {
    for (const double a : {6.0, 8.0, 16.0}) {
      const NonQuadraticLocus locus = yld2000_locus(0.7207, a, ratio);
      const auto phi = [&](const PlaneStress& s) { return locus.equivalent_stress(s); };
      EXPECT_GE(smallest_turn(phi), -1e-12) << "a " << a << " ratio " << ratio;
      for (const PlaneStress& s : sample_stresses()) {
        const PlaneStress g = locus.gradient(s);
        const PlaneStress fd = finite_difference_gradient(phi, s);
        EXPECT_NEAR(g.s11_Pa, fd.s11_Pa, 1e-6);
        EXPECT_NEAR(g.s22_Pa, fd.s22_Pa, 1e-6);
        EXPECT_NEAR(g.s12_Pa, fd.s12_Pa, 1e-6);
        const double eq_strain = 0.02;
        const StrainIncrement d{eq_strain * g.s11_Pa, eq_strain * g.s22_Pa, eq_strain * g.s12_Pa};
        EXPECT_NEAR(locus.equivalent_strain(d), eq_strain, 1e-12);
        const PlaneStress direction = locus.stress_direction(d);
        EXPECT_NEAR(direction.s11_Pa, s.s11_Pa / phi(s), 1e-9);
        EXPECT_NEAR(direction.s22_Pa, s.s22_Pa / phi(s), 1e-9);
        EXPECT_NEAR(direction.s12_Pa, s.s12_Pa / phi(s), 1e-9);
      }
    }
  }
}

}  // namespace
}  // namespace hgmf::material
