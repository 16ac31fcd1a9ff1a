// Vec3's operations, against values worked by hand.
#include <gtest/gtest.h>

#include "core/vec3.hpp"

namespace hgmf {
namespace {

TEST(Vec3, ArithmeticIsComponentWise) {
  const Vec3 a{1.0, -2.0, 3.0};
  const Vec3 b{0.5, 4.0, -1.0};
  EXPECT_EQ(a + b, (Vec3{1.5, 2.0, 2.0}));
  EXPECT_EQ(a - b, (Vec3{0.5, -6.0, 4.0}));
  EXPECT_EQ(-a, (Vec3{-1.0, 2.0, -3.0}));
  EXPECT_EQ(2.0 * a, (Vec3{2.0, -4.0, 6.0}));
  EXPECT_EQ(a * 2.0, 2.0 * a);
  EXPECT_EQ(a / 2.0, (Vec3{0.5, -1.0, 1.5}));
}

TEST(Vec3, DotCrossAndNorm) {
  const Vec3 a{1.0, -2.0, 3.0};
  const Vec3 b{0.5, 4.0, -1.0};
  EXPECT_EQ(dot(a, b), 0.5 - 8.0 - 3.0);
  // Right-handed: x cross y = z, and a x b = (ay bz - az by, az bx - ax bz, ax by - ay bx).
  EXPECT_EQ(cross(Vec3{1, 0, 0}, Vec3{0, 1, 0}), (Vec3{0, 0, 1}));
  EXPECT_EQ(cross(a, b), (Vec3{2.0 - 12.0, 1.5 + 1.0, 4.0 + 1.0}));
  EXPECT_EQ(dot(cross(a, b), a), 0.0);
  EXPECT_EQ(norm2(Vec3{2.0, 3.0, 6.0}), 49.0);
  EXPECT_EQ(norm(Vec3{2.0, 3.0, 6.0}), 7.0);
}

}  // namespace
}  // namespace hgmf
