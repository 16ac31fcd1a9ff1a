#pragma once
// The spheres' state listed by id (their indices change at each list rebuild), and a
// bit-for-bit comparison of two such states: what the thread-count determinism tests read.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/spheres/sphere_store.hpp"

namespace hgmf::dem::sphere_testing {

struct StateById {
  std::vector<Vec3> position, velocity, spin;
};

[[nodiscard]] inline StateById state_by_id(const SphereStore& s) {
  StateById state;
  for (std::size_t id = 0; id < s.size(); ++id) {
    const std::uint32_t k = s.index_of_id[id];
    state.position.push_back(s.position_m[k]);
    state.velocity.push_back(s.velocity_m_per_s[k]);
    state.spin.push_back(s.angular_velocity_rad_per_s[k]);
  }
  return state;
}

/// The number of spheres whose position, velocity or spin differ in any bit (operator== on
/// the finite doubles here); the count of spheres in `a` if the sizes differ.
[[nodiscard]] inline std::size_t n_differing(const StateById& a, const StateById& b) {
  if (a.position.size() != b.position.size()) return a.position.size();
  std::size_t differing = 0;
  for (std::size_t p = 0; p < a.position.size(); ++p) {
    differing += !(a.position[p] == b.position[p] && a.velocity[p] == b.velocity[p] &&
                   a.spin[p] == b.spin[p]);
  }
  return differing;
}

}  // namespace hgmf::dem::sphere_testing
