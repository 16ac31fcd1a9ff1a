#include "core/units.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/constants.hpp"

namespace hgmf::units {
namespace {

TEST(Units, LengthsConvertToMetres) {
  EXPECT_DOUBLE_EQ(parse_as("80 mm", "m"), 0.080);
  EXPECT_DOUBLE_EQ(parse_as("1.5 cm", "m"), 0.015);
  EXPECT_DOUBLE_EQ(parse_as("117 um", "m"), 117e-6);
}

TEST(Units, DecimalInputsGiveTheNearestDouble) {
  EXPECT_EQ(parse_as("0.117 mm", "m"), 0.000117);
  EXPECT_EQ(parse_as("1e+2 mm", "m"), 0.1);
  EXPECT_EQ(parse_as("2.5E-1 mm", "m"), 0.00025);
  EXPECT_EQ(parse_as("791.59 MPa", "Pa"), 791.59e6);
}

TEST(Units, TheUnitMayFollowTheNumberWithoutASpace) {
  EXPECT_EQ(parse_as("1.0mm", "m"), parse_as("1.0 mm", "m"));
  EXPECT_EQ(parse_as("250degC", "degC"), 250.0);
  EXPECT_EQ(parse_as("0.5e-3m", "m"), 0.5e-3);
  EXPECT_EQ(parse_as("2.5e8N/m^2", "Pa"), 2.5e8);
  EXPECT_EQ(parse_as("0.117mm", "m"), 0.000117);  // the same nearest double as with a space
  EXPECT_DOUBLE_EQ(parse_as("523.15K", "degC"), 250.0);
  EXPECT_DOUBLE_EQ(parse_as("5%", ""), 0.05);
  EXPECT_THROW((void)parse_as("1em", "m"), std::invalid_argument);  // 1 and the unknown "em"
}

TEST(Units, CompoundUnits) {
  EXPECT_DOUBLE_EQ(parse_as("2.5e8 N/m^2", "Pa"), 2.5e8);
  EXPECT_DOUBLE_EQ(parse_as("250 MPa", "N/m^2"), 2.5e8);
  EXPECT_DOUBLE_EQ(parse_as("2.6 g/cm^3", "kg/m^3"), 2600.0);
  EXPECT_DOUBLE_EQ(parse_as("60 mm/min", "m/s"), 1e-3);
  EXPECT_DOUBLE_EQ(parse_as("9.81 m/s^2", "m/s^2"), 9.81);
  EXPECT_DOUBLE_EQ(parse_as("1e-5 1/s", "1/s"), 1e-5);
  EXPECT_DOUBLE_EQ(parse_as("1 kN*m", "N*m"), 1e3);
  EXPECT_DOUBLE_EQ(parse_as("3 W/(m*K)", "kg*m/s^3/degC"), 3.0);
}

TEST(Units, TemperaturesAreCelsiusInside) {
  EXPECT_DOUBLE_EQ(parse_as("250 degC", "degC"), 250.0);
  EXPECT_NEAR(parse_as("523.15 K", "degC"), 250.0, 1e-12);
  // An interval inside a compound has no offset.
  EXPECT_DOUBLE_EQ(parse_as("0.0017 1/K", "1/degC"), 0.0017);
}

TEST(Units, AnglesNeedAUnit) {
  EXPECT_DOUBLE_EQ(parse_as("15 deg", "rad"), 15.0 * pi / 180.0);
  EXPECT_THROW((void)parse_as("15", "rad"), std::invalid_argument);
}

TEST(Units, PlainNumbersAreDimensionless) {
  EXPECT_DOUBLE_EQ(parse_as("0.08", ""), 0.08);
  EXPECT_DOUBLE_EQ(parse_as("5 %", ""), 0.05);
  EXPECT_DOUBLE_EQ(parse_as("-0.5", ""), -0.5);
}

TEST(Units, ErrorsSayWhatWasExpected) {
  EXPECT_THROW((void)parse_as("80", "m"), std::invalid_argument);          // missing unit
  EXPECT_THROW((void)parse_as("80 s", "m"), std::invalid_argument);        // wrong unit
  EXPECT_THROW((void)parse_as("80 furlong", "m"), std::invalid_argument);  // unknown unit
  EXPECT_THROW((void)parse_as("eighty mm", "m"), std::invalid_argument);   // not a number
  EXPECT_THROW((void)parse_as("0.51/s", "1/s"), std::invalid_argument);    // "1/s" needs a space
  EXPECT_THROW((void)parse_as("1.2.3 mm", "m"), std::invalid_argument);
  EXPECT_THROW((void)parse_as("1 m^x", "m"), std::invalid_argument);
  EXPECT_THROW((void)parse_as("1 (m", "m"), std::invalid_argument);
  EXPECT_THROW((void)parse_as("", "m"), std::invalid_argument);
  try {
    (void)parse_as("80", "m");
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("expected a quantity in m"), std::string::npos);
  }
}

}  // namespace
}  // namespace hgmf::units
