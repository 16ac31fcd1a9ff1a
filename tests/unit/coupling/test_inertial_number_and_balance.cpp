// The inertial number (coupling/inertial_number.hpp) and the force-balance errors
// (coupling/force_balance.hpp).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "coupling/force_balance.hpp"
#include "coupling/inertial_number.hpp"
#include "coupling/process_model.hpp"

using namespace hgmf::coupling;

TEST(InertialNumber, Formula) {
  // I = 10 1/s x 0.3 mm / sqrt(1 MPa / 2600 kg/m^3) = 3e-3 / 19.61 = 1.53e-4.
  EXPECT_NEAR(inertial_number(10.0, 0.3e-3, 1e6, 2600.0), 3e-3 / std::sqrt(1e6 / 2600.0), 1e-15);
  EXPECT_EQ(inertial_number(0.0, 0.3e-3, 0.0, 2600.0), 0.0);
  EXPECT_EQ(inertial_number(1.0, 0.3e-3, 0.0, 2600.0), std::numeric_limits<double>::infinity());
}

TEST(ForceBalance, Errors) {
  ForceBalance balance;
  balance.punch_N = 100.0;
  balance.bed_weight_N = 1.0;
  balance.bed_on_sheet_N = 90.0;
  balance.chamber_N = 11.0;
  balance.die_N = 80.0;
  balance.holder_N = 5.0;
  EXPECT_DOUBLE_EQ(balance.bed_error(), 0.0);
  EXPECT_DOUBLE_EQ(balance.sheet_error(), 0.05);
  EXPECT_DOUBLE_EQ(balance.total_error(), 0.05);
  balance.slice_punch_N_per_m = 10.0;
  balance.slice_sheet_N_per_m = 8.0;
  balance.slice_chamber_N_per_m = 1.0;
  EXPECT_DOUBLE_EQ(balance.slice_error(), 0.1);
  EXPECT_EQ(ForceBalance{}.total_error(), 0.0);
}

// The accumulator's mean covers every figure of the balance: a field it forgot stayed zero
// in history.csv (the budget's free and backed shares did).  ForceBalance is all doubles,
// so each gets its own value through the bytes.
TEST(ForceAccumulator, MeansEveryFieldOfTheBalance) {
  static_assert(std::is_trivially_copyable_v<ForceBalance> &&
                sizeof(ForceBalance) % sizeof(double) == 0);
  constexpr std::size_t n = sizeof(ForceBalance) / sizeof(double);
  const auto filled = [](const double scale) {
    std::array<double, n> values{};
    for (std::size_t k = 0; k < n; ++k) values[k] = scale * static_cast<double>(k + 1);
    ForceBalance balance;
    std::memcpy(static_cast<void*>(&balance), values.data(), sizeof balance);
    return balance;
  };
  ForceAccumulator accumulator;
  accumulator.add(filled(1.0));
  accumulator.add(filled(3.0));
  const ForceBalance mean = accumulator.mean();
  std::array<double, n> values{};
  std::memcpy(values.data(), &mean, sizeof mean);
  for (std::size_t k = 0; k < n; ++k) EXPECT_DOUBLE_EQ(values[k], 2.0 * double(k + 1)) << k;
}
