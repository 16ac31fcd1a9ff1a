// The part's limit from a run's record (coupling/part_limit.hpp): the fracture's height,
// zone and strain path when one was predicted, else the height reached as a lower bound
// and what stopped the run.
#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

#include "coupling/part_limit.hpp"

namespace hgmf::coupling {
namespace {

CoupledSpec spec_with_target(const double target_m, const double cone_depth_m) {
  CoupledSpec spec;
  spec.process.limits.target_forming_height_m = target_m;
  spec.tooling.cone_depth_m = cone_depth_m;
  return spec;
}

RunRecord stopped_at(const double height_m, const std::string& reason) {
  RunRecord record;
  HistoryRow row;
  row.forming_height_m = height_m;
  record.history.push_back(row);
  record.stop_reason = reason;
  return record;
}

TEST(PartLimit, AFractureSetsTheLimitWhereverTheRunStopped) {
  RunRecord record = stopped_at(0.040, "max_stroke");  // run on past the fracture
  record.fracture = {true, 0.031, 0.034, 0.012, "bottom", 0.20, 0.18};
  const PartLimit limit = part_limit(record, spec_with_target(0.07, 0.07));
  EXPECT_EQ(limit.limited_by, "fracture");
  EXPECT_FALSE(limit.lower_bound);
  EXPECT_DOUBLE_EQ(limit.forming_height_m, 0.031);
  EXPECT_EQ(limit.zone, "bottom");
  EXPECT_DOUBLE_EQ(limit.initial_radius_m, 0.012);
  EXPECT_DOUBLE_EQ(limit.strain_ratio, 0.9);
  EXPECT_EQ(limit.strain_path, "equibiaxial stretching");
}

TEST(PartLimit, WithoutFractureTheHeightReachedIsALowerBound) {
  for (const auto& [reason, target_m, expected] :
       std::vector<std::tuple<std::string, double, std::string>>{
           {"forming_height", 0.07, "cone_depth"},  // the target is the die's depth
           {"forming_height", 0.045, "forming_height"},
           {"max_punch_force", 0.07, "max_punch_force"},
           {"max_stroke", 0.07, "max_stroke"}}) {
    const PartLimit limit = part_limit(stopped_at(0.044, reason), spec_with_target(target_m, 0.07));
    EXPECT_EQ(limit.limited_by, expected) << reason;
    EXPECT_TRUE(limit.lower_bound);
    EXPECT_DOUBLE_EQ(limit.forming_height_m, 0.044);
    EXPECT_TRUE(limit.zone.empty());
  }
}

TEST(PartLimit, ABlankDrawnOutOfTheHolderIsTheLimitAtTheRim) {
  CoupledSpec spec = spec_with_target(0.07, 0.07);
  spec.tooling.blank_diameter_m = 0.125;
  const PartLimit limit = part_limit(stopped_at(0.0457, "drawn_out"), spec);
  EXPECT_EQ(limit.limited_by, "drawn_out");
  EXPECT_FALSE(limit.lower_bound);
  EXPECT_DOUBLE_EQ(limit.forming_height_m, 0.0457);
  EXPECT_EQ(limit.zone, "flange");
  EXPECT_DOUBLE_EQ(limit.initial_radius_m, 0.0625);
  // A fracture before the draw-out is the limit, as anywhere else.
  RunRecord torn = stopped_at(0.0457, "drawn_out");
  torn.fracture = {true, 0.040, 0.042, 0.028, "cone", 0.01, 0.2};
  EXPECT_EQ(part_limit(torn, spec).limited_by, "fracture");
}

TEST(PartLimit, StrainPathsByTheirRatio) {
  EXPECT_EQ(strain_path_name(1.0), "equibiaxial stretching");
  EXPECT_EQ(strain_path_name(0.5), "biaxial stretching");
  EXPECT_EQ(strain_path_name(0.0), "near plane strain");
  EXPECT_EQ(strain_path_name(-0.5), "drawing");
  EXPECT_EQ(strain_path_name(-1.0), "uniaxial tension or deeper drawing");
}

}  // namespace
}  // namespace hgmf::coupling
