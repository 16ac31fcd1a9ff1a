#include "coupling/coupled_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <string>

#include "core/errors.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/fracture_zone.hpp"
#include "coupling/inertial_number.hpp"
#include "coupling/schemes.hpp"

namespace hgmf::coupling {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(const Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void say(const std::function<void(std::string_view)>& sink, const std::string& line) {
  if (sink) sink(line);
}

double mean_diameter_m(const BedParameters& bed) {
  const std::vector<double> diameters = bed.diameters_m();
  const std::vector<double>& ratio = bed.bed_generation.number_ratio;
  double weighted = 0.0;
  double total = 0.0;
  for (std::size_t k = 0; k < diameters.size(); ++k) {
    weighted += diameters[k] * ratio[k];
    total += ratio[k];
  }
  return weighted / total;
}

/// The bed's section as the log names it.
const char* bed_section_name(const CoupledSpec& spec) {
  if (spec.bed_geometry == BedGeometry::sector) return "sphere sector";
  return spec.bed.section == SliceSection::full ? "full" : "half";
}

/// The sheet's elements as sheet.csv rows, with their FLC ratio, zone and wrinkle height.
std::vector<SheetRow> sheet_rows(const ProcessModel& model, const CoupledSpec& spec,
                                 const flc::FormingLimitCurve& flc,
                                 const std::vector<double>& wrinkle_height_m) {
  const ZoneGeometry geometry = zone_geometry(spec.tooling);
  const fe::SheetState& state = model.sheet->state();
  std::vector<SheetRow> rows;
  for (const fe::ElementResult& e : model.sheet->element_results()) {
    SheetRow row;
    row.initial_radius_m = e.initial_radius_m;
    row.r_m = e.r_m;
    row.z_m = e.z_m;
    row.arc_m = e.arc_length_m;
    row.thickness_m = e.thickness_m;
    row.major_strain = e.major_strain;
    row.minor_strain = e.minor_strain;
    row.eq_plastic_strain = e.eq_plastic_strain;
    row.through_thickness_stress_Pa = e.through_thickness_stress_Pa;
    row.flc_ratio = flc.flc_ratio(e.major_strain, e.minor_strain);
    const std::size_t k = rows.size();
    row.wrinkle_height_m = k < wrinkle_height_m.size() ? wrinkle_height_m[k] : 0.0;
    const double slope =
        std::atan2(state.z_m[k + 1] - state.z_m[k], state.r_m[k + 1] - state.r_m[k]);
    row.zone = std::string(zone_name(classify_zone(geometry, {e.r_m, e.z_m}, slope)));
    rows.push_back(std::move(row));
  }
  return rows;
}

/// The slice's beads and contacts; for the sphere bed its spheres (no contacts yet) and the
/// sheet's stresses.
StageSnapshot snapshot(const ProcessModel& model) {
  StageSnapshot shot;
  if (model.slice() == nullptr) {
    for (const fe::ElementResult& e : model.sheet->element_results()) {
      shot.meridional_stress_Pa.push_back(e.meridional_stress_Pa);
      shot.hoop_stress_Pa.push_back(e.hoop_stress_Pa);
    }
    if (const SectorBed* sector = model.sector()) {
      shot.spheres = sector->spheres.spheres();
      shot.sphere_periodic_sector_rad = sector->spheres.settings().periodic_sector_rad;
    }
    return shot;
  }
  const dem::DemSystem& system = model.slice_bed().dem;
  const dem::ParticleStore& p = system.particles();
  const dem::PairList& pairs = system.pair_contacts();
  for (std::size_t i = 0; i + 1 < pairs.offset.size(); ++i) {
    for (std::uint32_t e = pairs.offset[i]; e < pairs.offset[i + 1]; ++e) {
      if (pairs.normal_force_N_per_m[e] <= 0.0) continue;
      shot.contacts.push_back(
          {p.position_m[i], p.position_m[pairs.partner[e]], pairs.normal_force_N_per_m[e]});
    }
  }
  const dem::WallContactList& walls = system.wall_contacts();
  for (std::size_t e = 0; e < walls.n_entries(); ++e) {
    if (walls.normal_force_N_per_m[e] <= 0.0) continue;
    shot.contacts.push_back(
        {p.position_m[walls.particle[e]], walls.contact_point_m[e], walls.normal_force_N_per_m[e]});
  }
  // Per particle: the sum of its contacts' normal forces, and from it the particle's mean
  // stress.  The average stress in a disk of area A = pi r^2 is (1/A) sum_c x_c (x) f_c with
  // the branch vectors x_c (length r); half its trace, compression positive, is
  // p = sum_c r f_n,c / (2 A) = sum_c f_n,c / (2 pi r)  (e.g. Bagi 1996, Mech. Mater. 22).
  std::vector<double> load(p.size(), 0.0);
  for (std::size_t i = 0; i + 1 < pairs.offset.size(); ++i) {
    for (std::uint32_t e = pairs.offset[i]; e < pairs.offset[i + 1]; ++e) {
      load[i] += pairs.normal_force_N_per_m[e];
      load[pairs.partner[e]] += pairs.normal_force_N_per_m[e];
    }
  }
  for (std::size_t e = 0; e < walls.n_entries(); ++e)
    load[walls.particle[e]] += std::max(walls.normal_force_N_per_m[e], 0.0);
  // The store's force is the unbalanced one of the last step, contacts and weight.
  const Vec2 gravity = system.settings().gravity_m_per_s2;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double mean_stress_Pa = load[k] / (2.0 * pi * p.radius_m[k]);
    shot.particles.push_back({p.position_m[k], p.radius_m[k], p.velocity_m_per_s[k], load[k],
                              mean_stress_Pa, p.id[k], p.spin_rad_per_s[k],
                              p.force_N_per_m[k] - p.mass_kg_per_m[k] * gravity});
  }
  for (const fe::ElementResult& e : model.sheet->element_results()) {
    shot.meridional_stress_Pa.push_back(e.meridional_stress_Pa);
    shot.hoop_stress_Pa.push_back(e.hoop_stress_Pa);
  }
  return shot;
}

/// The bed (the slice's or the sector's) from the bed cache, or generated (and handed to the
/// cache), in its model.  A cached bed that its model does not take (a sphere state that
/// the sector's system refuses) is said and generated again, as a damaged entry is.
std::unique_ptr<ProcessModel> model_from_cache_or_generation(const CoupledSpec& spec,
                                                             const RunCallbacks& callbacks,
                                                             RunOutcome& outcome) {
  std::string note;
  std::optional<BedState> bed = callbacks.find_bed ? callbacks.find_bed(note) : std::nullopt;
  if (bed) {
    try {
      std::unique_ptr<ProcessModel> model = model_from_bed(spec, *bed);
      outcome.bed_source = "reused";
      say(callbacks.log, fmt::format("bed cache: key {}, bed reused", outcome.bed_cache_key));
      return model;
    } catch (const InputError& unusable) {
      note = fmt::format("the cached bed is not usable: {}; generating the bed again",
                         unusable.what());
    }
  }
  if (!note.empty()) say(callbacks.log, "bed cache: " + note);
  outcome.bed_source = "generated";
  const BedState generated =
      generate_bed_state(spec, callbacks.bed_progress, callbacks.interrupt_requested);
  note = callbacks.store_bed ? callbacks.store_bed(generated) : std::string();
  say(callbacks.log, fmt::format("bed cache: key {}, bed generated{}", outcome.bed_cache_key,
                                 note.empty() ? std::string() : "; " + note));
  return model_from_bed(spec, generated);
}

/// The flange against the wrinkling model, and its restraint handed to the sheet.
FlangeAnalysis update_flange(ProcessModel& model, const CoupledSpec& spec) {
  if (spec.coupling.flange_wrinkling == FlangeWrinklingModel::off) return {};
  FlangeAnalysisInput input;
  input.sheet = model.sheet.get();
  input.tooling = spec.tooling;
  input.temperature_C = spec.process.temperature_C;
  // A representative forming rate for the slope of the flow curve: the press's punch speed
  // over the die opening radius.
  input.strain_rate_per_s =
      spec.process.press_punch_speed_m_per_s / (0.5 * spec.tooling.die_opening_diameter_m);
  FlangeAnalysis analysis = analyse_flange(input);
  if (spec.coupling.flange_wrinkling == FlangeWrinklingModel::restraint)
    model.sheet->set_restraint_caps(analysis.restraint_cap_N);
  return analysis;
}

}  // namespace

double forming_height_m(const fe::SheetSolver& sheet) {
  fe::FacePolyline lower;
  sheet.face_polyline(-1, lower);
  double lowest = 0.0;
  for (const Vec2 point : lower.position_m) lowest = std::min(lowest, point.y);
  return -lowest;
}

RunOutcome run_coupled(const CoupledSpec& spec, const flc::FormingLimitCurve& flc,
                       const RunCallbacks& callbacks, const std::optional<std::string>& checkpoint,
                       const CheckpointIdentity& identity) {
  const Clock::time_point run_start = Clock::now();
  RunOutcome outcome;
  RunRecord& record = outcome.record;
  std::unique_ptr<ProcessModel> model;
  // The state of the last record point as a checkpoint (what an interrupt goes back to),
  // kept only when the caller takes checkpoints.
  const bool sphere_bed = spec.bed_geometry == BedGeometry::sector;
  const bool keep_checkpoints = static_cast<bool>(callbacks.on_checkpoint);
  std::string last_safe_point;
  outcome.bed_cache_key = bed_cache_key(spec);
  if (checkpoint) {
    CheckpointData data = parse_checkpoint(*checkpoint);
    if (data.identity.fingerprint != identity.fingerprint) {
      throw InputError(
          "the checkpoint belongs to another case (or another version of hgmf); resume with the "
          "case and --set values of the interrupted run");
    }
    if (data.has_state) {
      model = restore_model(spec, data);
      record = std::move(data.record);
      if (keep_checkpoints) last_safe_point = *checkpoint;
      outcome.resume_stroke_m = record.stroke_m;
      outcome.bed_source = "checkpoint";
      if (callbacks.on_start) callbacks.on_start();
      say(callbacks.log,
          fmt::format("resumed from the checkpoint at stroke {:.3f} mm", record.stroke_m * 1e3));
    } else {
      say(callbacks.log,
          "resumed from a checkpoint written before the bed was complete: generating the bed "
          "again (seeded: the same bed)");
    }
  }
  if (!model) {
    // A fresh run hands out its stateless checkpoint first, so that a run killed during
    // the bed generation can be resumed too (it generates the bed again).
    if (callbacks.on_start) callbacks.on_start();
    if (keep_checkpoints) {
      last_safe_point = initial_checkpoint(identity);
      callbacks.on_checkpoint(last_safe_point);
    }
    const Clock::time_point bed_start = Clock::now();
    try {
      model = model_from_cache_or_generation(spec, callbacks, outcome);
    } catch (const Interrupted& stop) {
      outcome.status = RunStatus::interrupted;
      outcome.interrupted_during = stop.what();
      if (keep_checkpoints) callbacks.on_checkpoint(last_safe_point);
      outcome.wall_time_s = seconds_since(run_start);
      return outcome;
    }
    record.bed_seconds = seconds_since(bed_start);
    record.porosity = model->porosity;
    record.porosity_spread = model->porosity_spread;
    record.next_record_m = spec.coupling.scheme == CouplingScheme::staggered
                               ? spec.coupling.stroke_increment_m
                               : spec.coupling.record_interval_m;
    record.next_stage_m = spec.coupling.stage_interval_m;
    say(callbacks.log,
        fmt::format("bed: {} particles in the {} section, porosity {:.4f}{} (spread over height "
                    "{:.4f}), {} in {} steps, {:.1f} s",
                    model->bed->n_particles(), bed_section_name(spec), model->porosity,
                    sphere_bed ? " by volume" : "", model->porosity_spread,
                    model->bed_settled ? "settled" : "NOT settled", model->settling_steps,
                    record.bed_seconds));
    if (!model->bulk_porosity_by_inset.empty()) {
      std::string insets;
      for (std::size_t i = 0; i < model->bulk_porosity_by_inset.size(); ++i) {
        insets +=
            fmt::format("{}{}: {:.4f}", i == 0 ? "" : ", ", i, model->bulk_porosity_by_inset[i]);
      }
      say(callbacks.log, fmt::format("bed: bulk porosity by volume at an inset of n largest "
                                     "diameters from the walls, axis and top: {}",
                                     insets));
    }
    if (model->bed_report) {
      say(callbacks.log,
          fmt::format("bed: at the end of its generation the container carries {:.0f} % of its "
                      "weight; the local damping holds the rest while the bed creeps (docs/dem.md, "
                      "\"What holds the generated bed\")",
                      100.0 * model->bed_report->weight_carried_fraction));
    }
    if (callbacks.on_settled) {
      Stage settled;
      settled.index = 0;
      settled.sheet = sheet_rows(*model, spec, flc, {});
      settled.pressure = model->bed->sheet_pressure(model->sheet->n_elements());
      callbacks.on_settled(settled, snapshot(*model));
    }
  }
  // The restraint depends on the state alone: set it from the state the run starts from (a
  // resumed run then continues with the caps it was checkpointed with).
  (void)update_flange(*model, spec);
  outcome.n_particles = model->bed->n_particles();
  outcome.n_elements = model->sheet->n_elements();
  outcome.dem_time_step_s = model->bed->time_step_s();
  outcome.fe_stable_step_s = model->sheet->stable_time_step_s();
  outcome.time_scale =
      spec.process.simulated_punch_speed_m_per_s / spec.process.press_punch_speed_m_per_s;
  outcome.mass_scaling = model->sheet->total_mass_kg() / model->sheet->physical_mass_kg();
  const bool staggered = spec.coupling.scheme == CouplingScheme::staggered;
  say(callbacks.log,
      fmt::format("coupling: {}; DEM step {:.4g} s, sheet stable step {:.4g} s with mass "
                  "scaling x{:.3g}; simulated punch speed {:.4g} m/s, press {:.4g} m/s (time "
                  "scale {:.4g}); {} elements",
                  staggered ? "staggered" : "concurrent", outcome.dem_time_step_s,
                  outcome.fe_stable_step_s, outcome.mass_scaling,
                  spec.process.simulated_punch_speed_m_per_s,
                  spec.process.press_punch_speed_m_per_s, outcome.time_scale, outcome.n_elements));

  const double d_mean = mean_diameter_m(spec.bed);
  const double flange_denominator = spec.tooling.blank_diameter_m;
  SchemeTimers timers;
  Clock::time_point last_checkpoint = Clock::now();
  Clock::time_point last_progress = Clock::now();
  const Clock::time_point loop_start = Clock::now();
  const double stroke_at_start = record.stroke_m;
  bool warned_beads_out = false;

  while (record.stop_reason.empty()) {
    const double target = record.next_record_m;
    ForceAccumulator forces;
    std::string increment_line;
    // Interrupted within the interval (the schemes poll every 100 steps): back to the last
    // record point, whose state the checkpoint holds and whose files are written.
    try {
      if (staggered) {
        const StaggeredIncrement inc = advance_staggered(*model, spec, target, record, forces,
                                                         timers, callbacks.interrupt_requested);
        increment_line = fmt::format(
            "increment {}: S = {:.3f} mm, DEM {} punch + {} settling steps (settling ratio "
            "{:.2e}{}), FE {} steps (residual {:.2e}{}), sheet moved {:.4f} mm",
            record.n_increments, target * 1e3, inc.punch_steps, inc.settle_steps,
            inc.settling_ratio, inc.settled ? "" : ", NOT settled", inc.relaxation.steps,
            inc.relaxation.residual, inc.relaxation.converged ? "" : ", NOT converged",
            inc.sheet_change_m * 1e3);
      } else {
        advance_concurrent(*model, spec, target, record, forces, timers,
                           callbacks.interrupt_requested);
      }
    } catch (const Interrupted& stop) {
      outcome.status = RunStatus::interrupted;
      outcome.interrupted_during = stop.what();
      if (keep_checkpoints) callbacks.on_checkpoint(last_safe_point);
      break;
    }
    const Clock::time_point other_start = Clock::now();
    record.stroke_m = punch_stroke_m(*model);
    record.next_record_m +=
        staggered ? spec.coupling.stroke_increment_m : spec.coupling.record_interval_m;

    // The history row.
    HistoryRow row;
    row.stroke_m = record.stroke_m;
    row.forming_height_m = forming_height_m(*model->sheet);
    row.balance = forces.mean();
    row.balance.bed_weight_N = bed_weight_N(*model, spec.bed.gravity_m_per_s2());
    row.punch_force_N = row.balance.punch_N;
    const fe::SheetState& state = model->sheet->state();
    row.flange_diameter_ratio = 2.0 * state.r_m.back() / flange_denominator;
    row.physical_time_s = record.stroke_m / spec.process.press_punch_speed_m_per_s;
    const FlangeAnalysis flange = update_flange(*model, spec);
    row.wrinkling_load_ratio = flange.wrinkling.load_ratio;
    row.wrinkle_waves = flange.wrinkling.n_waves;
    for (const double h : flange.height_m)
      row.wrinkle_height_max_m = std::max(row.wrinkle_height_max_m, h);
    row.wrinkle_restraint_bending_N = flange.restraint_bending_N;
    row.wrinkle_restraint_friction_N = flange.restraint_friction_N;
    record.wrinkle_height_max_m = std::max(record.wrinkle_height_max_m, row.wrinkle_height_max_m);
    if (!record.wrinkling.predicted && flange.wrinkling.wrinkled) {
      record.wrinkling = {true, row.forming_height_m, row.stroke_m, flange.wrinkling.n_waves};
      say(callbacks.log,
          fmt::format("flange wrinkles at H = {:.3f} mm (stroke {:.3f} mm): {} waves, load ratio "
                      "{:.3g}",
                      row.forming_height_m * 1e3, row.stroke_m * 1e3, flange.wrinkling.n_waves,
                      flange.wrinkling.load_ratio));
    }
    const std::vector<SheetRow> rows = sheet_rows(*model, spec, flc, flange.height_m);
    row.min_thickness_m = rows.front().thickness_m;
    const SheetRow* worst = &rows.front();
    for (const SheetRow& e : rows) {
      row.min_thickness_m = std::min(row.min_thickness_m, e.thickness_m);
      if (e.flc_ratio > worst->flc_ratio) worst = &e;
    }
    row.max_flc_ratio = worst->flc_ratio;
    // Inertial number: shear rate ~ punch speed over the bed's height, pressure = the
    // punch's mean stress on the bed (force per metre over the slice's width).
    const double bed_height = model->bed->punch_y_m() - spec.tooling.sheet_thickness_m;
    const double punch_stress = model->bed->punch_mean_stress_Pa();
    row.inertial_number =
        staggered ? 0.0
                  : inertial_number(
                        spec.process.simulated_punch_speed_m_per_s / std::max(bed_height, d_mean),
                        d_mean, punch_stress, spec.bed.particle.density_kg_per_m3);
    row.sheet_kinetic_to_internal = model->sheet->energy().kinetic_to_internal();
    if (!std::isfinite(row.forming_height_m) || !std::isfinite(row.punch_force_N)) {
      throw RunError(
          fmt::format("the coupled model diverged (non-finite sheet or punch force) "
                      "at stroke {:.3f} mm",
                      record.stroke_m * 1e3));
    }
    record.punch_force_max_N = std::max(record.punch_force_max_N, row.punch_force_N);
    // The quasi-static checks count once the punch carries load (a bed still falling onto
    // the punch has no pressure and no meaningful inertial number).
    const bool loaded = row.punch_force_N > 1e-3 * spec.process.limits.max_punch_force_N;
    if (loaded) {
      record.max_inertial_number = std::max(record.max_inertial_number, row.inertial_number);
      // The balance counts once the sheet forms (1 mm): before that the bed is still
      // being compacted and its load has not reached the sheet.
      if (row.forming_height_m >= 1e-3) {
        record.max_balance_error =
            std::max(record.max_balance_error, std::abs(row.balance.total_error()));
        record.max_kinetic_to_internal =
            std::max(record.max_kinetic_to_internal, row.sheet_kinetic_to_internal);
      }
    }
    record.history.push_back(row);

    if (!increment_line.empty()) say(callbacks.log, increment_line);
    say(callbacks.log,
        fmt::format(
            "S = {:.3f} mm, H = {:.3f} mm, punch {:.3f} kN; balance: punch {:.3f} + "
            "bed weight {:.4f} = sheet {:.3f} + chamber {:.3f} kN (bed error {:+.2e}); "
            "sheet {:.3f} = die {:.3f} + holder {:.3f} kN (sheet error {:+.2e}); "
            "total error {:+.2e}; slice (per metre) punch {:.4g} = sheet {:.4g} + "
            "chamber {:.4g} N/m (slice error {:+.2e}); I = {:.2e}{}; sheet "
            "kinetic/internal {:.2e}; max FLC ratio {:.3f}",
            row.stroke_m * 1e3, row.forming_height_m * 1e3, row.punch_force_N * 1e-3,
            row.balance.punch_N * 1e-3, row.balance.bed_weight_N * 1e-3,
            row.balance.bed_on_sheet_N * 1e-3, row.balance.chamber_N * 1e-3,
            row.balance.bed_error(), row.balance.bed_on_sheet_N * 1e-3, row.balance.die_N * 1e-3,
            row.balance.holder_N * 1e-3, row.balance.sheet_error(), row.balance.total_error(),
            row.balance.slice_punch_N_per_m, row.balance.slice_sheet_N_per_m,
            row.balance.slice_chamber_N_per_m, row.balance.slice_error(), row.inertial_number,
            loaded && row.inertial_number > quasi_static_inertial_number
                ? " (WARNING: above 1e-3, the bed is not quasi-static)"
                : "",
            row.sheet_kinetic_to_internal, row.max_flc_ratio));

    // Fracture: the first element to reach the FLC.
    if (!record.fracture.predicted && worst->flc_ratio >= 1.0) {
      record.fracture = {
          true,        row.forming_height_m, row.stroke_m,       worst->initial_radius_m,
          worst->zone, worst->major_strain,  worst->minor_strain};
      say(callbacks.log, fmt::format("fracture predicted at H = {:.3f} mm (stroke {:.3f} mm): "
                                     "element at initial radius {:.3f} mm, {}",
                                     row.forming_height_m * 1e3, row.stroke_m * 1e3,
                                     worst->initial_radius_m * 1e3, worst->zone));
    }
    // Beads below the cone's tip have left the chamber: nothing in the model holds them (the
    // die is the sheet's tool, not the bed's), so they fall.  It happens only once the bed is
    // no longer sealed (process.stop_at_draw_out); say so, once, rather than go on silently.
    const std::size_t beads_out = beads_below_m(*model, -spec.tooling.cone_depth_m);
    if (beads_out > 0 && !warned_beads_out) {
      warned_beads_out = true;
      say(callbacks.log,
          fmt::format("WARNING: {} beads have left the chamber (below the die cone's tip) at "
                      "H = {:.3f} mm: the bed is no longer sealed, and what follows is not the "
                      "process",
                      beads_out, row.forming_height_m * 1e3));
    }
    const auto stop =
        check_stop(spec.process.limits, {row.forming_height_m, row.stroke_m, row.punch_force_N,
                                         row.max_flc_ratio, state.r_m.back()});
    if (stop) record.stop_reason = std::string(stop_reason_key(*stop));
    if (callbacks.on_record) callbacks.on_record(record);

    if (record.stroke_m >= record.next_stage_m - 1e-12 || stop) {
      Stage stage;
      stage.index = static_cast<int>(record.stages.size()) + 1;
      stage.stroke_m = record.stroke_m;
      stage.forming_height_m = row.forming_height_m;
      stage.sheet = rows;
      stage.pressure = model->bed->sheet_pressure(model->sheet->n_elements());
      record.stages.push_back(stage);
      while (record.next_stage_m <= record.stroke_m + 1e-12) {
        record.next_stage_m += spec.coupling.stage_interval_m;
      }
      if (callbacks.on_stage) callbacks.on_stage(record, record.stages.back(), snapshot(*model));
    }
    if (stop) {
      say(callbacks.log, fmt::format("stopped: {}", stop_reason_text(*stop)));
    }

    // A safe point: the same list rebuild whether or not a checkpoint follows (checkpoint.hpp).
    model->bed->rebuild_lists();
    record.dem_seconds += timers.dem_s;
    record.fe_seconds += timers.fe_s;
    timers = {};
    record.other_seconds += seconds_since(other_start);
    const bool interrupt = callbacks.interrupt_requested && callbacks.interrupt_requested();
    if (keep_checkpoints) {
      last_safe_point = serialize_checkpoint(capture_checkpoint(*model, record, identity));
      outcome.resume_stroke_m = record.stroke_m;
      if (interrupt || seconds_since(last_checkpoint) >= spec.coupling.checkpoint_interval_s) {
        callbacks.on_checkpoint(last_safe_point);
        last_checkpoint = Clock::now();
      }
    }
    if (callbacks.progress &&
        (seconds_since(last_progress) >= 1.0 || !record.stop_reason.empty())) {
      last_progress = Clock::now();
      const double elapsed = seconds_since(loop_start);
      const double done = record.stroke_m - stroke_at_start;
      const double rate = done > 0.0 ? done / elapsed : 0.0;  // m of stroke per second
      // Fraction done: towards the nearer of the stroke limit and the height target.
      double fraction = record.stroke_m / spec.process.limits.max_stroke_m;
      if (row.forming_height_m > 0.0) {
        fraction =
            std::max(fraction, row.forming_height_m / spec.process.limits.target_forming_height_m);
      }
      callbacks.progress(record.stop_reason.empty() ? std::min(fraction, 0.999) : 1.0,
                         fmt::format("stroke {:6.2f} mm  H {:6.2f} mm  force {:8.2f} kN  rate "
                                     "{:.3f} mm/s",
                                     record.stroke_m * 1e3, row.forming_height_m * 1e3,
                                     row.punch_force_N * 1e-3, rate * 1e3));
    }
    if (interrupt && record.stop_reason.empty()) {
      outcome.status = RunStatus::interrupted;
      outcome.interrupted_during = "during the stroke";
      break;
    }
  }
  outcome.wall_time_s = seconds_since(run_start);
  return outcome;
}

}  // namespace hgmf::coupling
