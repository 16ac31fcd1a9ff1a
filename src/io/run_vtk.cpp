#include "io/run_vtk.hpp"

#include <array>

#include <fmt/format.h>

#include "fe/conical_tooling.hpp"
#include "io/run_outputs.hpp"
#include "io/sphere_vtk.hpp"

namespace hgmf::io {
namespace {

constexpr double profile_spacing_m = 0.25e-3;  ///< tool arcs sampled this finely

struct Polyline {
  std::vector<double> r_m, z_m;
  void add(const Vec2 point) {
    r_m.push_back(point.x);
    z_m.push_back(point.y);
  }
};

/// Die, holder, chamber wall and punch (tool_id 0..3, docs/outputs.md) at a stroke.
std::vector<Polyline> tool_polylines(const coupling::CoupledSpec& spec, const double stroke_m) {
  std::vector<Polyline> tools(4);
  for (const Vec2 point : fe::sample_profile(fe::die_profile(spec.tooling), profile_spacing_m))
    tools[0].add(point);
  for (const Vec2 point : fe::sample_profile(fe::holder_profile(spec.tooling), profile_spacing_m))
    tools[1].add(point);
  // The chamber wall rises from the holder's inner edge; the punch starts on the bed's top.
  const double chamber_r = spec.tooling.holder_inner_radius_m;
  const double bed_top = spec.tooling.sheet_thickness_m + spec.bed.height_m;
  tools[2].add({chamber_r, spec.tooling.holder_gap_m});
  tools[2].add({chamber_r, bed_top + 0.2 * spec.bed.height_m});
  tools[3].add({0.0, bed_top - stroke_m});
  tools[3].add({chamber_r, bed_top - stroke_m});
  return tools;
}

std::string stage_file(const std::string& series, const int stage, const char* extension) {
  return fmt::format("{}/stage_{}.{}", series, stage, extension);
}

}  // namespace

std::vector<std::string> RunVtkSeries::folders(const bool with_contacts, const bool with_spheres) {
  std::vector<std::string> names{"particles", "sheet", "sheet_3d", "tools", "tools_3d"};
  if (with_contacts) names.insert(names.begin() + 1, "contacts");
  if (with_spheres) names.emplace_back("spheres");
  return names;
}

std::vector<std::string> RunVtkSeries::collections(const bool with_contacts,
                                                   const bool with_spheres) {
  std::vector<std::string> names;
  for (const std::string& series : folders(with_contacts, with_spheres))
    names.push_back(series + ".pvd");
  return names;
}

std::vector<std::string> RunVtkSeries::stage_files(const int stage_index, const bool with_contacts,
                                                   const bool with_spheres) {
  std::vector<std::string> files;
  for (const std::string& series : folders(with_contacts, with_spheres)) {
    files.push_back(stage_file(series, stage_index, series.ends_with("_3d") ? "vtu" : "vtp"));
  }
  return files;
}

RunVtkSeries::RunVtkSeries(const std::filesystem::path& folder, const coupling::CoupledSpec& spec,
                           const bool with_contacts, const double pressure_window_m)
    : folder_(folder),
      spec_(spec),
      with_contacts_(with_contacts),
      pressure_window_m_(pressure_window_m),
      with_spheres_(spec.bed_geometry == coupling::BedGeometry::sector),
      particles_(folder / "particles.pvd"),
      contacts_(folder / "contacts.pvd"),
      sheet_(folder / "sheet.pvd"),
      sheet_3d_(folder / "sheet_3d.pvd"),
      tools_(folder / "tools.pvd"),
      tools_3d_(folder / "tools_3d.pvd"),
      spheres_(folder / "spheres.pvd") {
  for (const std::string& series : folders(with_contacts, with_spheres_))
    std::filesystem::create_directories(folder / series);
}

void RunVtkSeries::write_stage(const coupling::Stage& stage,
                               const coupling::StageSnapshot& snapshot) {
  const double time_mm = stage.stroke_m * 1e3;  // ParaView's time: the stroke in mm

  // Particles.
  const std::size_t n_particles = snapshot.particles.size();
  std::vector<double> x(n_particles), y(n_particles), radius(n_particles), vx(n_particles),
      vy(n_particles), fx(n_particles), fy(n_particles), force_magnitude(n_particles),
      normal_sum(n_particles), mean_stress(n_particles), spin(n_particles);
  std::vector<std::int32_t> ids(n_particles);
  for (std::size_t i = 0; i < n_particles; ++i) {
    const auto& particle = snapshot.particles[i];
    x[i] = particle.position_m.x;
    y[i] = particle.position_m.y;
    radius[i] = particle.radius_m;
    vx[i] = particle.velocity_m_per_s.x;
    vy[i] = particle.velocity_m_per_s.y;
    fx[i] = particle.contact_force_N_per_m.x;
    fy[i] = particle.contact_force_N_per_m.y;
    force_magnitude[i] = norm(particle.contact_force_N_per_m);
    normal_sum[i] = particle.force_N_per_m;
    mean_stress[i] = particle.mean_stress_Pa;
    spin[i] = particle.spin_rad_per_s;
    ids[i] = static_cast<std::int32_t>(particle.id);
  }
  // force_N_per_m is the resultant of the particle's contact forces; the sum of their
  // normal magnitudes (what loads the particle) and the mean stress come beside it.
  vtk::ParticleArrays particles{x,
                                y,
                                radius,
                                vx,
                                vy,
                                fx,
                                fy,
                                {{"force_magnitude_N_per_m", force_magnitude, 1},
                                 {"contact_force_sum_N_per_m", normal_sum, 1},
                                 {"mean_stress_Pa", mean_stress, 1},
                                 {"angular_velocity_rad_per_s", spin, 1}}};
  vtk::PolyData particle_data = vtk::particle_polydata(particles, vtk::ScalarType::float32);
  particle_data.point_data.push_back(vtk::int32_array("id", ids));
  const std::string particle_file = stage_file("particles", stage.index, "vtp");
  vtk::write_vtp(folder_ / particle_file, particle_data);
  particles_.add(time_mm, folder_ / particle_file);

  if (with_contacts_) write_contacts(stage, snapshot);
  write_sheet_and_tools(stage, snapshot);
  if (with_spheres_) write_spheres(stage, snapshot);
}

void RunVtkSeries::write_spheres(const coupling::Stage& stage,
                                 const coupling::StageSnapshot& snapshot) {
  // The simulated sector and its copies round the axis (copy 0 the sector itself): the
  // periodic sector's turns, or the quadrant's reflections across its two mirror planes.
  const std::array<std::array<double, 2>, 2> quadrant_planes{{{0.0, 1.0}, {1.0, 0.0}}};
  const vtk::SectorCopies copies =
      snapshot.sphere_periodic_sector_rad > 0.0
          ? vtk::periodic_sector_copies(snapshot.sphere_periodic_sector_rad)
          : vtk::mirror_plane_copies(quadrant_planes);
  const vtk::SphereArrayStorage arrays = vtk::sphere_arrays_of(snapshot.spheres);
  const std::string file = stage_file("spheres", stage.index, "vtp");
  vtk::write_vtp(folder_ / file,
                 vtk::sphere_polydata(arrays.view(), copies, vtk::ScalarType::float32));
  spheres_.add(stage.stroke_m * 1e3, folder_ / file);
}

void RunVtkSeries::write_contacts(const coupling::Stage& stage,
                                  const coupling::StageSnapshot& snapshot) {
  const double time_mm = stage.stroke_m * 1e3;
  // The force-chain network.
  const std::size_t n_contacts = snapshot.contacts.size();
  std::vector<double> x1(n_contacts), y1(n_contacts), x2(n_contacts), y2(n_contacts),
      normal(n_contacts);
  for (std::size_t i = 0; i < n_contacts; ++i) {
    const auto& contact = snapshot.contacts[i];
    x1[i] = contact.from_m.x;
    y1[i] = contact.from_m.y;
    x2[i] = contact.to_m.x;
    y2[i] = contact.to_m.y;
    normal[i] = contact.force_N_per_m;
  }
  const std::string contact_file = stage_file("contacts", stage.index, "vtp");
  vtk::write_vtp(folder_ / contact_file, vtk::contact_polydata({x1, y1, x2, y2, normal, {}}));
  contacts_.add(time_mm, folder_ / contact_file);
}

void RunVtkSeries::write_sheet_and_tools(const coupling::Stage& stage,
                                         const coupling::StageSnapshot& snapshot) {
  const double time_mm = stage.stroke_m * 1e3;
  // The sheet: a polyline through the element mid-points from the pole outwards, the element
  // results as point data.  A node on the axis (r = 0, at the first element's height, with
  // its values: by symmetry every field has a zero slope at the pole) closes the revolved
  // surface there.  The bead pressure is that of pressure.csv (raw and window mean) inside
  // the chamber, 0 beyond it (no beads under the holder).
  const std::size_t n_elements = stage.sheet.size();
  const std::size_t n_nodes = n_elements + (n_elements > 0 ? 1 : 0);
  std::vector<double> r(n_nodes), z(n_nodes), thickness(n_nodes), major(n_nodes), minor(n_nodes),
      plastic(n_nodes), flc(n_nodes), initial_r(n_nodes), thinning(n_nodes), wrinkle(n_nodes),
      meridional(n_nodes, 0.0), hoop(n_nodes, 0.0), pressure(n_nodes, 0.0),
      pressure_mean(n_nodes, 0.0), through_thickness(n_nodes, 0.0);
  const std::vector<double> raw_pressure = pressure_profile_Pa(stage);
  const std::vector<double> mean_pressure = window_mean_pressure_Pa(stage, pressure_window_m_);
  for (std::size_t node = 0; node < n_nodes; ++node) {
    const std::size_t i = node == 0 ? 0 : node - 1;
    const auto& element = stage.sheet[i];
    r[node] = node == 0 ? 0.0 : element.r_m;
    z[node] = element.z_m;
    thickness[node] = element.thickness_m;
    major[node] = element.major_strain;
    minor[node] = element.minor_strain;
    plastic[node] = element.eq_plastic_strain;
    flc[node] = element.flc_ratio;
    initial_r[node] = node == 0 ? 0.0 : element.initial_radius_m;
    thinning[node] = thinning_percent(element.thickness_m, spec_.tooling.sheet_thickness_m);
    wrinkle[node] = element.wrinkle_height_m;
    through_thickness[node] = element.through_thickness_stress_Pa;
    if (i < snapshot.meridional_stress_Pa.size())
      meridional[node] = snapshot.meridional_stress_Pa[i];
    if (i < snapshot.hoop_stress_Pa.size()) hoop[node] = snapshot.hoop_stress_Pa[i];
    if (i < raw_pressure.size()) {
      pressure[node] = raw_pressure[i];
      pressure_mean[node] = mean_pressure[i];
    }
  }
  vtk::Generatrix generatrix{r,
                             z,
                             {{"thickness_m", thickness, 1},
                              {"major_strain", major, 1},
                              {"minor_strain", minor, 1},
                              {"eq_plastic_strain", plastic, 1},
                              {"flc_ratio", flc, 1},
                              {"initial_radius_m", initial_r, 1},
                              {"thinning_percent", thinning, 1},
                              {"wrinkle_height_m", wrinkle, 1},
                              {"meridional_stress_Pa", meridional, 1},
                              {"hoop_stress_Pa", hoop, 1},
                              {"through_thickness_stress_Pa", through_thickness, 1},
                              {"bead_pressure_Pa", pressure, 1},
                              {"bead_pressure_mean_Pa", pressure_mean, 1}},
                             {}};
  const std::string sheet_file = stage_file("sheet", stage.index, "vtp");
  vtk::write_vtp(folder_ / sheet_file, vtk::generatrix_polydata(generatrix));
  sheet_.add(time_mm, folder_ / sheet_file);
  const std::string sheet_3d_file = stage_file("sheet_3d", stage.index, "vtu");
  vtk::write_vtu(folder_ / sheet_3d_file, vtk::revolve_generatrix(generatrix, {}));
  sheet_3d_.add(time_mm, folder_ / sheet_3d_file);

  // Tools, with the punch where it is at this stage.
  const std::vector<Polyline> polylines = tool_polylines(spec_, stage.stroke_m);
  std::vector<vtk::ToolProfile> profiles;
  for (const auto& polyline : polylines) profiles.push_back({polyline.r_m, polyline.z_m});
  const std::string tools_file = stage_file("tools", stage.index, "vtp");
  vtk::write_vtp(folder_ / tools_file, vtk::tool_profiles_polydata(profiles));
  tools_.add(time_mm, folder_ / tools_file);
  const std::string tools_3d_file = stage_file("tools_3d", stage.index, "vtu");
  vtk::write_vtu(folder_ / tools_3d_file, vtk::revolve_tool_profiles(profiles, {}));
  tools_3d_.add(time_mm, folder_ / tools_3d_file);
}

}  // namespace hgmf::io
