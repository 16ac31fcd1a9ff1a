#include "fe/through_thickness.hpp"

#include <string>

#include "core/errors.hpp"

namespace hgmf::fe {

ThroughThicknessRule simpson_rule(const int n_points) {
  if (n_points < 3 || n_points % 2 == 0) {
    throw InputError("through-thickness points must be an odd number >= 3, got " +
                     std::to_string(n_points));
  }
  ThroughThicknessRule rule;
  const auto n = static_cast<std::size_t>(n_points);
  rule.position.resize(n);
  rule.weight.resize(n);
  const double spacing = 2.0 / static_cast<double>(n_points - 1);
  for (std::size_t k = 0; k < n; ++k) {
    rule.position[k] = -1.0 + spacing * static_cast<double>(k);
    // Simpson's 1-4-2-4-...-4-1 pattern times spacing/3 integrates over [-1, 1] (length
    // 2); halve it so that the weights average rather than integrate.
    const double pattern = (k == 0 || k == n - 1) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
    rule.weight[k] = 0.5 * pattern * spacing / 3.0;
  }
  return rule;
}

}  // namespace hgmf::fe
