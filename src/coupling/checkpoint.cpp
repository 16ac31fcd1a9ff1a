#include "coupling/checkpoint.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <type_traits>

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/byte_stream.hpp"
#include "core/errors.hpp"
#include "core/fnv1a.hpp"
#include "dem/spheres/sphere_state_bytes.hpp"

namespace hgmf::coupling {

namespace {

// Formats 1 to 3 had the magic "HGMFCKP<n>" and no checksum; from 4 on the magic is fixed
// and the version follows it.
constexpr char magic[8] = {'H', 'G', 'M', 'F', 'C', 'K', 'P', 'T'};
constexpr char old_magic_prefix[7] = {'H', 'G', 'M', 'F', 'C', 'K', 'P'};
constexpr std::uint32_t flag_has_state = 1U;
constexpr std::uint32_t flag_sphere_bed = 2U;
constexpr std::size_t checksum_bytes = sizeof(std::uint64_t);

using Writer = ByteWriter;
using Reader = ByteReader;

/// The sheet state's arrays in the checkpoint's order: written, read and checked from this
/// one list, so that a new field cannot be saved without being checked, or the reverse.
template <class State>
auto sheet_arrays(State& s) {
  return std::array{&s.r_m,
                    &s.z_m,
                    &s.rotation_rad,
                    &s.velocity_r_m_per_s,
                    &s.velocity_z_m_per_s,
                    &s.angular_velocity_rad_per_s,
                    &s.internal_force_r_N,
                    &s.internal_force_z_N,
                    &s.internal_moment_N_m,
                    &s.thickness_m,
                    &s.transverse_shear_N_per_m,
                    &s.length_m,
                    &s.mid_radius_m,
                    &s.angle_rad,
                    &s.stress_meridional_Pa,
                    &s.stress_hoop_Pa,
                    &s.stress_shear_Pa,
                    &s.eq_plastic_strain,
                    &s.friction_force_N,
                    &s.restraint_force_N};
}

/// A saved stage row's numbers in the checkpoint's order (written and read from this list).
template <class Row>
auto sheet_row_numbers(Row& row) {
  return std::array{&row.initial_radius_m,
                    &row.r_m,
                    &row.z_m,
                    &row.arc_m,
                    &row.thickness_m,
                    &row.major_strain,
                    &row.minor_strain,
                    &row.eq_plastic_strain,
                    &row.flc_ratio,
                    &row.wrinkle_height_m,
                    &row.through_thickness_stress_Pa};
}

void write_sheet(Writer& out, const fe::SheetState& s) {
  out.pod(s.time_s);
  out.pod(s.previous_step_s);
  for (const auto* v : sheet_arrays(s)) out.vec(*v);
  out.pod(s.energy);
}

fe::SheetState read_sheet(Reader& in) {
  fe::SheetState s;
  s.time_s = in.pod<double>();
  s.previous_step_s = in.pod<double>();
  for (auto* v : sheet_arrays(s)) *v = in.vec<double>();
  s.energy = in.pod<fe::EnergyAccount>();
  return s;
}

void write_record(Writer& out, const RunRecord& r) {
  for (const double value :
       {r.stroke_m, r.next_record_m, r.next_stage_m, r.last_increment_strain_rate_per_s,
        r.dem_seconds, r.fe_seconds, r.other_seconds, r.bed_seconds, r.punch_force_max_N,
        r.max_inertial_number, r.max_balance_error, r.max_kinetic_to_internal, r.porosity,
        r.porosity_spread}) {
    out.pod(value);
  }
  out.pod(static_cast<std::int64_t>(r.dem_steps));
  out.pod(static_cast<std::int64_t>(r.fe_steps));
  out.pod(static_cast<std::int64_t>(r.n_increments));
  out.pod(static_cast<std::uint8_t>(r.fracture.predicted));
  out.pod(r.fracture.forming_height_m);
  out.pod(r.fracture.stroke_m);
  out.pod(r.fracture.initial_radius_m);
  out.str(r.fracture.zone);
  out.pod(r.fracture.major_strain);
  out.pod(r.fracture.minor_strain);
  out.pod(static_cast<std::uint8_t>(r.wrinkling.predicted));
  out.pod(r.wrinkling.forming_height_m);
  out.pod(r.wrinkling.stroke_m);
  out.pod(static_cast<std::int64_t>(r.wrinkling.waves));
  out.pod(r.wrinkle_height_max_m);
  out.str(r.stop_reason);
  out.vec(r.history);
  out.pod(static_cast<std::uint64_t>(r.stages.size()));
  for (const Stage& stage : r.stages) {
    out.pod(static_cast<std::int64_t>(stage.index));
    out.pod(stage.stroke_m);
    out.pod(stage.forming_height_m);
    out.vec(stage.pressure);
    out.pod(static_cast<std::uint64_t>(stage.sheet.size()));
    for (const SheetRow& row : stage.sheet) {
      for (const double* value : sheet_row_numbers(row)) out.pod(*value);
      out.str(row.zone);
    }
  }
}

RunRecord read_record(Reader& in) {
  RunRecord r;
  for (double* value :
       {&r.stroke_m, &r.next_record_m, &r.next_stage_m, &r.last_increment_strain_rate_per_s,
        &r.dem_seconds, &r.fe_seconds, &r.other_seconds, &r.bed_seconds, &r.punch_force_max_N,
        &r.max_inertial_number, &r.max_balance_error, &r.max_kinetic_to_internal, &r.porosity,
        &r.porosity_spread}) {
    *value = in.pod<double>();
  }
  r.dem_steps = static_cast<long>(in.pod<std::int64_t>());
  r.fe_steps = static_cast<long>(in.pod<std::int64_t>());
  r.n_increments = static_cast<int>(in.pod<std::int64_t>());
  r.fracture.predicted = in.pod<std::uint8_t>() != 0;
  r.fracture.forming_height_m = in.pod<double>();
  r.fracture.stroke_m = in.pod<double>();
  r.fracture.initial_radius_m = in.pod<double>();
  r.fracture.zone = in.str();
  r.fracture.major_strain = in.pod<double>();
  r.fracture.minor_strain = in.pod<double>();
  r.wrinkling.predicted = in.pod<std::uint8_t>() != 0;
  r.wrinkling.forming_height_m = in.pod<double>();
  r.wrinkling.stroke_m = in.pod<double>();
  r.wrinkling.waves = static_cast<int>(in.pod<std::int64_t>());
  r.wrinkle_height_max_m = in.pod<double>();
  r.stop_reason = in.str();
  r.history = in.vec<HistoryRow>();
  const auto n_stages = in.pod<std::uint64_t>();
  for (std::uint64_t s = 0; s < n_stages; ++s) {
    Stage stage;
    stage.index = static_cast<int>(in.pod<std::int64_t>());
    stage.stroke_m = in.pod<double>();
    stage.forming_height_m = in.pod<double>();
    stage.pressure = in.vec<PressurePoint>();
    const auto n_rows = in.pod<std::uint64_t>();
    for (std::uint64_t k = 0; k < n_rows; ++k) {
      SheetRow row;
      for (double* value : sheet_row_numbers(row)) *value = in.pod<double>();
      row.zone = in.str();
      stage.sheet.push_back(std::move(row));
    }
    r.stages.push_back(std::move(stage));
  }
  return r;
}

/// The checks of the bytes common to parse_checkpoint and read_checkpoint_identity: the
/// magic, the format, the checksum.  Returns the flags.
std::uint32_t check_envelope(const std::string& bytes) {
  if (bytes.size() >= sizeof magic && std::memcmp(bytes.data(), magic, sizeof magic) != 0) {
    if (std::memcmp(bytes.data(), old_magic_prefix, sizeof old_magic_prefix) == 0) {
      throw InputError(fmt::format(
          "the checkpoint is of an older hgmf (format {}, this one reads format {}); it cannot "
          "be resumed",
          bytes[sizeof old_magic_prefix], checkpoint_format_version));
    }
    throw InputError("the file is not an hgmf checkpoint");
  }
  constexpr std::size_t smallest =
      sizeof magic + 2 * sizeof(std::uint32_t) + 2 * sizeof(std::uint64_t) + checksum_bytes;
  if (bytes.size() < smallest) {
    throw InputError(fmt::format("the checkpoint is truncated ({} bytes)", bytes.size()));
  }
  std::uint32_t version = 0;
  std::memcpy(&version, bytes.data() + sizeof magic, sizeof version);
  if (version != checkpoint_format_version) {
    throw InputError(fmt::format(
        "the checkpoint is of format {}, this hgmf reads format {}; it cannot be resumed", version,
        checkpoint_format_version));
  }
  const std::string_view content(bytes.data(), bytes.size() - checksum_bytes);
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + content.size(), checksum_bytes);
  if (fnv1a(content) != stored) {
    throw InputError(
        "the checkpoint is damaged: its checksum does not match its content (a disk or copy "
        "error, or an edit)");
  }
  std::uint32_t flags = 0;
  std::memcpy(&flags, bytes.data() + sizeof magic + sizeof version, sizeof flags);
  return flags;
}

void write_envelope_start(Writer& out, const CheckpointIdentity& identity, const bool has_state,
                          const bool sphere_bed = false) {
  out.pod(magic);
  out.pod(checkpoint_format_version);
  out.pod((has_state ? flag_has_state : 0U) | (sphere_bed ? flag_sphere_bed : 0U));
  out.pod(identity.fingerprint);
  out.str(identity.description);
}

std::string with_checksum(std::string bytes) {
  const std::uint64_t checksum = fnv1a(bytes);
  bytes.append(reinterpret_cast<const char*>(&checksum), sizeof checksum);
  return bytes;
}

CheckpointIdentity read_identity(Reader& in) {
  (void)in.pod<std::array<char, 8>>();
  (void)in.pod<std::uint32_t>();
  (void)in.pod<std::uint32_t>();
  CheckpointIdentity identity;
  identity.fingerprint = in.pod<std::uint64_t>();
  identity.description = in.str();
  return identity;
}

// Checks of restore_model: the values a run writes are finite, its counts fit the model.
void require_checkpoint(const bool ok, const std::string_view what) {
  if (!ok) throw InputError(fmt::format("the checkpoint does not fit this model: {}", what));
}

bool finite(const Vec2 v) noexcept { return std::isfinite(v.x) && std::isfinite(v.y); }

template <class T>
bool all_finite(const std::vector<T>& values) {
  for (const T& value : values) {
    if constexpr (std::is_same_v<T, double>) {
      if (!std::isfinite(value)) return false;
    } else if (!finite(value)) {
      return false;
    }
  }
  return true;
}

void check_particles(const std::vector<ParticleRecord>& particles, const BedParameters& bed) {
  require_checkpoint(!particles.empty(), "it holds no particles");
  // Both generators draw each radius as half one of the bed's diameters.
  const std::vector<double> diameters = bed.diameters_m();
  const auto one_of_the_sizes = [&](const double radius) {
    return std::any_of(diameters.begin(), diameters.end(),
                       [&](const double d) { return std::abs(radius - 0.5 * d) <= 1e-12 * d; });
  };
  std::vector<bool> seen(particles.size(), false);
  for (const ParticleRecord& p : particles) {
    require_checkpoint(p.id < particles.size() && !seen[p.id],
                       "the particle ids are not a permutation of 0..n-1");
    seen[p.id] = true;
    require_checkpoint(finite(p.position_m) && finite(p.velocity_m_per_s) &&
                           std::isfinite(p.spin_rad_per_s) && std::isfinite(p.radius_m) &&
                           p.radius_m > 0.0,
                       "a particle's position, velocity, spin or radius is not a finite number "
                       "(radius > 0)");
    require_checkpoint(one_of_the_sizes(p.radius_m), "a particle has a size the bed does not have");
  }
}

void check_sheet(const fe::SheetState& saved, const fe::SheetState& model) {
  const auto saved_fields = sheet_arrays(saved);
  const auto model_fields = sheet_arrays(model);
  for (std::size_t k = 0; k < saved_fields.size(); ++k) {
    require_checkpoint(saved_fields[k]->size() == model_fields[k]->size(),
                       "the sheet's state has other sizes than its mesh");
    require_checkpoint(all_finite(*saved_fields[k]), "the sheet's state is not finite");
  }
  require_checkpoint(std::isfinite(saved.time_s) && std::isfinite(saved.previous_step_s),
                     "the sheet's time is not finite");
}

/// The record's scalars are finite and its next record and stage points lie within one
/// interval of its stroke (a run never writes others; the driver's loops assume it).
void check_record(const RunRecord& r, const CoupledSpec& spec) {
  for (const double value : {r.stroke_m,
                             r.next_record_m,
                             r.next_stage_m,
                             r.last_increment_strain_rate_per_s,
                             r.dem_seconds,
                             r.fe_seconds,
                             r.other_seconds,
                             r.bed_seconds,
                             r.punch_force_max_N,
                             r.max_inertial_number,
                             r.max_balance_error,
                             r.max_kinetic_to_internal,
                             r.porosity,
                             r.porosity_spread,
                             r.fracture.forming_height_m,
                             r.fracture.stroke_m,
                             r.fracture.initial_radius_m,
                             r.fracture.major_strain,
                             r.fracture.minor_strain,
                             r.wrinkling.forming_height_m,
                             r.wrinkling.stroke_m,
                             r.wrinkle_height_max_m}) {
    require_checkpoint(std::isfinite(value), "a number of the run's record is not finite");
  }
  const double record_step = spec.coupling.scheme == CouplingScheme::staggered
                                 ? spec.coupling.stroke_increment_m
                                 : spec.coupling.record_interval_m;
  require_checkpoint(
      r.stroke_m >= 0.0 && r.stroke_m <= spec.process.limits.max_stroke_m + record_step,
      "the stroke is outside the case's limits");
  require_checkpoint(r.next_record_m > r.stroke_m - record_step &&
                         r.next_record_m <= r.stroke_m + 2.0 * record_step,
                     "the next record point is not one interval ahead of the stroke");
  require_checkpoint(r.next_stage_m > r.stroke_m - spec.coupling.stage_interval_m &&
                         r.next_stage_m <= r.stroke_m + 2.0 * spec.coupling.stage_interval_m,
                     "the next saved stage is not one interval ahead of the stroke");
  require_checkpoint(r.dem_steps >= 0 && r.fe_steps >= 0 && r.n_increments >= 0,
                     "a step count is negative");
}

}  // namespace

std::string initial_checkpoint(const CheckpointIdentity& identity) {
  Writer out;
  write_envelope_start(out, identity, false);
  return with_checksum(out.take());
}

CheckpointData capture_checkpoint(const ProcessModel& model, const RunRecord& record,
                                  const CheckpointIdentity& identity) {
  CheckpointData data;
  data.identity = identity;
  data.has_state = true;
  data.punch_start_y_m = model.punch_start_y_m;
  data.sheet = model.sheet->state();
  data.record = record;
  if (const SectorBed* sector = model.sector()) {
    data.spheres = sector->spheres.capture_state();
    data.sphere_punch_y_m = sector->punch_y_m();
    data.sphere_punch_speed_m_per_s = sector->punch_speed_m_per_s();
    return data;
  }
  const SliceBed* slice = model.slice();
  if (slice == nullptr) throw std::logic_error("capture_checkpoint: a bed of no known kind");
  const dem::ParticleStore& p = slice->dem.particles();
  data.particles.resize(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    data.particles[k] = ParticleRecord{p.position_m[k], p.velocity_m_per_s[k], p.spin_rad_per_s[k],
                                       p.radius_m[k], p.id[k]};
  }
  // Active walls only: the bed generation's temporary platens stay in the DEM as inactive
  // walls (their ids stay valid), which a model rebuilt for a resume never had.
  for (const dem::Wall& wall : slice->dem.walls()) {
    if (!wall.active) continue;
    data.walls.push_back(
        WallRecord{wall.vertices_m, wall.vertex_velocity_m_per_s, wall.velocity_m_per_s});
  }
  data.pair_springs_N_per_m = slice->dem.pair_contacts().shear_N_per_m;
  data.wall_springs_N_per_m = slice->dem.wall_contacts().shear_N_per_m;
  return data;
}

std::string serialize_checkpoint(const CheckpointData& data) {
  Writer out;
  write_envelope_start(out, data.identity, data.has_state, data.spheres.has_value());
  if (data.has_state && data.spheres) {
    out.pod(data.punch_start_y_m);
    out.pod(data.sphere_punch_y_m);
    out.pod(data.sphere_punch_speed_m_per_s);
    dem::write_sphere_state(out, *data.spheres);
    write_sheet(out, data.sheet);
    write_record(out, data.record);
  } else if (data.has_state) {
    out.pod(data.punch_start_y_m);
    out.vec(data.particles);
    out.pod(static_cast<std::uint64_t>(data.walls.size()));
    for (const WallRecord& wall : data.walls) {
      out.vec(wall.vertices_m);
      out.vec(wall.vertex_velocity_m_per_s);
      out.pod(wall.velocity_m_per_s);
    }
    out.vec(data.pair_springs_N_per_m);
    out.vec(data.wall_springs_N_per_m);
    write_sheet(out, data.sheet);
    write_record(out, data.record);
  }
  return with_checksum(out.take());
}

CheckpointIdentity read_checkpoint_identity(const std::string& bytes) {
  (void)check_envelope(bytes);
  const std::string content = bytes.substr(0, bytes.size() - checksum_bytes);
  Reader in(content);
  return read_identity(in);
}

CheckpointData parse_checkpoint(const std::string& bytes) {
  const std::uint32_t flags = check_envelope(bytes);
  if ((flags & ~(flag_has_state | flag_sphere_bed)) != 0U)
    throw InputError("the checkpoint has unknown flags");
  const std::string content = bytes.substr(0, bytes.size() - checksum_bytes);
  Reader in(content);
  CheckpointData data;
  data.identity = read_identity(in);
  data.has_state = (flags & flag_has_state) != 0U;
  if (data.has_state && (flags & flag_sphere_bed) != 0U) {
    data.punch_start_y_m = in.pod<double>();
    data.sphere_punch_y_m = in.pod<double>();
    data.sphere_punch_speed_m_per_s = in.pod<double>();
    data.spheres = dem::read_sphere_state(in);
    data.sheet = read_sheet(in);
    data.record = read_record(in);
  } else if (data.has_state) {
    data.punch_start_y_m = in.pod<double>();
    data.particles = in.vec<ParticleRecord>();
    const auto n_walls = in.pod<std::uint64_t>();
    for (std::uint64_t w = 0; w < n_walls; ++w) {
      WallRecord wall;
      wall.vertices_m = in.vec<Vec2>();
      wall.vertex_velocity_m_per_s = in.vec<Vec2>();
      wall.velocity_m_per_s = in.pod<Vec2>();
      data.walls.push_back(std::move(wall));
    }
    data.pair_springs_N_per_m = in.vec<PairSpring>();
    data.wall_springs_N_per_m = in.vec<WallSpring>();
    data.sheet = read_sheet(in);
    data.record = read_record(in);
  }
  if (!in.at_end()) throw InputError("the checkpoint has trailing bytes; it is damaged");
  return data;
}

namespace {

/// The sphere bed's model from its checkpoint: the sphere system checks its own state
/// (SphereSystem::restore_state names what differs); the punch, the sheet and the record
/// are checked here as the slice's are.
std::unique_ptr<ProcessModel> restore_sector_model(const CoupledSpec& spec,
                                                   const CheckpointData& data) {
  require_checkpoint(std::isfinite(data.punch_start_y_m) && std::isfinite(data.sphere_punch_y_m) &&
                         std::isfinite(data.sphere_punch_speed_m_per_s),
                     "the punch's position or speed is not finite");
  check_record(data.record, spec);
  std::unique_ptr<ProcessModel> model;
  try {
    model = sector_model_for_state(spec, *data.spheres, data.punch_start_y_m, data.sphere_punch_y_m,
                                   data.sphere_punch_speed_m_per_s);
  } catch (const InputError& error) {
    throw InputError(fmt::format("the checkpoint does not fit the sphere bed: {}", error.what()));
  }
  check_sheet(data.sheet, model->sheet->state());
  model->sheet->restore(data.sheet);
  model->sheet->face_polyline(+1, model->face);
  return model;
}

}  // namespace

std::unique_ptr<ProcessModel> restore_model(const CoupledSpec& spec, const CheckpointData& data) {
  require_checkpoint(data.has_state, "it holds no state (the bed was not generated yet)");
  const bool sphere_bed = spec.bed_geometry == BedGeometry::sector;
  if (sphere_bed != data.spheres.has_value()) throw InputError(checkpoint_bed_mismatch);
  if (sphere_bed) return restore_sector_model(spec, data);
  check_particles(data.particles, spec.bed);
  require_checkpoint(std::isfinite(data.punch_start_y_m), "the punch position is not finite");
  check_record(data.record, spec);
  auto model = rebuild_process_model(spec, data.particles, data.punch_start_y_m);
  dem::DemSystem& system = model->slice_bed().dem;
  std::vector<dem::Wall*> walls;
  for (std::size_t w = 0; w < system.n_walls(); ++w) {
    if (system.wall(w).active) walls.push_back(&system.wall(w));
  }
  // Every particle and wall vertex of a run stays inside the tools' box (the walls as
  // built, with half its size to spare): a point far outside would only blow up the cell
  // list.
  Vec2 low{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  Vec2 high = -low;
  for (const dem::Wall* wall : walls) {
    for (const Vec2 v : wall->vertices_m) {
      low = {std::min(low.x, v.x), std::min(low.y, v.y)};
      high = {std::max(high.x, v.x), std::max(high.y, v.y)};
    }
  }
  const Vec2 spare = 0.5 * (high - low);
  const auto inside = [&](const Vec2 v) {
    return v.x >= low.x - spare.x && v.x <= high.x + spare.x && v.y >= low.y - spare.y &&
           v.y <= high.y + spare.y;
  };
  for (const ParticleRecord& p : data.particles) {
    require_checkpoint(inside(p.position_m), "a particle lies far outside the tools");
  }
  for (const WallRecord& wall : data.walls) {
    for (const Vec2 v : wall.vertices_m)
      require_checkpoint(!finite(v) || inside(v), "a wall lies far outside the tools");
  }
  require_checkpoint(data.walls.size() == walls.size(),
                     fmt::format("it has {} walls, the model {}", data.walls.size(), walls.size()));
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const WallRecord& saved = data.walls[w];
    dem::Wall& wall = *walls[w];
    require_checkpoint(
        saved.vertices_m.size() == wall.vertices_m.size() &&
            saved.vertex_velocity_m_per_s.size() == wall.vertex_velocity_m_per_s.size(),
        fmt::format("wall {} has another number of vertices", w));
    require_checkpoint(all_finite(saved.vertices_m) && all_finite(saved.vertex_velocity_m_per_s) &&
                           finite(saved.velocity_m_per_s),
                       fmt::format("wall {} is not finite", w));
    wall.vertices_m = saved.vertices_m;
    wall.vertex_velocity_m_per_s = saved.vertex_velocity_m_per_s;
    wall.velocity_m_per_s = saved.velocity_m_per_s;
  }
  check_sheet(data.sheet, model->sheet->state());
  model->sheet->restore(data.sheet);
  model->sheet->face_polyline(+1, model->face);
  // Same positions, same walls: the rebuild gives the lists the run had when it
  // checkpointed (it rebuilds them at every record point); their springs come back.
  require_checkpoint(all_finite(data.pair_springs_N_per_m) && all_finite(data.wall_springs_N_per_m),
                     "a contact spring is not finite");
  try {
    system.rebuild_lists_with_springs(data.pair_springs_N_per_m, data.wall_springs_N_per_m);
  } catch (const InputError&) {
    throw InputError("the checkpoint's contact lists do not match the rebuilt bed");
  }
  return model;
}

}  // namespace hgmf::coupling
