#pragma once
// FNV-1a, 64 bits (Fowler, Noll and Vo; the parameters of the IETF draft
// draft-eastlake-fnv): the fingerprint of a case and the checksum of a checkpoint.  Each
// step h -> (h xor byte) * prime is a bijection of the 64-bit state for a fixed byte (the
// prime is odd), so two inputs of the same length that differ in one byte always hash
// differently: any single damaged byte of a checkpoint is detected, not only most.
#include <cstdint>
#include <string_view>

namespace hgmf {

inline constexpr std::uint64_t fnv1a_offset_basis = 0xCBF29CE484222325ULL;

/// Continues a hash over `bytes` (start from fnv1a_offset_basis).
[[nodiscard]] constexpr std::uint64_t fnv1a(const std::string_view bytes,
                                            std::uint64_t hash = fnv1a_offset_basis) noexcept {
  constexpr std::uint64_t prime = 0x100000001B3ULL;
  for (const char c : bytes) {
    hash ^= static_cast<std::uint8_t>(c);
    hash *= prime;
  }
  return hash;
}

}  // namespace hgmf
