#pragma once
// Checkpoints of a coupled run: the DEM state (particles in their stored order with their
// ids, every wall's vertices and velocity, the contact springs of both neighbour lists),
// the FE sheet state (fe::SheetState) and the run's bookkeeping (RunRecord), as one binary
// string.  The driver takes checkpoints only right after a neighbour-list rebuild that it
// performs at every record point whether or not a checkpoint is written, so a resumed run
// rebuilds the same lists from the same positions, gets its springs back and continues
// bit for bit as the uninterrupted run (tests/verification/coupling).  Written atomically
// by the caller (io/atomic_file.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec2.hpp"
#include "coupling/coupled_run.hpp"
#include "coupling/process_model.hpp"
#include "dem/neighbour_lists.hpp"
#include "fe/sheet_state.hpp"

namespace hgmf::coupling {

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
  std::uint64_t fingerprint = 0;  ///< of the spec: a checkpoint of another case is refused
  double punch_start_y_m = 0.0;
  std::vector<ParticleRecord> particles;
  std::vector<WallRecord> walls;
  std::vector<PairSpring> pair_springs_N_per_m;
  std::vector<WallSpring> wall_springs_N_per_m;
  fe::SheetState sheet;
  RunRecord record;
};

/// A fingerprint of the spec's numbers that shape the model (FNV-1a over them).
[[nodiscard]] std::uint64_t spec_fingerprint(const CoupledSpec& spec);

[[nodiscard]] CheckpointData capture_checkpoint(const CoupledSpec& spec, const ProcessModel& model,
                                                const RunRecord& record);
[[nodiscard]] std::string serialize_checkpoint(const CheckpointData& data);
/// Throws hgmf::InputError when the bytes are not a checkpoint of this format (truncated,
/// wrong magic).
[[nodiscard]] CheckpointData parse_checkpoint(const std::string& bytes);

/// The model of a checkpoint: rebuilt from the spec, with the particles, walls, springs
/// and sheet state put back.  Throws hgmf::InputError when the checkpoint does not belong
/// to the spec.
[[nodiscard]] std::unique_ptr<ProcessModel> restore_model(const CoupledSpec& spec,
                                                          const CheckpointData& data);

}  // namespace hgmf::coupling
