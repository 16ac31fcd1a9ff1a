// The stop rules of the coupled run (coupling/stop_rules.hpp).
#include <gtest/gtest.h>

#include "coupling/stop_rules.hpp"

using namespace hgmf::coupling;

namespace {
StopLimits limits() {
  StopLimits l;
  l.target_forming_height_m = 0.045;
  l.max_stroke_m = 0.055;
  l.max_punch_force_N = 1.0e5;
  l.stop_at_fracture = true;
  return l;
}
}  // namespace

TEST(StopRules, NothingFiresInsideTheLimits) {
  EXPECT_FALSE(check_stop(limits(), {0.02, 0.03, 5e4, 0.5}).has_value());
}

TEST(StopRules, EachRuleFiresAtItsLimit) {
  EXPECT_EQ(check_stop(limits(), {0.045, 0.03, 5e4, 0.5}), StopReason::forming_height);
  EXPECT_EQ(check_stop(limits(), {0.02, 0.055, 5e4, 0.5}), StopReason::max_stroke);
  EXPECT_EQ(check_stop(limits(), {0.02, 0.03, 1e5, 0.5}), StopReason::max_punch_force);
  EXPECT_EQ(check_stop(limits(), {0.02, 0.03, 5e4, 1.0}), StopReason::fracture);
}

TEST(StopRules, FractureFirstAndOnlyWhenAsked) {
  EXPECT_EQ(check_stop(limits(), {0.05, 0.06, 2e5, 1.2}), StopReason::fracture);
  StopLimits no_fracture = limits();
  no_fracture.stop_at_fracture = false;
  EXPECT_EQ(check_stop(no_fracture, {0.02, 0.03, 5e4, 1.2}), std::nullopt);
  EXPECT_EQ(check_stop(no_fracture, {0.05, 0.06, 2e5, 1.2}), StopReason::forming_height);
}

TEST(StopRules, KeysAndTexts) {
  EXPECT_EQ(stop_reason_key(StopReason::max_punch_force), "max_punch_force");
  EXPECT_FALSE(stop_reason_text(StopReason::fracture).empty());
}

TEST(StopRules, TheBlankDrawnOutOfTheHolderStopsTheRun) {
  StopLimits l = limits();
  l.stop_at_draw_out = true;
  l.holder_inner_radius_m = 0.045;
  // The rim still under the holder: go on; past its inner edge: stop.
  EXPECT_EQ(check_stop(l, {0.02, 0.03, 5e4, 0.5, 0.0451}), std::nullopt);
  EXPECT_EQ(check_stop(l, {0.02, 0.03, 5e4, 0.5, 0.0449}), StopReason::drawn_out);
  // A fracture at the same record comes first; the draw-out before a target reached.
  EXPECT_EQ(check_stop(l, {0.02, 0.03, 5e4, 1.0, 0.0449}), StopReason::fracture);
  EXPECT_EQ(check_stop(l, {0.045, 0.055, 1e5, 0.5, 0.0449}), StopReason::drawn_out);
  // Off, the rim may go on into the chamber.
  l.stop_at_draw_out = false;
  EXPECT_EQ(check_stop(l, {0.02, 0.03, 5e4, 0.5, 0.0449}), std::nullopt);
  EXPECT_EQ(stop_reason_key(StopReason::drawn_out), "drawn_out");
}
