// The full section's polylines are made from the half section's by one function
// (coupling/process_model.hpp: across_section).
#include <gtest/gtest.h>

#include <vector>

#include "coupling/process_model.hpp"

using namespace hgmf;
using namespace hgmf::coupling;

TEST(AcrossSection, HalfSectionIsThePolylineItself) {
  const std::vector<Vec2> half{{0.0, 1.0}, {0.5, 1.1}, {2.0, 0.9}};
  std::vector<Vec2> whole{{9.0, 9.0}};  // cleared first
  across_section(SliceSection::half, half, whole);
  EXPECT_EQ(whole, half);
}

// Mirror image walked towards the axis, then the half itself: one vertex on the axis, the
// wall runs in +x over the whole width (so segment normals keep one orientation), and
// vertex axis + k and axis - k are mirror images.
TEST(AcrossSection, FullSectionMirrorsThroughTheAxisSharingTheAxisVertex) {
  const std::vector<Vec2> half{{0.0, 1.0}, {0.5, 1.1}, {2.0, 0.9}};
  std::vector<Vec2> whole;
  across_section(SliceSection::full, half, whole);
  ASSERT_EQ(whole.size(), 2 * half.size() - 1);
  const std::size_t axis = half.size() - 1;
  for (std::size_t k = 0; k < half.size(); ++k) {
    EXPECT_EQ(whole[axis + k], half[k]);
    EXPECT_EQ(whole[axis - k], (Vec2{-half[k].x, half[k].y}));
  }
  for (std::size_t k = 0; k + 1 < whole.size(); ++k) EXPECT_LT(whole[k].x, whole[k + 1].x);
}
