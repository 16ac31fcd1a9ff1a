#pragma once
// Golden-section search for the minimum of a unimodal function on an interval (Kiefer 1953;
// Press et al., Numerical Recipes, section 10.2): each step shrinks the bracket by
// 1/phi = 0.618 with one new evaluation.  Used by the M-K groove-angle search and by the
// DEM stiffness calibration.
#include <cstddef>
#include <utility>

namespace hgmf {

/// The abscissa and the evaluation of the better of the last two interior points.
template <class Result>
struct GoldenSectionMinimum {
  double x;
  Result value;
};

/// Minimises `evaluate` (any result type) on [low, high], ordering results by `less`, until
/// the bracket is narrower than `tolerance` or after `max_steps` steps (the cap also ends a
/// tolerance below the bracket's rounding).
template <class Evaluate, class Less>
[[nodiscard]] auto golden_section_minimum(Evaluate&& evaluate, Less&& less, double low, double high,
                                          const double tolerance, const std::size_t max_steps) {
  constexpr double inverse_golden = 0.6180339887498949;  // (sqrt(5) - 1) / 2
  double x1 = high - inverse_golden * (high - low);
  double x2 = low + inverse_golden * (high - low);
  auto f1 = evaluate(x1);
  auto f2 = evaluate(x2);
  for (std::size_t step = 0; step < max_steps && high - low > tolerance; ++step) {
    if (less(f1, f2)) {
      high = x2;
      x2 = x1;
      f2 = std::move(f1);
      x1 = high - inverse_golden * (high - low);
      f1 = evaluate(x1);
    } else {
      low = x1;
      x1 = x2;
      f1 = std::move(f2);
      x2 = low + inverse_golden * (high - low);
      f2 = evaluate(x2);
    }
  }
  using Result = decltype(f1);
  return less(f1, f2) ? GoldenSectionMinimum<Result>{x1, std::move(f1)}
                      : GoldenSectionMinimum<Result>{x2, std::move(f2)};
}

}  // namespace hgmf
