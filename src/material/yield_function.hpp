#pragma once
// Which yield function the sheet follows: the choice as the case states it (kind, exponent,
// biaxial yield ratio).  The function itself at a temperature is material/yield_locus.hpp.
namespace hgmf::material {

enum class YieldFunctionKind {
  hill48,   ///< Hill 1948, quadratic (material/hill48.hpp)
  hosford,  ///< Hosford 1979 with normal anisotropy (material/hosford.hpp)
  yld2000,  ///< Barlat et al. 2003 Yld2000-2d, normal-anisotropy form (material/yld2000.hpp)
};

/// No defaults: io builds it from the case (sheet.yield_function, sheet.yield_exponent,
/// sheet.biaxial_yield_ratio; io/sheet_from_case.hpp).
struct YieldFunction {
  YieldFunctionKind kind{};
  /// Exponent a of Hosford and Yld2000-2d (8 for FCC metals such as aluminium: Hosford
  /// 1979, Logan & Hosford 1980; Barlat et al. 2003); ignored by Hill-48.
  double exponent{};
  /// sigma_b / sigma_0, equibiaxial over uniaxial yield stress, of Yld2000-2d: the one
  /// parameter its normal-anisotropy form has beyond r; ignored by the others.
  double biaxial_yield_ratio{};
};

/// "hill48", "hosford" or "yld2000" (the case file's names).
[[nodiscard]] const char* yield_function_name(YieldFunctionKind kind) noexcept;

/// Exponents accepted for Hosford and Yld2000-2d: a >= 2 keeps the function twice
/// differentiable (the return mapping's Newton iteration needs it); above 16 the locus is
/// within 2 % of Tresca's and the iteration needs ever smaller steps near its corners.
inline constexpr double min_yield_exponent = 2.0;
inline constexpr double max_yield_exponent = 16.0;

}  // namespace hgmf::material
