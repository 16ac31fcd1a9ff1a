#include "material/hosford.hpp"

#include <cmath>

namespace hgmf::material {

NonQuadraticLocus hosford_locus(const double r_value, const double exponent) noexcept {
  // s1 - s2 = 2R, s1 = S + R, s2 = S - R.
  return NonQuadraticLocus({{{r_value, 0.0, 2.0}, {1.0, 1.0, 1.0}, {1.0, 1.0, -1.0}}},
                           1.0 + r_value, exponent);
}

double hosford_equivalent_stress(const PlaneStress& s, const double r_value,
                                 const double exponent) noexcept {
  const double mean = 0.5 * (s.s11_Pa + s.s22_Pa);
  const double radius = std::hypot(0.5 * (s.s11_Pa - s.s22_Pa), s.s12_Pa);
  const double s1 = mean + radius;
  const double s2 = mean - radius;
  const double sum = r_value * std::pow(std::abs(s1 - s2), exponent) +
                     std::pow(std::abs(s1), exponent) + std::pow(std::abs(s2), exponent);
  return std::pow(sum / (1.0 + r_value), 1.0 / exponent);
}

}  // namespace hgmf::material
