#include "fe/through_thickness.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"

namespace hgmf::fe {
namespace {

TEST(SimpsonRule, SevenPointsHaveTheSimpsonPattern) {
  const ThroughThicknessRule rule = simpson_rule(7);
  ASSERT_EQ(rule.position.size(), 7u);
  EXPECT_DOUBLE_EQ(rule.position.front(), -1.0);
  EXPECT_NEAR(rule.position[3], 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(rule.position.back(), 1.0);
  // (1, 4, 2, 4, 2, 4, 1) h/3 with h = 1/3, halved: 1/18, 4/18, 2/18, ...
  EXPECT_DOUBLE_EQ(rule.weight[0], 1.0 / 18.0);
  EXPECT_DOUBLE_EQ(rule.weight[1], 4.0 / 18.0);
  EXPECT_DOUBLE_EQ(rule.weight[2], 2.0 / 18.0);
}

TEST(SimpsonRule, IntegratesCubicsExactly) {
  // The mean over [-1, 1] of 1, xi, xi^2, xi^3 is 1, 0, 1/3, 0: the membrane force, zero
  // coupling, the bending stiffness t^3/12 and zero, exact for any odd count.
  for (const int n : {3, 5, 7, 9}) {
    const ThroughThicknessRule rule = simpson_rule(n);
    double m0 = 0, m1 = 0, m2 = 0, m3 = 0;
    for (std::size_t k = 0; k < rule.position.size(); ++k) {
      const double xi = rule.position[k];
      m0 += rule.weight[k];
      m1 += rule.weight[k] * xi;
      m2 += rule.weight[k] * xi * xi;
      m3 += rule.weight[k] * xi * xi * xi;
    }
    EXPECT_NEAR(m0, 1.0, 1e-15);
    EXPECT_NEAR(m1, 0.0, 1e-15);
    EXPECT_NEAR(m2, 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(m3, 0.0, 1e-15);
  }
}

TEST(SimpsonRule, RejectsEvenOrTooFewPoints) {
  EXPECT_THROW((void)simpson_rule(6), InputError);
  EXPECT_THROW((void)simpson_rule(1), InputError);
}

}  // namespace
}  // namespace hgmf::fe
