#pragma once
// Carrying the shear springs of wall contacts across a list rebuild, one text for the 2D
// slice (Vec2 springs, WallContactList) and the sphere engine (Vec3 springs, plane and
// revolved walls): an entry is keyed by (particle id, wall, segment), which survives the
// reordering of the particles; a spring found under the same key in the old list is copied.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "dem/particle_store.hpp"

namespace hgmf::dem {

struct WallSpringKey {
  ParticleId id;
  std::uint32_t wall, segment;
};

/// old_key(e) and new_key(e) give the key of entry e of the old and the new list.  Springs
/// equal to zero are no history (the new entry keeps its zero).
template <class Vec, class OldKey, class NewKey>
void carry_wall_springs(const OldKey& old_key, const std::span<const Vec> old_springs,
                        const NewKey& new_key, const std::span<Vec> new_springs) {
  struct Spring {
    WallSpringKey key;
    Vec shear;
  };
  const auto less = [](const WallSpringKey& a, const WallSpringKey& b) {
    if (a.id != b.id) return a.id < b.id;
    if (a.wall != b.wall) return a.wall < b.wall;
    return a.segment < b.segment;
  };
  std::vector<Spring> springs;
  for (std::size_t e = 0; e < old_springs.size(); ++e) {
    if (old_springs[e] == Vec{}) continue;
    springs.push_back({old_key(e), old_springs[e]});
  }
  if (springs.empty()) return;
  std::sort(springs.begin(), springs.end(),
            [&](const Spring& a, const Spring& b) { return less(a.key, b.key); });
  for (std::size_t e = 0; e < new_springs.size(); ++e) {
    const WallSpringKey probe = new_key(e);
    const auto found = std::lower_bound(
        springs.begin(), springs.end(), probe,
        [&](const Spring& spring, const WallSpringKey& key) { return less(spring.key, key); });
    if (found != springs.end() && !less(probe, found->key)) new_springs[e] = found->shear;
  }
}

}  // namespace hgmf::dem
