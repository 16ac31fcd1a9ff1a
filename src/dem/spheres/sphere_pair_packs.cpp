#include "dem/spheres/sphere_pair_packs.hpp"

#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "dem/simd.hpp"
#include "dem/spheres/sphere_packs.hpp"

namespace hgmf::dem {

namespace {

using namespace packs;

/// shares[slot[k]] = {force of lane k, torque of lane k} for every lane k.
HGMF_INLINE void store_shares(const Vec3Pack& force, const Vec3Pack& torque,
                              SpherePairList::PartnerShare* const shares,
                              const std::uint32_t* const slot) {
  static_assert(sizeof(SpherePairList::PartnerShare) == 6 * sizeof(double));
#if defined(__AVX512F__) && defined(__AVX512VL__)
  if constexpr (shuffles) {
    // Lane k's six numbers as column k of an 8 x 8 transpose, written by one masked store of
    // six doubles.  (Written through a stack copy of the packs and then copied 48 bytes a
    // lane, the copies' loads waited on the packs' stores.)
    const auto as_pd = [](const SimdDouble& v) { return static_cast<__m512d>(v); };
    __m512d rows[8] = {as_pd(force.x),  as_pd(force.y),  as_pd(force.z),      as_pd(torque.x),
                       as_pd(torque.y), as_pd(torque.z), _mm512_setzero_pd(), _mm512_setzero_pd()};
    transpose_8x8(rows);
    for (std::size_t k = 0; k < width; ++k) {
      _mm512_mask_storeu_pd(&shares[slot[k]].force_on_owner_N.x, 0x3f, rows[k]);
    }
    return;
  }
#endif
  Vec3 forces[width];
  Vec3 torques[width];
  store(force, forces);
  store(torque, torques);
  for (std::size_t k = 0; k < width; ++k) shares[slot[k]] = {forces[k], torques[k]};
}

/// AxialTurn's operator() (meridian.hpp), lane by lane with each lane's cosine and sine.
HGMF_INLINE Vec3Pack turned(const SimdDouble& cos_a, const SimdDouble& sin_a, const Vec3Pack& v) {
  return {cos_a * v.x - sin_a * v.z, v.y, sin_a * v.x + cos_a * v.z};
}

/// The partner as its owner sees it: an entry with turns s sees R(s Theta) of the partner's
/// vectors (sphere_force_stage.cpp); the lanes without turns keep the vectors as they are
/// (a select, not a turn by (1, 0), which could change the sign of a zero).
struct LaneTurns {
  SimdDouble cos_a, sin_a;
  SimdMask any;  ///< turns != 0
};
HGMF_INLINE LaneTurns lane_turns(const PeriodicSector& sector, const std::int8_t* turns) {
  const SimdDouble cos_a([&](const auto k) { return sector.turn(turns[k]).cos_a; });
  const SimdDouble sin_a([&](const auto k) { return sector.turn(turns[k]).sin_a; });
  const SimdDouble count([&](const auto k) { return static_cast<double>(turns[k]); });
  return {cos_a, sin_a, count != 0.0};
}
HGMF_INLINE Vec3Pack seen_by_owner(const LaneTurns& t, const Vec3Pack& v) {
  return select(t.any, turned(t.cos_a, t.sin_a, v), v);
}
/// The partner's torque back in its own frame: R(-s Theta), AxialTurn::inverse's (cos, -sin).
HGMF_INLINE Vec3Pack back_to_partner(const LaneTurns& t, const Vec3Pack& v) {
  return select(t.any, turned(t.cos_a, -t.sin_a, v), v);
}

template <bool with_images>
void evaluate_pack(const SphereContactTable& table, const SphereStore& s, const double dt,
                   const PeriodicSector* const sector, const std::size_t first,
                   SpherePairList& list) {
  const std::uint32_t* const owner = list.owner.data() + first;
  const std::uint32_t* const partner = list.partner.data() + first;
  LaneTurns turns{SimdDouble(1.0), SimdDouble(0.0), SimdDouble(0.0) != 0.0};
  if constexpr (with_images) turns = lane_turns(*sector, list.turns.data() + first);
  const auto partners = [&](const Vec3Pack& v) {
    if constexpr (with_images) return seen_by_owner(turns, v);
    return v;
  };
  // The lanes' contact parameters (linear_pairs[a n + b], a and b the spheres' materials);
  // with one material, the same in every lane.
  std::uint32_t row[width] = {};
  if (table.n_materials > 1) {
    for (std::size_t k = 0; k < width; ++k) {
      row[k] = static_cast<std::uint32_t>(s.material[owner[k]] * table.n_materials +
                                          s.material[partner[k]]);
    }
  }
  const LinearLawPack law = linear_law_pack(table.linear_pairs, row, table.n_materials == 1);

  // The kinematics of sphere_force_stage.cpp's evaluate_pairs.
  // The owners' values through their window (index_window); the partners' gathered.
  const IndexWindow owners = index_window(owner, s.size());
  const SimdDouble ri = gather(owner, owners, s.radius_m);
  const SimdDouble rj = gather(partner, [&](const std::uint32_t p) { return s.radius_m[p]; });
  const Vec3Pack centre_to_centre =
      partners(gather(partner, s.position_m)) - gather(owner, owners, s.position_m);
  const SimdDouble distance2 = dot(centre_to_centre, centre_to_centre);
  const SimdDouble reach = ri + rj;
  const SimdMask touching = distance2 < reach * reach && distance2 != 0.0;
  const SimdDouble distance = sqrt_of(distance2);
  const Vec3Pack normal{centre_to_centre.x / distance, centre_to_centre.y / distance,
                        centre_to_centre.z / distance};
  const SimdDouble overlap = reach - distance;
  const SimdDouble arm_i = ri - 0.5 * overlap;
  const SimdDouble arm_j = rj - 0.5 * overlap;
  const Vec3Pack spin_i = gather(owner, owners, s.angular_velocity_rad_per_s);
  const Vec3Pack spin_j = partners(gather(partner, s.angular_velocity_rad_per_s));
  const Vec3Pack relative =
      (gather(owner, owners, s.velocity_m_per_s) - partners(gather(partner, s.velocity_m_per_s))) +
      cross(scaled(spin_i, arm_i) + scaled(spin_j, arm_j), normal);
  const SimdDouble approach = dot(relative, normal);
  const Vec3Pack tangential = relative - scaled(normal, approach);
  const SimdDouble sqrt_mass(list.sqrt_effective_mass.data() + first, stdx::element_aligned);
  const Vec3Pack shear = rotate_shear(load(list.shear_N.data() + first), normal);

  const LinearResultPack result =
      linear_pfc_pack(law, overlap, normal, approach, tangential, sqrt_mass, shear, dt, touching);
  const Vec3Pack& spring = result.spring;
  const Vec3Pack& force = result.force;
  const SimdDouble& normal_force = result.normal_force;
  const Vec3Pack moment = cross(normal, force);

  // Apart (a lost contact's history ends) or coincident centres: zeros.
  const Vec3Pack zero{};
  const Vec3Pack stored_force = select(touching, force, zero);
  store(select(touching, spring, zero), list.shear_N.data() + first);
  store(stored_force, list.force_N.data() + first);
  dem::select(touching, max_with_zero(normal_force), SimdDouble(0.0))
      .copy_to(list.normal_force_N.data() + first, stdx::element_aligned);
  store(select(touching, scaled(moment, arm_i), zero), list.owner_torque_N_m.data() + first);
  // The partners' shares (sphere_contact_lists.hpp), in their frames: the stored force and
  // the torque turned back, as evaluate_pairs does; each lane to its own slot.
  Vec3Pack partner_force = stored_force;
  Vec3Pack partner_torque = scaled(moment, arm_j);
  if constexpr (with_images) {
    partner_force = back_to_partner(turns, partner_force);
    partner_torque = back_to_partner(turns, partner_torque);
  }
  store_shares(partner_force, select(touching, partner_torque, zero), list.partner_share.data(),
               list.partner_slot.data() + first);
}

#undef HGMF_INLINE

}  // namespace

std::size_t evaluate_linear_sphere_pair_packs(const SphereContactTable& table,
                                              const SphereStore& spheres, const double time_step_s,
                                              const int n_threads, SpherePairList& list,
                                              const PeriodicSector* const sector) {
  const auto n_packs = static_cast<std::int64_t>(list.n_entries() / width);
#pragma omp parallel for schedule(static) num_threads(n_threads)
  for (std::int64_t pack = 0; pack < n_packs; ++pack) {
    const auto first = static_cast<std::size_t>(pack) * width;
    if (sector != nullptr) {
      evaluate_pack<true>(table, spheres, time_step_s, sector, first, list);
    } else {
      evaluate_pack<false>(table, spheres, time_step_s, nullptr, first, list);
    }
  }
  return static_cast<std::size_t>(n_packs) * width;
}

}  // namespace hgmf::dem
