// Robustness of the unit parser: random and adversarial quantity strings give either a
// finite value or std::invalid_argument (the documented contract of this pure parser),
// never another exception, a crash, undefined behaviour (run under UBSan too) or a
// non-finite value.  Seeded; a minimum number of trials, then
// more within the time budget (HGMF_FUZZ_SECONDS, fuzz_budget.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

#include "core/units.hpp"
#include "fuzz_budget.hpp"

namespace hgmf::units {
namespace {

/// Runs one parse; fails the test on anything but a finite value or invalid_argument.
template <class Parse>
void expect_finite_or_invalid(const std::string& text, const Parse& parse) {
  try {
    const double value = parse(text);
    EXPECT_TRUE(std::isfinite(value)) << "'" << text << "' gave " << value;
  } catch (const std::invalid_argument&) {
    // the documented outcome for bad text
  } catch (const std::exception& error) {
    ADD_FAILURE() << "'" << text << "' threw " << typeid(error).name() << ": " << error.what();
  }
}

void check_text(const std::string& text) {
  expect_finite_or_invalid(text, [](const std::string& t) { return parse_quantity(t).value; });
  for (const char* unit : {"m", "Pa", "degC", "1/s", "rad", "kg/m^3", ""})
    expect_finite_or_invalid(text, [unit](const std::string& t) { return parse_as(t, unit); });
}

const std::vector<std::string> kPieces{"0",       "1",        "-0",          "+",
                                       "-",       "80",       "1e400",       "1e-400",
                                       "1e308",   "4.9e-324", "nan",         "inf",
                                       "-inf",    ".",        "e",           "E+",
                                       " ",       "  ",       "\t",          "mm",
                                       "m",       "MPa",      "GPa",         "N",
                                       "/",       "*",        "^",           "^2",
                                       "^-3",     "^999",     "^256",        "^128",
                                       "(",       ")",        "%",           "degC",
                                       "K",       "deg",      "rad",         "1/s",
                                       "µ",       "\xC2",     "\xFF",        "\x80",
                                       "min",     "h",        "bar",         "kN*m",
                                       "W/(m*K)", "g/cm^3",   "^2147483647", "^-2147483648",
                                       "1/",      "1"};

TEST(UnitsFuzz, RandomConcatenationsOfTokens) {
  std::mt19937 random(20261212);
  std::uniform_int_distribution<std::size_t> pick(0, kPieces.size() - 1);
  std::uniform_int_distribution<int> length(1, 8);
  for (test::FuzzBudget budget(4000); budget.next();) {
    std::string text;
    const int n = length(random);
    for (int i = 0; i < n; ++i) text += kPieces[pick(random)];
    check_text(text);
  }
}

TEST(UnitsFuzz, RandomBytes) {
  std::mt19937 random(7);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> length(0, 24);
  for (test::FuzzBudget budget(3000); budget.next();) {
    const long trial = budget.trial();
    std::string text = trial % 2 == 0 ? "1.5 " : "";
    const int n = length(random);
    for (int i = 0; i < n; ++i) text += static_cast<char>(byte(random));
    check_text(text);
  }
}

// Regressions: each of these was accepted or misbehaved before.
TEST(UnitsFuzz, OverflowAfterConversionIsAnError) {
  // 1e308 is a finite double, but 1e308 GPa = 1e317 Pa is not: it used to come back as inf.
  EXPECT_THROW((void)parse_as("1e308 GPa", "Pa"), std::invalid_argument);
  EXPECT_THROW((void)parse_as("1e300 km^3", "m^3"), std::invalid_argument);
  EXPECT_THROW((void)parse_quantity("1e-300 nm^10"), std::invalid_argument);  // underflow to 0
  EXPECT_DOUBLE_EQ(parse_as("0 nm^10", "m^10"), 0.0);                         // 0 is fine
  EXPECT_DOUBLE_EQ(parse_as("1e300 mm", "m"), 1e297);
}

TEST(UnitsFuzz, HugePowersAreErrorsNotWrappedDimensions) {
  // The exponents of a dimension are small integers: m^256 used to wrap around to a
  // dimensionless unit, and m^2147483647 overflowed an int (undefined behaviour).
  EXPECT_THROW((void)parse_as("5 m^256", ""), std::invalid_argument);
  EXPECT_THROW((void)parse_quantity("5 m^2147483647"), std::invalid_argument);
  EXPECT_THROW((void)parse_quantity("5 m^-2147483648"), std::invalid_argument);
  EXPECT_THROW((void)parse_quantity("5 (m^100)^100"), std::invalid_argument);
  EXPECT_THROW((void)parse_quantity("5 m*m*m*m*m*m*m*m*m*m*m*m*m*m*m*m*m*m*m*m*m*m*m*m*m*m*m*m*"
                                    "m*m*m*m*m*m*m*m*m*m*m*m"),
               std::invalid_argument);
  EXPECT_DOUBLE_EQ(parse_as("2 m^3", "m^3"), 2.0);
}

TEST(UnitsFuzz, DeepParenthesesAreAnErrorNotAStackOverflow) {
  const std::string deep = "1 " + std::string(100000, '(') + "m" + std::string(100000, ')');
  EXPECT_THROW((void)parse_quantity(deep), std::invalid_argument);
  EXPECT_DOUBLE_EQ(parse_as("1 ((m))", "m"), 1.0);
}

TEST(UnitsFuzz, OutOfRangeNumbersSaySo) {
  try {
    (void)parse_as("1e400 mm", "m");
    ADD_FAILURE() << "1e400 mm accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("out of range"), std::string::npos) << error.what();
  }
  EXPECT_THROW((void)parse_as("nan mm", "m"), std::invalid_argument);
  EXPECT_THROW((void)parse_as("-inf mm", "m"), std::invalid_argument);
  EXPECT_EQ(parse_as("-0 mm", "m"), 0.0);
}

}  // namespace
}  // namespace hgmf::units
