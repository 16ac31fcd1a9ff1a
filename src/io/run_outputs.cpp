#include "io/run_outputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/constants.hpp"
#include "coupling/part_limit.hpp"
#include "io/atomic_file.hpp"
#include "io/csv.hpp"
#include "io/pressure_window.hpp"

namespace hgmf::io {

void write_history_csv(const std::filesystem::path& file, const coupling::RunRecord& record) {
  CsvTable table({"stroke_mm",
                  "forming_height_mm",
                  "punch_force_kN",
                  "flange_diameter_ratio",
                  "physical_time_s",
                  "max_flc_ratio",
                  "min_thickness_mm",
                  "inertial_number",
                  "sheet_kinetic_to_internal",
                  "sheet_load_kN",
                  "die_reaction_kN",
                  "holder_reaction_kN",
                  "chamber_reaction_kN",
                  "balance_error",
                  "slice_balance_error",
                  "wrinkling_load_ratio",
                  "wrinkle_waves",
                  "wrinkle_height_max_mm",
                  "wrinkle_restraint_bending_kN",
                  "wrinkle_restraint_friction_kN",
                  "bed_on_free_sheet_kN",
                  "bed_on_backed_sheet_kN",
                  "bed_unbalanced_kN"});
  for (const coupling::HistoryRow& row : record.history) {
    table.add_row({row.stroke_m * 1e3,
                   row.forming_height_m * 1e3,
                   row.punch_force_N * 1e-3,
                   row.flange_diameter_ratio,
                   row.physical_time_s,
                   row.max_flc_ratio,
                   row.min_thickness_m * 1e3,
                   row.inertial_number,
                   row.sheet_kinetic_to_internal,
                   row.balance.bed_on_sheet_N * 1e-3,
                   row.balance.die_N * 1e-3,
                   row.balance.holder_N * 1e-3,
                   row.balance.chamber_N * 1e-3,
                   row.balance.total_error(),
                   row.balance.slice_error(),
                   row.wrinkling_load_ratio,
                   std::int64_t{row.wrinkle_waves},
                   row.wrinkle_height_max_m * 1e3,
                   row.wrinkle_restraint_bending_N * 1e-3,
                   row.wrinkle_restraint_friction_N * 1e-3,
                   row.balance.bed_on_free_sheet_N * 1e-3,
                   row.balance.bed_on_backed_sheet_N * 1e-3,
                   row.balance.bed_unbalanced_N() * 1e-3});
  }
  table.write(file);
}

double thinning_percent(const double thickness_m, const double initial_thickness_m) noexcept {
  return 100.0 * (initial_thickness_m - thickness_m) / initial_thickness_m;
}

void write_sheet_csv(const std::filesystem::path& file, const coupling::RunRecord& record,
                     const double initial_thickness_m) {
  CsvTable table({"stage", "forming_height_mm", "initial_radius_mm", "r_mm", "z_mm", "arc_mm",
                  "thickness_mm", "major_strain", "minor_strain", "eq_plastic_strain", "flc_ratio",
                  "stroke_mm", "zone", "thinning_percent", "wrinkle_height_mm",
                  "through_thickness_stress_MPa"});
  for (const coupling::Stage& stage : record.stages) {
    for (const coupling::SheetRow& row : stage.sheet) {
      table.add_row({std::int64_t{stage.index}, stage.forming_height_m * 1e3,
                     row.initial_radius_m * 1e3, row.r_m * 1e3, row.z_m * 1e3, row.arc_m * 1e3,
                     row.thickness_m * 1e3, row.major_strain, row.minor_strain,
                     row.eq_plastic_strain, row.flc_ratio, stage.stroke_m * 1e3, row.zone,
                     thinning_percent(row.thickness_m, initial_thickness_m),
                     row.wrinkle_height_m * 1e3, row.through_thickness_stress_Pa * 1e-6});
    }
  }
  table.write(file);
}

std::vector<double> pressure_arc_lengths_m(const coupling::Stage& stage) {
  // The pressure points are the sheet's elements from the pole out to the chamber wall, in
  // the order of the stage's sheet rows (coupled_run.cpp, pressure_profile).
  std::vector<double> arc(stage.pressure.size(), 0.0);
  for (std::size_t i = 0; i < arc.size(); ++i) {
    if (i < stage.sheet.size()) {
      arc[i] = stage.sheet[i].arc_m;
    } else if (i > 0) {  // not met: a radial step as the fallback keeps arc increasing
      arc[i] = arc[i - 1] + std::abs(stage.pressure[i].r_m - stage.pressure[i - 1].r_m);
    }
  }
  return arc;
}

std::vector<double> pressure_profile_Pa(const coupling::Stage& stage) {
  std::vector<double> raw;
  raw.reserve(stage.pressure.size());
  for (const coupling::PressurePoint& point : stage.pressure) raw.push_back(point.pressure_Pa);
  return raw;
}

std::vector<double> window_mean_pressure_Pa(const coupling::Stage& stage, const double window_m) {
  return window_mean_pressure(pressure_arc_lengths_m(stage), pressure_profile_Pa(stage), window_m);
}

void write_pressure_csv(const std::filesystem::path& file, const coupling::RunRecord& record,
                        const double window_m) {
  CsvTable table({"stage", "forming_height_mm", "r_mm", "pressure_MPa", "stroke_mm",
                  "pressure_plus_r_MPa", "pressure_minus_r_MPa", "arc_mm", "pressure_mean_MPa",
                  "pressure_window_mm"});
  for (const coupling::Stage& stage : record.stages) {
    const std::vector<double> arc = pressure_arc_lengths_m(stage);
    const std::vector<double> mean = window_mean_pressure_Pa(stage, window_m);
    for (std::size_t i = 0; i < stage.pressure.size(); ++i) {
      const coupling::PressurePoint& point = stage.pressure[i];
      table.add_row({std::int64_t{stage.index}, stage.forming_height_m * 1e3, point.r_m * 1e3,
                     point.pressure_Pa * 1e-6, stage.stroke_m * 1e3,
                     point.pressure_plus_r_Pa * 1e-6, point.pressure_minus_r_Pa * 1e-6,
                     arc[i] * 1e3, mean[i] * 1e-6, window_m * 1e3});
    }
  }
  table.write(file);
}

std::vector<std::string> stage_snapshot_files(const int stage_index) {
  return {fmt::format("contacts_stage{}.csv", stage_index),
          fmt::format("particles_stage{}.csv", stage_index)};
}

void write_stage_snapshot(const std::filesystem::path& folder, const coupling::Stage& stage,
                          const coupling::StageSnapshot& snapshot) {
  CsvTable contacts({"x1_mm", "y1_mm", "x2_mm", "y2_mm", "force_N_per_m"});
  for (const coupling::ContactLine& line : snapshot.contacts) {
    contacts.add_row({line.from_m.x * 1e3, line.from_m.y * 1e3, line.to_m.x * 1e3,
                      line.to_m.y * 1e3, line.force_N_per_m});
  }
  const std::vector<std::string> files = stage_snapshot_files(stage.index);
  contacts.write(folder / files[0]);
  CsvTable particles({"x_mm", "y_mm", "radius_mm", "vx_m_per_s", "vy_m_per_s", "force_N_per_m",
                      "mean_stress_MPa", "id", "angular_velocity_rad_per_s",
                      "contact_force_x_N_per_m", "contact_force_y_N_per_m"});
  for (const auto& p : snapshot.particles) {
    particles.add_row({p.position_m.x * 1e3, p.position_m.y * 1e3, p.radius_m * 1e3,
                       p.velocity_m_per_s.x, p.velocity_m_per_s.y, p.force_N_per_m,
                       p.mean_stress_Pa * 1e-6, std::int64_t{p.id}, p.spin_rad_per_s,
                       p.contact_force_N_per_m.x, p.contact_force_N_per_m.y});
  }
  particles.write(folder / files[1]);
}

std::string summary_json(const coupling::RunOutcome& outcome, const coupling::CoupledSpec& spec,
                         const double total_wall_time_s, const ProgramInfo& program) {
  const coupling::RunRecord& record = outcome.record;
  nlohmann::ordered_json json;
  const coupling::HistoryRow last =
      record.history.empty() ? coupling::HistoryRow{} : record.history.back();
  json["forming_height_mm"] = last.forming_height_m * 1e3;
  json["stroke_mm"] = last.stroke_m * 1e3;
  json["punch_force_max_kN"] = record.punch_force_max_N * 1e-3;
  // Thickness of the formed part at the end (the last stage holds the final sheet).
  double min_t = 0.0;
  double max_t = 0.0;
  double min_t_radius = 0.0;
  double max_flc = 0.0;
  if (!record.stages.empty()) {
    const auto& rows = record.stages.back().sheet;
    min_t = rows.front().thickness_m;
    max_t = min_t;
    min_t_radius = rows.front().initial_radius_m;
    for (const auto& row : rows) {
      if (row.thickness_m < min_t) {
        min_t = row.thickness_m;
        min_t_radius = row.initial_radius_m;
      }
      max_t = std::max(max_t, row.thickness_m);
      max_flc = std::max(max_flc, row.flc_ratio);
    }
  }
  for (const auto& row : record.history) max_flc = std::max(max_flc, row.max_flc_ratio);
  // The formed part inside the die opening, and the flange apart (on the die face).
  double part_min_t = 0.0, part_max_t = 0.0, flange_max_t = 0.0;
  bool part_seen = false;
  if (!record.stages.empty()) {
    for (const auto& row : record.stages.back().sheet) {
      if (row.zone == "flange") flange_max_t = std::max(flange_max_t, row.thickness_m);
      if (row.r_m >= 0.5 * spec.tooling.die_opening_diameter_m) continue;
      part_min_t = part_seen ? std::min(part_min_t, row.thickness_m) : row.thickness_m;
      part_max_t = part_seen ? std::max(part_max_t, row.thickness_m) : row.thickness_m;
      part_seen = true;
    }
  }
  json["min_thickness_mm"] = min_t * 1e3;
  json["min_thickness_initial_radius_mm"] = min_t_radius * 1e3;
  json["thickness_difference_mm"] = (max_t - min_t) * 1e3;
  json["flange_diameter_ratio"] = last.flange_diameter_ratio;
  json["max_flc_ratio"] = max_flc;
  const double t0 = spec.tooling.sheet_thickness_m;
  json["thinning_max_percent"] = record.stages.empty() ? 0.0 : thinning_percent(min_t, t0);
  json["wall_thickness_difference_mm"] = (part_max_t - part_min_t) * 1e3;
  json["flange_thickness_max_mm"] = flange_max_t * 1e3;
  // The flange in the holder gap: whether its rim was pinched, from when, how hard, and the
  // plane-stress identity D_w/D0 = (gap/t0)^-(1+r) where a rim in uniaxial hoop compression
  // meets the gap (Hill-48), so that a D_w/D0 sitting on it can be told from a prediction.
  {
    nlohmann::ordered_json gap;
    const double gap_m = spec.tooling.holder_gap_m;
    const double r_value = spec.sheet.material.r_value(spec.process.temperature_C);
    gap["through_thickness_stress"] =
        spec.sheet.solver.through_thickness_stress ? "face_pressures" : "plane_stress";
    gap["gap_mm"] = gap_m * 1e3;
    gap["rim_meets_gap_flange_diameter_ratio"] = std::pow(gap_m / t0, -(1.0 + r_value));
    // Pinched: a flange element has thickened to the gap (the first saved stage where one
    // has).  The holder's reaction alone does not tell: the sheet leans on the holder's edge
    // round with a few kN from the first millimetres.
    const coupling::Stage* first_pinch = nullptr;
    for (const coupling::Stage& stage : record.stages) {
      for (const auto& row : stage.sheet) {
        if (row.zone == "flange" && row.thickness_m >= gap_m) first_pinch = &stage;
      }
      if (first_pinch != nullptr) break;
    }
    gap["pinched"] = first_pinch != nullptr;
    gap["pinched_from_forming_height_mm"] =
        first_pinch ? nlohmann::ordered_json(first_pinch->forming_height_m * 1e3)
                    : nlohmann::ordered_json(nullptr);
    double squeeze_max_Pa = 0.0;  // over every saved stage: the flange may be drawn in by the end
    for (const coupling::Stage& stage : record.stages) {
      for (const auto& row : stage.sheet) {
        if (row.zone == "flange")
          squeeze_max_Pa = std::max(squeeze_max_Pa, -row.through_thickness_stress_Pa);
      }
    }
    gap["flange_squeeze_max_MPa"] = squeeze_max_Pa * 1e-6;
    gap["final_holder_kN"] = last.balance.holder_N * 1e-3;
    json["flange_gap"] = gap;
  }
  nlohmann::ordered_json wrinkling;
  wrinkling["predicted"] = record.wrinkling.predicted;
  wrinkling["onset_forming_height_mm"] =
      record.wrinkling.predicted ? nlohmann::ordered_json(record.wrinkling.forming_height_m * 1e3)
                                 : nlohmann::ordered_json(nullptr);
  wrinkling["onset_stroke_mm"] = record.wrinkling.predicted
                                     ? nlohmann::ordered_json(record.wrinkling.stroke_m * 1e3)
                                     : nlohmann::ordered_json(nullptr);
  wrinkling["waves_at_onset"] = record.wrinkling.waves;
  wrinkling["height_max_mm"] = record.wrinkle_height_max_m * 1e3;
  wrinkling["final_height_max_mm"] = last.wrinkle_height_max_m * 1e3;
  wrinkling["model"] =
      spec.coupling.flange_wrinkling == coupling::FlangeWrinklingModel::restraint
          ? "restraint"
          : (spec.coupling.flange_wrinkling == coupling::FlangeWrinklingModel::indicator
                 ? "indicator"
                 : "off");
  json["wrinkling"] = wrinkling;
  nlohmann::ordered_json fracture;
  fracture["predicted"] = record.fracture.predicted;
  if (record.fracture.predicted) {
    fracture["forming_height_mm"] = record.fracture.forming_height_m * 1e3;
    fracture["initial_radius_mm"] = record.fracture.initial_radius_m * 1e3;
    fracture["zone"] = record.fracture.zone;
    fracture["stroke_mm"] = record.fracture.stroke_m * 1e3;
  } else {
    fracture["forming_height_mm"] = nullptr;
    fracture["initial_radius_mm"] = nullptr;
    fracture["zone"] = nullptr;
  }
  json["fracture"] = fracture;
  // The part's limit (coupling/part_limit.hpp): flat for sweep.csv, and in full.
  const coupling::PartLimit limit = coupling::part_limit(record, spec);
  json["limit_forming_height_mm"] = limit.forming_height_m * 1e3;
  json["limited_by"] = limit.limited_by;
  nlohmann::ordered_json limit_json;
  limit_json["forming_height_mm"] = limit.forming_height_m * 1e3;
  limit_json["limited_by"] = limit.limited_by;
  limit_json["lower_bound"] = limit.lower_bound;
  limit_json["to_fracture"] =
      spec.process.limits.stop_at_fracture &&
      spec.process.limits.target_forming_height_m >= spec.tooling.cone_depth_m;
  if (limit.lower_bound) {
    limit_json["zone"] = nullptr;
    limit_json["initial_radius_mm"] = nullptr;
    limit_json["strain_ratio"] = nullptr;
    limit_json["strain_path"] = nullptr;
  } else {
    limit_json["zone"] = limit.zone;
    limit_json["initial_radius_mm"] = limit.initial_radius_m * 1e3;
    limit_json["strain_ratio"] = limit.limited_by == "fracture"
                                     ? nlohmann::ordered_json(limit.strain_ratio)
                                     : nlohmann::ordered_json(nullptr);
    limit_json["strain_path"] = limit.strain_path;
  }
  json["limit"] = limit_json;
  json["coupling"] =
      spec.coupling.scheme == coupling::CouplingScheme::staggered ? "staggered" : "concurrent";
  json["wall_time_s"] = total_wall_time_s;
  json["particles"] = outcome.n_particles;
  json["elements"] = outcome.n_elements;
  // Ours.
  json["stop_reason"] = record.stop_reason;
  json["bed_slice"] = spec.bed.section == coupling::SliceSection::full ? "full" : "half";
  if (spec.bed_geometry == coupling::BedGeometry::sector) {
    // The round bed (keys only it writes): bed_porosity is then a volume porosity.
    json["bed_geometry"] = "sector";
    json["bed_sector_angle_deg"] = spec.sector.angle_rad() * 180.0 / pi;
    json["bed_sector_axis"] =
        spec.sector.axis == coupling::SectorBedParameters::Axis::periodic_core ? "core" : "mirror";
  }
  json["timing_s"] = {{"bed_generation", record.bed_seconds},
                      {"dem", record.dem_seconds},
                      {"fe", record.fe_seconds},
                      {"other", record.other_seconds}};
  json["dem_steps"] = record.dem_steps;
  json["fe_steps"] = record.fe_steps;
  json["staggered_increments"] = record.n_increments;
  json["dem_time_step_s"] = outcome.dem_time_step_s;
  json["sheet_mass_scaling"] = outcome.mass_scaling;
  json["time_scale"] = outcome.time_scale;
  json["simulated_punch_speed_m_per_s"] = spec.process.simulated_punch_speed_m_per_s;
  json["max_inertial_number"] = record.max_inertial_number;
  json["max_force_balance_error"] = record.max_balance_error;
  // Medians over the rows where the sheet forms (H >= 1 mm): the typical figures, where
  // the maxima catch the start of forming.
  const auto median_over_forming = [&](const auto& value) {
    std::vector<double> values;
    for (const auto& row : record.history) {
      if (row.forming_height_m >= 1e-3) values.push_back(value(row));
    }
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
  };
  json["median_force_balance_error"] = median_over_forming(
      [](const coupling::HistoryRow& row) { return std::abs(row.balance.total_error()); });
  json["median_slice_damping_share"] = median_over_forming(
      [](const coupling::HistoryRow& row) { return row.balance.slice_error(); });
  json["median_sheet_kinetic_to_internal"] = median_over_forming(
      [](const coupling::HistoryRow& row) { return row.sheet_kinetic_to_internal; });
  json["final_force_balance"] = {{"punch_kN", last.balance.punch_N * 1e-3},
                                 {"sheet_kN", last.balance.bed_on_sheet_N * 1e-3},
                                 {"chamber_kN", last.balance.chamber_N * 1e-3},
                                 {"die_kN", last.balance.die_N * 1e-3},
                                 {"holder_kN", last.balance.holder_N * 1e-3},
                                 {"bed_weight_kN", last.balance.bed_weight_N * 1e-3},
                                 {"total_error", last.balance.total_error()},
                                 {"sheet_error", last.balance.sheet_error()},
                                 {"slice_error", last.balance.slice_error()}};
  json["max_sheet_kinetic_to_internal"] = record.max_kinetic_to_internal;
  json["bed_porosity"] = record.porosity;
  json["bed_porosity_spread"] = record.porosity_spread;
  json["program"] = {{"version", program.version}, {"commit", program.commit}};
  // The bed: generated, reused from the bed cache, or from the checkpoint (a resume).
  json["bed"] = {{"source", outcome.bed_source}, {"cache_key", outcome.bed_cache_key}};
  return json.dump(2) + "\n";
}

}  // namespace hgmf::io
