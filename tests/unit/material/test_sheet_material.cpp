#include "material/sheet_material.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <span>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "material/yield_function.hpp"
#include "support/material_defaults.hpp"

namespace hgmf::material {
namespace {

/// validate() at one temperature.
void validate_at(const SheetMaterial& material, const double temperature_C) {
  validate(material, std::span<const double>(&temperature_C, 1));
}

/// The field a ParameterError of validate_at names first.
SheetMaterialField field_at_fault(const SheetMaterial& material, const double temperature_C) {
  try {
    validate_at(material, temperature_C);
  } catch (const ParameterError<SheetMaterialField>& error) {
    return error.fields().front();
  }
  return SheetMaterialField::count;
}

TEST(SheetMaterial, RValueFollowsEquationTwo) {
  const SheetMaterial material = hgmf::testing::sheet_material();
  EXPECT_NEAR(material.r_value(20.0), 0.4677, 1e-12);
  EXPECT_NEAR(material.r_value(200.0), 0.6657, 1e-12);
  EXPECT_NEAR(material.r_value(250.0), 0.7207, 1e-12);
  EXPECT_NEAR(material.r_value(300.0), 0.7757, 1e-12);
}

TEST(SheetMaterial, YoungsModulusIsLinearBetween20And300C) {
  const SheetMaterial material = hgmf::testing::sheet_material();
  EXPECT_DOUBLE_EQ(material.youngs_modulus_Pa(20.0), 71e9);
  EXPECT_DOUBLE_EQ(material.youngs_modulus_Pa(300.0), 60e9);
  EXPECT_NEAR(material.youngs_modulus_Pa(160.0), 65.5e9, 1e-3);
  EXPECT_NEAR(material.youngs_modulus_Pa(250.0), 71e9 - 11e9 * 230.0 / 280.0, 1e-3);
}

TEST(SheetMaterial, DefaultsAreThoseOfTheSpec) {
  const SheetMaterial material = hgmf::testing::sheet_material();
  EXPECT_DOUBLE_EQ(material.poisson_ratio, 0.33);
  EXPECT_DOUBLE_EQ(material.density_kg_per_m3, 2810.0);
  ASSERT_EQ(material.flow.kind(), FlowCurve::Kind::power_law);
  EXPECT_DOUBLE_EQ(material.flow.power_law_parameters().hardening_exponent, 0.1328);
  EXPECT_NO_THROW(validate_at(material, 250.0));
}

TEST(SheetMaterial, FlowStressUsesTheModulusAtTemperature) {
  const SheetMaterial material = hgmf::testing::sheet_material();
  const double e = material.youngs_modulus_Pa(250.0);
  EXPECT_DOUBLE_EQ(material.flow_stress_Pa(0.05, 0.01, 250.0),
                   material.flow.flow_stress_Pa(0.05, 0.01, 250.0, e));
  EXPECT_DOUBLE_EQ(material.hardening_modulus_Pa(0.05, 0.01, 250.0),
                   material.flow.hardening_modulus_Pa(0.05, 0.01, 250.0, e));
  // Initial yield at 250 degC, 0.01/s: A = 791.59 MPa * 0.01^0.0208 * exp(-0.425) = 470 MPa,
  // E = 61.96 GPa, eps0 = (A/E)^(1/(1-n)) = 3.59e-3, sigma0 = E eps0 = 222 MPa.
  const double sigma0 = material.flow_stress_Pa(0.0, 0.01, 250.0);
  EXPECT_NEAR(sigma0, 222e6, 1.5e6);
}

// validate() names the field at fault (io maps it to the case key).
TEST(SheetMaterial, BadValuesNameTheirField) {
  SheetMaterial material = hgmf::testing::sheet_material();
  material.poisson_ratio = 0.5;
  EXPECT_EQ(field_at_fault(material, 250.0), SheetMaterialField::poisson_ratio);
  material = hgmf::testing::sheet_material();
  material.youngs_modulus_300C_Pa = 0.0;
  EXPECT_EQ(field_at_fault(material, 250.0), SheetMaterialField::youngs_modulus_300C);
  material = hgmf::testing::sheet_material();
  material.r_intercept = -1.0;
  material.r_slope_per_C = 0.0;
  EXPECT_EQ(field_at_fault(material, 250.0), SheetMaterialField::r_intercept);
  EXPECT_THROW(validate_at(material, 250.0), InputError);  // exit status 2 if unmapped
  // A zero-initialised material (no defaults of its own) is refused, not used.
  EXPECT_EQ(field_at_fault(SheetMaterial{}, 250.0), SheetMaterialField::youngs_modulus_20C);
}

// The yield function must exist at r(t) of each temperature it is used at: Hill-48 is
// convex for r > -0.5, Hosford and Yld2000-2d need r > 0 (their weights are r and 1).
// With r = -0.3 at 0 degC and a slope of 0.002 1/degC, r(100) = -0.1 and r(250) = 0.2.
TEST(SheetMaterial, YieldFunctionMustExistAtEachTemperature) {
  SheetMaterial material = hgmf::testing::sheet_material();
  material.r_intercept = -0.3;
  material.r_slope_per_C = 0.002;
  material.yield.kind = YieldFunctionKind::hill48;
  EXPECT_NO_THROW(validate_at(material, 100.0));
  for (const auto kind : {YieldFunctionKind::hosford, YieldFunctionKind::yld2000}) {
    material.yield.kind = kind;
    EXPECT_NO_THROW(validate_at(material, 250.0)) << yield_function_name(kind);
    try {
      validate_at(material, 100.0);
      ADD_FAILURE() << yield_function_name(kind) << ": r(100) = -0.1 accepted";
    } catch (const ParameterError<SheetMaterialField>& error) {
      // r at fault, then what it was checked against: the function and the temperature.
      const std::vector<SheetMaterialField>& fields = error.fields();
      EXPECT_EQ(fields.front(), SheetMaterialField::r_intercept);
      EXPECT_NE(std::find(fields.begin(), fields.end(), SheetMaterialField::yield_function),
                fields.end());
      EXPECT_EQ(fields.back(), SheetMaterialField::temperature);
    }
  }
}

TEST(SheetMaterial, YieldExponentAndBiaxialRatioNameTheirFields) {
  SheetMaterial material = hgmf::testing::sheet_material();
  material.yield.kind = YieldFunctionKind::hosford;
  material.yield.exponent = 1.5;
  EXPECT_EQ(field_at_fault(material, 250.0), SheetMaterialField::yield_exponent);
  material.yield.exponent = 17.0;
  EXPECT_EQ(field_at_fault(material, 250.0), SheetMaterialField::yield_exponent);
  // Hill-48 has no exponent: whatever is stored is not used, so not checked.
  material.yield.kind = YieldFunctionKind::hill48;
  EXPECT_NO_THROW(validate_at(material, 250.0));
  material = hgmf::testing::sheet_material();
  material.yield.kind = YieldFunctionKind::yld2000;
  material.yield.biaxial_yield_ratio = 0.0;
  EXPECT_EQ(field_at_fault(material, 250.0), SheetMaterialField::biaxial_yield_ratio);
  // Positive but too small for any uniaxial yield at a = 8 (no Yld2000-2d function).
  material.yield.biaxial_yield_ratio = 0.5;
  EXPECT_EQ(field_at_fault(material, 250.0), SheetMaterialField::biaxial_yield_ratio);
  material.yield.biaxial_yield_ratio = 1.0;
  EXPECT_NO_THROW(validate_at(material, 250.0));
}

TEST(SheetMaterial, FlowLawWithoutAFirstYieldIsAnInputError) {
  // K = 1e-300 Pa: eps0 = (A / E)^(1 / (1 - n)) underflows to 0, sigma_y(0) = 0 and the
  // slope n sigma_y / eps0 = 0/0.  The same for n -> 1, where the power 1/(1 - n) is 1e16.
  for (const auto& [k, n] : {std::pair{1e-300, 0.1328}, std::pair{791.59e6, 1.0 - 1e-16}}) {
    SheetMaterial material = hgmf::testing::sheet_material();
    PowerFlowLaw law = hgmf::testing::power_flow_law();
    law.strength_coefficient_Pa = k;
    law.hardening_exponent = n;
    material.flow = FlowCurve::power_law(law);
    EXPECT_FALSE(initial_yield_is_usable(material, 1e-5, 250.0));
    EXPECT_EQ(field_at_fault(material, 250.0), SheetMaterialField::strength_coefficient);
  }
  // A rigid-plastic limit (huge E, eps0 ~ 1e-25) is still usable: finite stress and slope.
  SheetMaterial rigid = hgmf::testing::sheet_material();
  rigid.youngs_modulus_20C_Pa = rigid.youngs_modulus_300C_Pa = 1e30;
  EXPECT_TRUE(initial_yield_is_usable(rigid, 1e-5, 250.0));
  EXPECT_NO_THROW(validate_at(rigid, 250.0));
  EXPECT_NO_THROW(validate_at(hgmf::testing::sheet_material(), 250.0));
}

TEST(SheetMaterial, ExtrapolatedYoungsModulusBelowZeroIsAnInputError) {
  SheetMaterial material = hgmf::testing::sheet_material();
  material.youngs_modulus_300C_Pa = 10e9;  // E(400) = 71 - 61 * 380/280 = -11.8 GPa
  EXPECT_NO_THROW(validate_at(material, 300.0));
  EXPECT_EQ(field_at_fault(material, 400.0), SheetMaterialField::youngs_modulus_300C);
}

}  // namespace
}  // namespace hgmf::material
