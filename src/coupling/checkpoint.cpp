#include "coupling/checkpoint.hpp"

#include <array>
#include <cstring>
#include <type_traits>

#include "core/errors.hpp"

namespace hgmf::coupling {

namespace {

// Format 3: pressure points carry both mirror sides (the full section).
constexpr char magic[8] = {'H', 'G', 'M', 'F', 'C', 'K', 'P', '3'};

class Writer {
 public:
  template <class T>
  void pod(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    pod(static_cast<std::uint64_t>(values.size()));
    bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  void str(const std::string& text) {
    pod(static_cast<std::uint64_t>(text.size()));
    bytes_.append(text);
  }
  [[nodiscard]] std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  template <class T>
  T pod() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  template <class T>
  std::vector<T> vec() {
    const auto n = pod<std::uint64_t>();
    if (n > bytes_.size()) fail();
    need(n * sizeof(T));
    std::vector<T> values(n);
    std::memcpy(values.data(), bytes_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
    return values;
  }
  std::string str() {
    const auto n = pod<std::uint64_t>();
    need(n);
    std::string text = bytes_.substr(at_, n);
    at_ += n;
    return text;
  }
  [[nodiscard]] bool at_end() const noexcept { return at_ == bytes_.size(); }

 private:
  void need(const std::size_t n) const {
    if (at_ + n > bytes_.size()) fail();
  }
  [[noreturn]] static void fail() {
    throw InputError("the checkpoint is truncated or damaged; start again without --resume");
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

void write_sheet(Writer& out, const fe::SheetState& s) {
  out.pod(s.time_s);
  out.pod(s.previous_step_s);
  for (const auto* v : {&s.r_m,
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
                        &s.restraint_force_N}) {
    out.vec(*v);
  }
  out.pod(s.energy);
}

fe::SheetState read_sheet(Reader& in) {
  fe::SheetState s;
  s.time_s = in.pod<double>();
  s.previous_step_s = in.pod<double>();
  for (auto* v : {&s.r_m,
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
                  &s.restraint_force_N}) {
    *v = in.vec<double>();
  }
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
      for (const double value :
           {row.initial_radius_m, row.r_m, row.z_m, row.arc_m, row.thickness_m, row.major_strain,
            row.minor_strain, row.eq_plastic_strain, row.flc_ratio, row.wrinkle_height_m}) {
        out.pod(value);
      }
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
      for (double* value : {&row.initial_radius_m, &row.r_m, &row.z_m, &row.arc_m, &row.thickness_m,
                            &row.major_strain, &row.minor_strain, &row.eq_plastic_strain,
                            &row.flc_ratio, &row.wrinkle_height_m}) {
        *value = in.pod<double>();
      }
      row.zone = in.str();
      stage.sheet.push_back(std::move(row));
    }
    r.stages.push_back(std::move(stage));
  }
  return r;
}

void mix(std::uint64_t& hash, const double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  for (int k = 0; k < 8; ++k) {
    hash ^= (bits >> (8 * k)) & 0xFFU;
    hash *= 0x100000001B3ULL;
  }
}

}  // namespace

std::uint64_t spec_fingerprint(const CoupledSpec& spec) {
  std::uint64_t hash = 0xCBF29CE484222325ULL;
  const auto& t = spec.tooling;
  for (const double value : {t.die_opening_diameter_m,
                             t.die_fillet_radius_m,
                             t.cone_half_angle_deg,
                             t.cone_depth_m,
                             t.holder_gap_m,
                             t.holder_inner_radius_m,
                             t.holder_round_radius_m,
                             t.blank_diameter_m,
                             t.sheet_thickness_m,
                             t.friction_coefficient,
                             spec.bed.height_m,
                             spec.bed.particle.normal_stiffness_N_per_m2,
                             spec.bed.particle.friction,
                             static_cast<double>(spec.bed.seed),
                             static_cast<double>(spec.sheet.n_elements),
                             spec.process.temperature_C,
                             spec.process.simulated_punch_speed_m_per_s,
                             spec.process.press_punch_speed_m_per_s,
                             spec.coupling.stroke_increment_m,
                             spec.coupling.record_interval_m,
                             spec.coupling.scheme == CouplingScheme::staggered ? 1.0 : 0.0,
                             spec.bed.section == SliceSection::full ? 1.0 : 0.0}) {
    mix(hash, value);
  }
  for (const double d : spec.bed.diameters_m) mix(hash, d);
  return hash;
}

CheckpointData capture_checkpoint(const CoupledSpec& spec, const ProcessModel& model,
                                  const RunRecord& record) {
  CheckpointData data;
  data.fingerprint = spec_fingerprint(spec);
  data.punch_start_y_m = model.punch_start_y_m;
  const dem::ParticleStore& p = model.dem.particles();
  data.particles.resize(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    data.particles[k] = ParticleRecord{p.position_m[k], p.velocity_m_per_s[k], p.spin_rad_per_s[k],
                                       p.radius_m[k], p.id[k]};
  }
  for (const dem::Wall& wall : model.dem.walls()) {
    data.walls.push_back(
        WallRecord{wall.vertices_m, wall.vertex_velocity_m_per_s, wall.velocity_m_per_s});
  }
  data.pair_springs_N_per_m = model.dem.pair_contacts().shear_N_per_m;
  data.wall_springs_N_per_m = model.dem.wall_contacts().shear_N_per_m;
  data.sheet = model.sheet->state();
  data.record = record;
  return data;
}

std::string serialize_checkpoint(const CheckpointData& data) {
  Writer out;
  out.pod(magic);
  out.pod(data.fingerprint);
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
  return out.take();
}

CheckpointData parse_checkpoint(const std::string& bytes) {
  Reader in(bytes);
  const auto head = in.pod<std::array<char, 8>>();
  if (std::memcmp(head.data(), magic, sizeof magic) != 0) {
    throw InputError("the file is not an hgmf checkpoint (or of an older format)");
  }
  CheckpointData data;
  data.fingerprint = in.pod<std::uint64_t>();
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
  if (!in.at_end()) throw InputError("the checkpoint has trailing bytes; it is damaged");
  return data;
}

std::unique_ptr<ProcessModel> restore_model(const CoupledSpec& spec, const CheckpointData& data) {
  if (data.fingerprint != spec_fingerprint(spec)) {
    throw InputError(
        "the checkpoint belongs to another case (geometry, bed, speeds or scheme differ); "
        "run with --force to start again");
  }
  auto model = rebuild_process_model(spec, data.particles, data.punch_start_y_m);
  if (data.walls.size() != model->dem.n_walls()) {
    throw InputError("the checkpoint's walls do not match the model");
  }
  for (std::size_t w = 0; w < data.walls.size(); ++w) {
    dem::Wall& wall = model->dem.wall(w);
    wall.vertices_m = data.walls[w].vertices_m;
    wall.vertex_velocity_m_per_s = data.walls[w].vertex_velocity_m_per_s;
    wall.velocity_m_per_s = data.walls[w].velocity_m_per_s;
  }
  model->sheet->restore(data.sheet);
  model->sheet->face_polyline(+1, model->face);
  // Same positions, same walls: the rebuild gives the lists the run had when it
  // checkpointed (it rebuilds them at every record point); their springs come back.
  try {
    model->dem.rebuild_lists_with_springs(data.pair_springs_N_per_m, data.wall_springs_N_per_m);
  } catch (const InputError&) {
    throw InputError("the checkpoint's contact lists do not match the rebuilt bed");
  }
  return model;
}

}  // namespace hgmf::coupling
