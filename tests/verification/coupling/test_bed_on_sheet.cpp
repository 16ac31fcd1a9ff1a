// The bed as the coupled run gets it (docs/README.md, the default process): at rest on the sheet,
// the sheet's face carrying the bed's weight, and no particle on the far side of that face, neither
// after the bed generation nor after a short stroke.  The lattice generation used to stop
// on a fixed step budget while the lattice was still collapsing, and to drop the raised
// settling gravity at once (the contacts' stored energy threw the bed off the sheet): the
// sheet then carried under 10 % of the weight (docs/coupling.md, "Bed generation").
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "coupling/process_model.hpp"
#include "coupling/schemes.hpp"
#include "small_case.hpp"

using namespace hgmf;
using namespace hgmf::coupling;

namespace {

/// The sheet wall's height at x (its vertices run in +x).
double face_y_m(const dem::Wall& face, const double x_m) {
  const std::vector<Vec2>& v = face.vertices_m;
  if (x_m <= v.front().x) return v.front().y;
  for (std::size_t k = 0; k + 1 < v.size(); ++k) {
    if (x_m <= v[k + 1].x) {
      const double t = (x_m - v[k].x) / (v[k + 1].x - v[k].x);
      return (1.0 - t) * v[k].y + t * v[k + 1].y;
    }
  }
  return v.back().y;
}

/// Particles whose centre is below the sheet's granule-side face.
int particles_below_face(const ProcessModel& model) {
  const dem::Wall& face = model.slice_bed().dem.wall(model.slice_bed().sheet_wall);
  const dem::ParticleStore& p = model.slice_bed().dem.particles();
  int below = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.position_m[k].y < face_y_m(face, p.position_m[k].x)) ++below;
  }
  return below;
}

double weight_N_per_m(const ProcessModel& model) {
  double mass = 0.0;
  for (const double m : model.slice_bed().dem.particles().mass_kg_per_m) mass += m;
  return -mass * model.slice_bed().dem.settings().gravity_m_per_s2.y;
}

}  // namespace

TEST(BedOnSheet, SheetCarriesTheSettledBedAndNothingPassesItsFace) {
  const CoupledSpec spec = test_cases::small_case();
  const std::unique_ptr<ProcessModel> model = build_process_model(spec);
  EXPECT_TRUE(model->bed_settled);
  EXPECT_EQ(particles_below_face(*model), 0);
  // The model gets the bed without its contacts (model_from_bed): one step finds them and
  // their forces.
  model->slice_bed().dem.step(1);
  const double weight = weight_N_per_m(*model);
  const double on_sheet =
      -model->slice_bed().dem.wall(model->slice_bed().sheet_wall).force_N_per_m.y;
  std::printf("bed weight %.3f N/m, on the sheet %.3f N/m (%.1f %%), %ld settling steps\n", weight,
              on_sheet, 100.0 * on_sheet / weight, model->settling_steps);
  // The rest goes to the chamber wall by friction (a few per cent at most).
  EXPECT_NEAR(on_sheet / weight, 1.0, 0.05);

  // A short stroke, the concurrent scheme's loop: still nothing below the face.
  dem::Wall& punch = model->slice_bed().dem.wall(model->slice_bed().punch_wall);
  punch.drive = dem::WallDrive::velocity;
  punch.velocity_m_per_s = {0.0, -spec.process.simulated_punch_speed_m_per_s};
  const double dt = model->slice_bed().dem.time_step_s();
  while (punch_stroke_m(*model) < 0.5e-3) {
    update_sheet_wall(*model, true);
    model->slice_bed().dem.step(1);
    apply_bed_loads(*model);
    model->sheet->step(dt);
  }
  EXPECT_EQ(particles_below_face(*model), 0);
  // By now most of the punch's load reaches the sheet (the rest: chamber friction, and
  // the bed's compaction under a moving punch).
  const double punch_N_per_m =
      model->slice_bed().dem.wall(model->slice_bed().punch_wall).force_N_per_m.y;
  const double sheet_N_per_m =
      -model->slice_bed().dem.wall(model->slice_bed().sheet_wall).force_N_per_m.y;
  std::printf("at S = 0.5 mm: punch %.1f N/m, sheet %.1f N/m\n", punch_N_per_m, sheet_N_per_m);
  EXPECT_GT(sheet_N_per_m, 0.25 * punch_N_per_m);
}
