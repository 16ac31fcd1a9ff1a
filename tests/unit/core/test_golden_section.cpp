#include "core/golden_section.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hgmf {
namespace {

TEST(GoldenSection, FindsTheMinimumOfAParabolaToTheTolerance) {
  int n_evaluations = 0;
  const auto parabola = [&](const double x) {
    ++n_evaluations;
    return (x - 1.3) * (x - 1.3);
  };
  const auto less = [](const double a, const double b) { return a < b; };
  const auto result = golden_section_minimum(parabola, less, 0.0, 4.0, 1e-8, 200);
  // The final bracket is narrower than 1e-8 and holds the minimum.
  EXPECT_NEAR(result.x, 1.3, 1e-8);
  EXPECT_NEAR(result.value, 0.0, 1e-15);
  // Bracket 4 -> 1e-8 at 0.618 per step: ceil(ln(4e8) / ln(1/0.618)) = 42 steps + 2 starts.
  EXPECT_EQ(n_evaluations, 44);
}

TEST(GoldenSection, StepCapEndsATinyTolerance) {
  int n_evaluations = 0;
  const auto result = golden_section_minimum(
      [&](const double x) {
        ++n_evaluations;
        return std::cos(x);
      },
      [](const double a, const double b) { return a < b; }, 2.0, 4.0, 0.0, 30);
  EXPECT_EQ(n_evaluations, 32);
  // After 30 steps the bracket is 2 * 0.618^30 = 1.1e-6 wide around pi.
  EXPECT_NEAR(result.x, 3.141592653589793, 2e-6);
}

TEST(GoldenSection, KeepsTheResultsOfAnyType) {
  struct Evaluation {
    double position;
    double cost;
  };
  const auto result = golden_section_minimum(
      [](const double x) {
        return Evaluation{x, std::abs(x - 0.25)};
      },
      [](const Evaluation& a, const Evaluation& b) { return a.cost < b.cost; }, 0.0, 1.0, 1e-6,
      100);
  EXPECT_DOUBLE_EQ(result.value.position, result.x);
  EXPECT_NEAR(result.x, 0.25, 1e-6);
}

}  // namespace
}  // namespace hgmf
