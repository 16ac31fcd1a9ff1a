#pragma once
// Checkpoints of a coupled run: the DEM state (particles in their stored order with their
// ids, every active wall's vertices and velocity, the contact springs of both neighbour
// lists), the FE sheet state (fe::SheetState) and the run's bookkeeping (RunRecord), as one
// binary string.  The driver takes checkpoints only right after a neighbour-list rebuild
// that it performs at every record point whether or not a checkpoint is written, so a
// resumed run rebuilds the same lists from the same positions, gets its springs back and
// continues bit for bit as the uninterrupted run (tests/verification/coupling).  Written
// atomically by the caller (io/atomic_file.hpp).
//
// Layout (little-endian, as the machine's doubles): magic "HGMFCKPT", format version
// (u32), flags (u32: 1 = holds a state, 2 = the state is a sphere bed's), the identity
// (fingerprint u64, description string), the state when flagged, then an FNV-1a 64
// checksum (core/fnv1a.hpp) of all the bytes before it.  A slice's state: the punch's start,
// the particles, walls and springs, the sheet, the record.  A sphere bed's (format 7 on):
// the punch's start, its height and speed, the sphere system's state
// (dem/spheres/sphere_state_bytes.hpp, its own layout version inside), the sheet, the
// record.  A checkpoint without a state is written before the bed exists: a
// resume from it generates the (seeded, so identical) bed again.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/vec2.hpp"
#include "coupling/coupled_run.hpp"
#include "coupling/process_model.hpp"
#include "dem/neighbour_lists.hpp"
#include "dem/spheres/sphere_system_state.hpp"
#include "fe/sheet_state.hpp"

namespace hgmf::coupling {

/// The layout of serialize_checkpoint; the caller puts it into the identity's fingerprint.
inline constexpr std::uint32_t checkpoint_format_version = 7;

struct WallRecord {
  std::vector<Vec2> vertices_m;
  std::vector<Vec2> vertex_velocity_m_per_s;
  Vec2 velocity_m_per_s;
};

/// The neighbour lists' spring types, whatever the DEM keeps (a vector or a tangential
/// component).
using PairSpring = decltype(dem::PairList::shear_N_per_m)::value_type;
using WallSpring = decltype(dem::WallContactList::shear_N_per_m)::value_type;

struct CheckpointData {
  CheckpointIdentity identity;
  bool has_state = false;  ///< false: written before the bed was complete
  double punch_start_y_m = 0.0;
  std::vector<ParticleRecord> particles;
  std::vector<WallRecord> walls;  ///< the active walls, in the DEM's order
  std::vector<PairSpring> pair_springs_N_per_m;
  std::vector<WallSpring> wall_springs_N_per_m;
  fe::SheetState sheet;
  RunRecord record;
  /// A sphere bed's state (bed_geometry = sector; then particles, walls and springs are
  /// empty): the spheres, walls and springs, and the punch the bed drives itself.
  std::optional<dem::SphereSystemState> spheres;
  double sphere_punch_y_m = 0.0;
  double sphere_punch_speed_m_per_s = 0.0;
};

/// A checkpoint with the identity only (no state yet).
[[nodiscard]] std::string initial_checkpoint(const CheckpointIdentity& identity);

/// A checkpoint of one bed resumed with the other (restore_model refuses it with this).
inline constexpr const char* checkpoint_bed_mismatch =
    "the checkpoint holds another bed (the planar slice or the sphere sector) than the case "
    "asks for";

[[nodiscard]] CheckpointData capture_checkpoint(const ProcessModel& model, const RunRecord& record,
                                                const CheckpointIdentity& identity);
[[nodiscard]] std::string serialize_checkpoint(const CheckpointData& data);

/// Throws hgmf::InputError when the bytes are not a checkpoint of this format: another
/// file, an older or newer format, a checksum that does not match (damaged), truncated.
[[nodiscard]] CheckpointData parse_checkpoint(const std::string& bytes);

/// The identity alone, with the same checks as parse_checkpoint (the checksum included).
[[nodiscard]] CheckpointIdentity read_checkpoint_identity(const std::string& bytes);

/// The model of a checkpoint with a state: rebuilt from the spec, with the particles,
/// walls, springs and sheet state put back.  Throws hgmf::InputError when the checkpoint
/// does not fit the spec's model (counts, sizes) or holds values no run writes (non-finite
/// numbers, particle ids that are not a permutation, record points out of step).
[[nodiscard]] std::unique_ptr<ProcessModel> restore_model(const CoupledSpec& spec,
                                                          const CheckpointData& data);

}  // namespace hgmf::coupling
