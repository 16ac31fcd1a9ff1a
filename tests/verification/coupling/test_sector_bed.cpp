// The coupled run with a sector of spheres for its bed (coupling/sector_bed.hpp) on the
// small case (small_case.hpp) with coarser beads:
//  - the ring loads the sheet takes sum to the axial force that the spheres' contacts with
//    the sheet's face exert, counted contact by contact (to rounding);
//  - the bed's axial balance in ring loads closes to rounding once what the beads carry
//    themselves (damping, inertia) is counted, and the hoop part of the walls' loads is
//    small against their radial and axial parts;
//  - both schemes press the punch down and form the sheet downwards;
//  - 1 and 2 threads give the same bits;
//  - the under-compaction fills the quadrant with the spheres its porosity asks for.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "coupling/coupled_run.hpp"
#include "coupling/schemes.hpp"
#include "small_case.hpp"

using namespace hgmf;
using namespace hgmf::coupling;

namespace {

// Beads 15 times their real size (2.1 mm at most) in a quarter sector with periodic
// faces: a few thousand spheres.  The sphere stiffnesses have no case key yet; these are
// the test's own (forces per metre of overlap, a pair's contact two bodies in series): a
// contact of 5e5 N/m takes the bed's forming load at an overlap of a few per cent of a
// diameter.
CoupledSpec sector_case(const SectorBedParameters::Axis axis, const int n_threads = 1) {
  CoupledSpec spec = test_cases::small_case();
  spec.bed_geometry = BedGeometry::sector;
  spec.bed.bed_generation.size_amplification = 15.0;
  spec.sector.axis = axis;
  spec.sector.sector_angle_rad = 0.5 * pi;
  spec.sector.particle_normal_stiffness_N_per_m = 1e6;
  spec.sector.particle_shear_stiffness_N_per_m = 4e5;
  spec.sector.wall_normal_stiffness_N_per_m = 1e6;
  spec.sector.wall_shear_stiffness_N_per_m = 4e5;
  spec.sector.min_spheres_for_threads = 0;  // the threads act at any count
  spec.process.simulated_punch_speed_m_per_s = 1.0;
  spec.process.limits.max_stroke_m = 8e-3;
  spec.process.limits.target_forming_height_m = 20e-3;  // the stroke ends the runs
  // Each settling phase (raised, then real gravity) of the lattice stops here at the latest.
  spec.bed.lattice.max_steps = 10000;
  spec.n_threads = n_threads;
  return spec;
}

double seconds_since(const std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The periodic quarter, concurrent to 6 mm of stroke, built once for the checks below.
constexpr double stroke_m = 6e-3;
struct Pressed {
  std::unique_ptr<ProcessModel> model;
  ForceAccumulator forces;
  double build_s = 0.0;
  double stroke_s = 0.0;
};
Pressed& pressed() {
  static Pressed run = [] {
    Pressed p;
    const CoupledSpec spec = sector_case(SectorBedParameters::Axis::periodic_core);
    validate(spec);
    auto start = std::chrono::steady_clock::now();
    p.model = build_process_model(spec);
    p.build_s = seconds_since(start);
    RunRecord record;
    SchemeTimers timers;
    start = std::chrono::steady_clock::now();
    advance_concurrent(*p.model, spec, stroke_m, record, p.forces, timers);
    p.stroke_s = seconds_since(start);
    return p;
  }();
  return run;
}

const SectorBed& sector_of(const ProcessModel& model) {
  return dynamic_cast<const SectorBed&>(*model.bed);
}

void ring_loads_sum_to_the_spheres_axial_force_on_the_sheet(const ProcessModel& model) {
  const SectorBed& bed = sector_of(model);
  std::vector<Vec2> loads;
  bed.sheet_ring_loads(loads);
  ASSERT_EQ(loads.size(), static_cast<std::size_t>(model.sheet->n_nodes()));
  double ring_sum = 0.0;
  for (const Vec2 load : loads) ring_sum += load.y;
  // Contact by contact: the force on a sphere from the sheet's face, the face taking minus
  // it, as the ring load of the whole ring (2 pi / Theta).
  const dem::SphereWallList& contacts = bed.spheres.revolved_wall_contacts();
  double contact_sum = 0.0;
  std::size_t touching = 0;
  for (std::size_t e = 0; e < contacts.n_entries(); ++e) {
    if (contacts.wall[e] != bed.sheet_wall) continue;
    contact_sum -= contacts.force_N[e].y;
    if (contacts.normal_force_N[e] > 0.0) ++touching;
  }
  contact_sum *= 2.0 * pi / bed.sector_angle_rad;
  EXPECT_GT(touching, 10U);
  ASSERT_LT(contact_sum, 0.0);  // the beads push the sheet down
  EXPECT_NEAR(ring_sum, contact_sum, 1e-12 * std::abs(contact_sum));
}

void bed_balance_closes_and_hoop_loads_are_small(Pressed& p) {
  const SectorBed& bed = sector_of(*p.model);
  const ForceBalance last = measure_forces(*p.model);
  const double carried = bed.carried_by_beads_N();
  ASSERT_GT(last.punch_N, 0.0);
  // punch = sheet + chamber + what the beads carry: every wall's force counted.
  EXPECT_NEAR(last.punch_N - last.bed_on_sheet_N - last.chamber_N - carried, 0.0,
              1e-9 * last.punch_N);
  const ForceBalance mean = p.forces.mean();
  std::printf(
      "sector bed over the stroke: punch %.4g N, bed on sheet %.4g N, chamber %.4g N, "
      "weight %.4g N, bed error %+.3e, sheet error %+.3e\n",
      mean.punch_N, mean.bed_on_sheet_N, mean.chamber_N, bed.weight_N(9.81), mean.bed_error(),
      mean.sheet_error());
  // The hoop parts cancel round a real ring; the sector's walls see what its spheres leave
  // unbalanced in azimuth, a few per cent of the meridian load at most.
  const SectorWallLoads loads = bed.wall_loads();
  for (const auto& [name, ring] :
       {std::pair{"punch", loads.punch}, {"sheet", loads.sheet}, {"chamber", loads.chamber}}) {
    const double meridian = std::hypot(ring.radial_N, ring.axial_N);
    std::printf("  %s: radial %.4g N, axial %.4g N, hoop %.4g N\n", name, ring.radial_N,
                ring.axial_N, ring.hoop_N);
    EXPECT_LT(std::abs(ring.hoop_N), 0.05 * meridian) << name;
  }
}

}  // namespace

// One test for the checks on the concurrent stroke: ctest runs every test in a process of
// its own, and each would build and press the bed again.
TEST(SectorBed, ConcurrentStroke) {
  Pressed& p = pressed();
  const ProcessModel& model = *p.model;
  RecordProperty("spheres", static_cast<int>(model.bed->n_particles()));
  std::printf(
      "sector bed: %zu spheres, built and settled in %.1f s (%ld steps, %s), %.1f mm of "
      "stroke in %.1f s: H = %.3f mm\n",
      model.bed->n_particles(), p.build_s, model.settling_steps,
      model.bed_settled ? "settled" : "NOT settled", stroke_m * 1e3, p.stroke_s,
      forming_height_m(*model.sheet) * 1e3);
  EXPECT_GT(model.bed->n_particles(), 1000U);
  EXPECT_NEAR(punch_stroke_m(model), stroke_m, 1e-6);
  // The pole's lower face has gone below the die face by more than a tenth of a mm.
  EXPECT_GT(forming_height_m(*model.sheet), 1e-4);
  EXPECT_GT(p.forces.mean().punch_N, 0.0);
  {
    SCOPED_TRACE("the ring loads sum to the spheres' axial force on the sheet");
    ring_loads_sum_to_the_spheres_axial_force_on_the_sheet(model);
  }
  {
    SCOPED_TRACE("the bed's balance closes and the hoop loads are small");
    bed_balance_closes_and_hoop_loads_are_small(p);
  }
}

// The staggered scheme on the quadrant between mirror planes.  A whole staggered run from
// the loose lattice to a formed sheet takes minutes (the punch meets the bed some 4 mm
// down, and every loaded increment relaxes the sheet for tens of thousands of steps), so
// the concurrent scheme brings the punch onto the bed and two staggered increments of
// 0.25 mm go on from there (1 mm increments overshoot: the relaxed sheet runs away under
// the dead load of a bed the punch has just compacted, the scheme's known need of small dS).
TEST(SectorBed, StaggeredSchemeFormsTheSheetFurtherDownwards) {
  CoupledSpec spec = sector_case(SectorBedParameters::Axis::mirror_quadrant);
  spec.coupling.scheme = CouplingScheme::staggered;
  spec.coupling.stroke_increment_m = 0.25e-3;
  validate(spec);
  const auto model = build_process_model(spec);
  RunRecord record;
  ForceAccumulator concurrent_forces;
  SchemeTimers timers;
  advance_concurrent(*model, spec, 4.5e-3, record, concurrent_forces, timers);
  const double height_before_m = forming_height_m(*model->sheet);
  ForceAccumulator forces;
  StaggeredIncrement increment;
  for (const double target : {4.75e-3, 5e-3})
    increment = advance_staggered(*model, spec, target, record, forces, timers);
  const ForceBalance last = forces.mean();
  const double height_m = forming_height_m(*model->sheet);
  std::printf(
      "staggered quadrant: %zu spheres, H %.3f mm at 4.5 mm of stroke, %.3f mm at 5 mm; "
      "punch %.4g N, bed error %+.3e, sheet error %+.3e; last increment: %ld punch + "
      "%ld settling steps, FE %ld steps%s\n",
      model->bed->n_particles(), height_before_m * 1e3, height_m * 1e3, last.punch_N,
      last.bed_error(), last.sheet_error(), increment.punch_steps, increment.settle_steps,
      increment.relaxation.steps, increment.relaxation.converged ? "" : " (NOT converged)");
  EXPECT_NEAR(punch_stroke_m(*model), 5e-3, 1e-6);
  EXPECT_GT(height_before_m, 1e-4);
  EXPECT_GT(height_m, height_before_m);
  EXPECT_GT(last.punch_N, 0.0);
}

TEST(SectorBed, OneAndTwoThreadsGiveTheSameBits) {
  const auto press = [](const int n_threads) {
    CoupledSpec spec = sector_case(SectorBedParameters::Axis::periodic_core, n_threads);
    spec.bed.lattice.max_steps = 2000;  // the same few steps on both: settled or not
    auto model = build_process_model(spec);
    RunRecord record;
    ForceAccumulator forces;
    SchemeTimers timers;
    advance_concurrent(*model, spec, 0.2e-3, record, forces, timers);
    return model;
  };
  const auto one = press(1);
  const auto two = press(2);
  const dem::SphereStore& a = sector_of(*one).spheres.spheres();
  const dem::SphereStore& b = sector_of(*two).spheres.spheres();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a.id[k], b.id[k]);
    EXPECT_EQ(a.position_m[k].x, b.position_m[k].x);
    EXPECT_EQ(a.position_m[k].y, b.position_m[k].y);
    EXPECT_EQ(a.position_m[k].z, b.position_m[k].z);
  }
  const fe::SheetState& sa = one->sheet->state();
  const fe::SheetState& sb = two->sheet->state();
  for (std::size_t k = 0; k < sa.z_m.size(); ++k) {
    EXPECT_EQ(sa.r_m[k], sb.r_m[k]);
    EXPECT_EQ(sa.z_m[k], sb.z_m[k]);
  }
}

// bed.generation = under_compaction: the sphere bed generation fills the quadrant with as
// many spheres as the bed height holds at the target volume porosity, counted here from the
// sizes alone; every sphere lies inside the quadrant, on the sheet, below the punch; the
// porosity the model reports matches the solid volume counted sphere by sphere.
TEST(SectorBed, UnderCompactionFillsTheQuadrant) {
  CoupledSpec spec = sector_case(SectorBedParameters::Axis::mirror_quadrant);
  spec.bed.generation = BedParameters::Generation::under_compaction;
  spec.bed.bed_generation.size_amplification = 20.0;  // a couple of thousand spheres
  spec.sector.target_porosity = 0.36;
  validate(spec);
  const std::vector<double> diameters = spec.bed.diameters_m();
  const std::vector<double>& ratio = spec.bed.bed_generation.number_ratio;
  double ratio_sum = 0.0;
  double mean_volume = 0.0;
  for (std::size_t k = 0; k < diameters.size(); ++k) {
    ratio_sum += ratio[k];
    mean_volume += ratio[k] * pi / 6.0 * diameters[k] * diameters[k] * diameters[k];
  }
  mean_volume /= ratio_sum;
  const double radius = spec.tooling.holder_inner_radius_m;
  const double quadrant_volume = 0.25 * pi * radius * radius * spec.bed.height_m;
  const auto expected =
      static_cast<std::size_t>((1.0 - spec.sector.target_porosity) * quadrant_volume / mean_volume);
  EXPECT_EQ(estimate_bed(spec).n_particles, expected);

  const auto model = build_process_model(spec);
  const auto& bed = dynamic_cast<const SectorBed&>(*model->bed);
  const dem::SphereStore& spheres = bed.spheres.spheres();
  ASSERT_EQ(spheres.size(), expected);
  const double floor = spec.tooling.sheet_thickness_m;
  double solid = 0.0;
  double top = floor;
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const Vec3 c = spheres.position_m[k];
    const double r = spheres.radius_m[k];
    const double tolerance = 0.05 * r;  // contact overlaps
    EXPECT_GT(c.x, r - tolerance);
    EXPECT_GT(c.z, r - tolerance);
    EXPECT_LT(std::hypot(c.x, c.z), radius - r + tolerance);
    EXPECT_GT(c.y, floor + r - tolerance);
    solid += 4.0 / 3.0 * pi * r * r * r;
    top = std::max(top, c.y + r);
  }
  EXPECT_GE(model->bed->punch_y_m(), top);
  // The bulk porosity n_b up to the highest top H: the reported one covers H' = H - d_max,
  // whose solid lies between the whole solid less a full top slab and the whole solid, so
  // 1 - (1 - n_b) H / H' <= n <= n_b H / H' (1e-3: the beads' overlaps with the walls).
  const double height = top - floor;
  const double bulk = 1.0 - solid / (0.25 * pi * radius * radius * height);
  const double d_max = *std::max_element(diameters.begin(), diameters.end());
  const double measured_height = height - d_max;
  EXPECT_LE(model->porosity, bulk * height / measured_height + 1e-3);
  EXPECT_GE(model->porosity, 1.0 - (1.0 - bulk) * height / measured_height - 1e-3);
  EXPECT_GT(model->porosity_spread, 0.0);
  EXPECT_LT(model->porosity_spread, 0.05);
}
