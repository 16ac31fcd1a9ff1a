#pragma once
// The bed as the generation hands it to the run: its particles at rest in the chamber,
// with what the run log says about them.  Generated (build_process_model,
// generate_bed_state) or read from the bed cache (io/bed_cache.hpp), the run's model is
// made from it by the same function (model_from_bed), so a reused bed gives the run a
// generated one would, bit for bit.
//
// The generation happens in a container of its own (docs/bed_cache.md): the chamber's
// side walls straight down to a flat floor at the sheet's upper face, so that it reads
// the chamber's radius, the sheet's thickness and the bed's own keys only.  bed_inputs
// lists exactly those values; their hash (with the cache format and the program's
// version) is the bed's cache key.
#include <cstdint>
#include <string>
#include <vector>

#include <optional>

#include "core/vec2.hpp"
#include "dem/bed_generation.hpp"
#include "dem/particle_store.hpp"
#include "dem/spheres/sphere_system_state.hpp"

namespace hgmf::coupling {

struct CoupledSpec;

/// A particle as the checkpoint and the bed cache store it.
struct ParticleRecord {
  Vec2 position_m;
  Vec2 velocity_m_per_s;
  double spin_rad_per_s = 0.0;
  double radius_m = 0.0;
  dem::ParticleId id = 0;
};

struct BedState {
  std::vector<ParticleRecord> particles;  ///< the slice: in the DEM's stored order, with ids
  /// The sphere sector (bed_geometry = sector): its sphere system as the generation left it,
  /// the punch face placed on its top, captured right after a list rebuild with the contact
  /// springs (sector_model_for_state puts it back); `particles` is then empty.
  std::optional<dem::SphereSystemState> spheres;
  double top_m = 0.0;            ///< the highest particle's top: the punch starts here
  double porosity = 0.0;         ///< over the bed's height (measure_porosity)
  double porosity_spread = 0.0;  ///< standard deviation over 5 height bands
  long settling_steps = 0;       ///< the generation's DEM steps
  bool settled = true;           ///< the generation reached its settling criteria
  /// The under-compaction's stages, their steps and times: a generated bed only (the
  /// cache does not keep it).
  std::optional<dem::BedReport> report;
};

/// The layout of a stored bed (io/bed_cache.cpp); part of the cache key.
/// 2: a kind byte (slice or spheres) before the bed, the sphere system's state for a sector.
inline constexpr std::uint32_t bed_cache_format_version = 2;

/// Every value the bed generation reads, one "name = value" line each; for a sector of
/// spheres (generated in the run's own chamber, sector_model.cpp) also the chamber's lower
/// end (the holder's gap and round, the blank's edge, the core's foot below the cone) and
/// the sheet's face at the mesh's nodes, which its walls' saved state holds (doubles exactly,
/// as the shortest text that reads back to the same number), after a header line with the
/// cache format, the program's version and the SHA-256 of the bed's sources (src/core,
/// src/dem, src/coupling at build time: a build whose bed code differs generates its own
/// beds, since an older one's would not be the same bits).  Nothing else: the tools below the
/// chamber, the sheet's mesh and material, the process and the coupling do not enter.
[[nodiscard]] std::string bed_inputs(const CoupledSpec& spec);

/// FNV-1a 64 of bed_inputs, as 16 hexadecimal digits: the bed's name in the cache.
[[nodiscard]] std::string bed_cache_key(const CoupledSpec& spec);

}  // namespace hgmf::coupling
