#pragma once
// The particles' state listed by id (their indices change at each list rebuild), and a
// bit-for-bit comparison of two such states: what the thread-count determinism tests of the
// 2D engine (ParticleStore) and of the sphere engine (SphereStore) read.
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "dem/particle_store.hpp"
#include "dem/spheres/sphere_store.hpp"

namespace hgmf::dem::determinism {

template <class Position, class Spin>
struct StateById {
  std::vector<Position> position, velocity;
  std::vector<Spin> spin;
};

/// A disk's spin is a number, a sphere's angular velocity a vector.
[[nodiscard]] inline const std::vector<double>& spins(const ParticleStore& s) {
  return s.spin_rad_per_s;
}
[[nodiscard]] inline const std::vector<Vec3>& spins(const SphereStore& s) {
  return s.angular_velocity_rad_per_s;
}

template <class Store>
[[nodiscard]] auto state_by_id(const Store& s) {
  StateById<typename decltype(s.position_m)::value_type,
            typename std::decay_t<decltype(spins(s))>::value_type>
      state;
  for (std::size_t id = 0; id < s.size(); ++id) {
    const std::size_t k = s.index_of_id[id];
    state.position.push_back(s.position_m[k]);
    state.velocity.push_back(s.velocity_m_per_s[k]);
    state.spin.push_back(spins(s)[k]);
  }
  return state;
}

/// The number of particles whose position, velocity or spin differ in any bit (operator==
/// on the finite doubles here); the count of particles in `a` if the sizes differ.
template <class Position, class Spin>
[[nodiscard]] std::size_t n_differing(const StateById<Position, Spin>& a,
                                      const StateById<Position, Spin>& b) {
  if (a.position.size() != b.position.size()) return a.position.size();
  std::size_t differing = 0;
  for (std::size_t p = 0; p < a.position.size(); ++p) {
    differing += !(a.position[p] == b.position[p] && a.velocity[p] == b.velocity[p] &&
                   a.spin[p] == b.spin[p]);
  }
  return differing;
}

}  // namespace hgmf::dem::determinism
