// A resumed run continues bit for bit as the uninterrupted one, for every bed generation
// (lattice, under-compaction), both coupling schemes and both slices: interrupted at a
// record point, within an interval (the schemes poll every 100 steps; the run goes back to
// its last record point) and during the bed generation (the checkpoint then holds no
// state and the resume generates the seeded bed again).  The under-compaction bed leaves
// its temporary platens in the DEM as inactive walls, which a model rebuilt for a resume
// never has: its resume used to be refused ("the checkpoint's walls do not match the
// model").  The command line's own test (tests/cli/test_resume.py) does the same with
// signals and compares every output file.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/coupled_run.hpp"
#include "small_case.hpp"

using namespace hgmf;
using namespace hgmf::coupling;

namespace {

using Generation = BedParameters::Generation;

struct Variant {
  Generation generation;
  CouplingScheme scheme;
  SliceSection section;
  auto operator<=>(const Variant&) const = default;
};

std::string variant_name(const Variant& variant) {
  return std::string(variant.generation == Generation::lattice ? "Lattice" : "UnderCompaction") +
         (variant.scheme == CouplingScheme::concurrent ? "Concurrent" : "Staggered") +
         (variant.section == SliceSection::half ? "Half" : "Full");
}

// gtest prints the parameter by its name.
[[maybe_unused]] void PrintTo(const Variant& variant, std::ostream* out) {
  *out << variant_name(variant);
}

std::vector<Variant> every_variant() {
  std::vector<Variant> variants;
  for (const Generation generation : {Generation::lattice, Generation::under_compaction})
    for (const CouplingScheme scheme : {CouplingScheme::concurrent, CouplingScheme::staggered})
      for (const SliceSection section : {SliceSection::half, SliceSection::full})
        variants.push_back({generation, scheme, section});
  return variants;
}

/// The small case, lower (10 mm of bed: about 1,200 particles in the half slice) and
/// shorter (1 mm of stroke, records and staggered increments every 0.25 mm, stages every
/// 0.5 mm): a few seconds.
CoupledSpec resume_case(const Variant& variant) {
  CoupledSpec spec = test_cases::small_case();
  spec.bed.height_m = 0.010;
  spec.bed.generation = variant.generation;
  spec.coupling.scheme = variant.scheme;
  spec.bed.section = variant.section;
  // To the stroke limit: a staggered increment of this low bed pushes the sheet some 4 mm
  // deep at once, past the small case's 2 mm target.
  spec.process.limits.max_stroke_m = 1.0e-3;
  spec.process.limits.target_forming_height_m = 30e-3;
  spec.coupling.stroke_increment_m = 0.25e-3;
  spec.coupling.stage_interval_m = 0.5e-3;
  return spec;
}

const CheckpointIdentity identity{42, "resume test"};

const RunOutcome& baseline(const Variant& variant) {
  static std::map<Variant, RunOutcome> outcomes;
  auto found = outcomes.find(variant);
  if (found == outcomes.end())
    found = outcomes.emplace(variant, run_coupled(resume_case(variant), test_cases::test_flc(), {}))
                .first;
  return found->second;
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

/// Every recorded number, bit for bit (the wall-clock split aside).
void expect_same_record(const RunRecord& resumed, const RunRecord& whole) {
  EXPECT_TRUE(same_bytes(resumed.history, whole.history)) << "history";
  ASSERT_EQ(resumed.stages.size(), whole.stages.size());
  for (std::size_t s = 0; s < whole.stages.size(); ++s) {
    const Stage& a = resumed.stages[s];
    const Stage& b = whole.stages[s];
    EXPECT_EQ(a.index, b.index);
    EXPECT_EQ(a.stroke_m, b.stroke_m) << s;
    EXPECT_TRUE(same_bytes(a.pressure, b.pressure)) << "pressure of stage " << s;
    ASSERT_EQ(a.sheet.size(), b.sheet.size());
    for (std::size_t e = 0; e < b.sheet.size(); ++e) {
      const SheetRow& x = a.sheet[e];
      const SheetRow& y = b.sheet[e];
      EXPECT_TRUE(x.r_m == y.r_m && x.z_m == y.z_m && x.thickness_m == y.thickness_m &&
                  x.major_strain == y.major_strain && x.minor_strain == y.minor_strain &&
                  x.eq_plastic_strain == y.eq_plastic_strain && x.flc_ratio == y.flc_ratio &&
                  x.arc_m == y.arc_m && x.zone == y.zone)
          << "stage " << s << " element " << e;
    }
  }
  EXPECT_EQ(resumed.stop_reason, whole.stop_reason);
  EXPECT_EQ(resumed.dem_steps, whole.dem_steps);
  EXPECT_EQ(resumed.fe_steps, whole.fe_steps);
  EXPECT_EQ(resumed.n_increments, whole.n_increments);
  EXPECT_EQ(resumed.punch_force_max_N, whole.punch_force_max_N);
  EXPECT_EQ(resumed.max_inertial_number, whole.max_inertial_number);
  EXPECT_EQ(resumed.max_balance_error, whole.max_balance_error);
  EXPECT_EQ(resumed.porosity, whole.porosity);
  EXPECT_EQ(resumed.fracture.predicted, whole.fracture.predicted);
}

/// Runs with `interrupt(records so far)` polled, keeps the last checkpoint handed out, then
/// resumes from it and compares with the uninterrupted run `whole`.
void interrupt_and_resume(const CoupledSpec& spec, const RunRecord& whole,
                          const std::function<bool(int)>& interrupt,
                          const std::string& expected_phase, const bool expect_state) {
  std::string checkpoint;
  int records = 0;
  RunCallbacks callbacks;
  callbacks.on_record = [&](const RunRecord&) { ++records; };
  callbacks.interrupt_requested = [&]() { return interrupt(records); };
  callbacks.on_checkpoint = [&](const std::string& bytes) { checkpoint = bytes; };
  const RunOutcome stopped = run_coupled(spec, test_cases::test_flc(), callbacks, {}, identity);
  ASSERT_EQ(stopped.status, RunStatus::interrupted);
  EXPECT_EQ(stopped.interrupted_during, expected_phase);
  ASSERT_FALSE(checkpoint.empty());
  EXPECT_EQ(parse_checkpoint(checkpoint).has_state, expect_state);
  const RunOutcome resumed = run_coupled(spec, test_cases::test_flc(), {}, checkpoint, identity);
  ASSERT_EQ(resumed.status, RunStatus::finished);
  expect_same_record(resumed.record, whole);
}

void interrupt_and_resume(const Variant& variant, const std::function<bool(int)>& interrupt,
                          const std::string& expected_phase, const bool expect_state) {
  interrupt_and_resume(resume_case(variant), baseline(variant).record, interrupt, expected_phase,
                       expect_state);
}

/// The first poll after the second record point (the record point's own poll).
std::function<bool(int)> at_second_record_point() {
  auto polls_after_record = std::make_shared<int>(0);
  auto seen = std::make_shared<int>(-1);
  return [=](const int records) {
    if (records != *seen) {
      *seen = records;
      *polls_after_record = 0;
    }
    return records >= 2 && ++*polls_after_record == 1;
  };
}

class Resume : public testing::TestWithParam<Variant> {};

// One test per variant (each ctest test is a process of its own: the baseline is shared
// only within a test).  The interrupts within an interval and within the generation are
// checked for the default generation (under-compaction), whose resume was broken, in the
// half slice (the interval's and the generation's code is the same for both slices; the
// generation's interrupt for the concurrent scheme only, the generation being the same for
// both schemes); the other variants check the record point.
TEST_P(Resume, BitForBitAfterAnInterrupt) {
  ASSERT_EQ(baseline(GetParam()).status, RunStatus::finished);
  ASSERT_GE(baseline(GetParam()).record.history.size(), 4U);
  {
    SCOPED_TRACE("at the second record point (the run asks there too)");
    int polls_after_record = 0;
    int seen = -1;
    interrupt_and_resume(
        GetParam(),
        [&](const int records) {
          if (records != seen) {
            seen = records;
            polls_after_record = 0;
          }
          // The first poll after a record is the record point's own.
          return records >= 2 && ++polls_after_record == 1;
        },
        "during the stroke", true);
  }
  // The interval's interrupt is the same code for both slices.
  if (GetParam().generation != Generation::under_compaction) return;
  if (GetParam().section != SliceSection::half) return;
  {
    SCOPED_TRACE("within the second interval: back to the first record point");
    int polls = 0;
    interrupt_and_resume(
        GetParam(), [&](const int records) { return records >= 1 && ++polls == 3; },
        "during the stroke", true);
  }
  // The generation is the same for both schemes.
  if (GetParam().scheme != CouplingScheme::concurrent) return;
  {
    SCOPED_TRACE("within the bed generation: the bed is generated again");
    int polls = 0;
    interrupt_and_resume(
        GetParam(), [&](int) { return ++polls == 5; }, "during the bed generation", false);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryGenerationSchemeAndSlice, Resume, testing::ValuesIn(every_variant()),
                         [](const testing::TestParamInfo<Variant>& param_info) {
                           return variant_name(param_info.param);
                         });

// The sphere bed (coupling/sector_bed.hpp): the quadrant filled by the under-compaction
// (whose platen stays in the sphere system, parked) with beads 15 times their real size
// (about 2,800 spheres in the 10 mm bed), sphere stiffnesses 1e6 N/m normal and 4e5 N/m shear
// (the sector test's), punch at 1 m/s.  The checkpoint (format 7) holds the sphere system's
// state; a resume at a record point and within an interval continues bit for bit.  Before
// format 7 a resume of a sphere bed was refused.
CoupledSpec sector_resume_case() {
  CoupledSpec spec =
      resume_case({Generation::under_compaction, CouplingScheme::concurrent, SliceSection::half});
  spec.bed_geometry = BedGeometry::sector;
  spec.bed.bed_generation.size_amplification = 15.0;
  spec.sector.axis = SectorBedParameters::Axis::mirror_quadrant;
  spec.sector.particle_normal_stiffness_N_per_m = 1e6;
  spec.sector.particle_shear_stiffness_N_per_m = 4e5;
  spec.sector.wall_normal_stiffness_N_per_m = 1e6;
  spec.sector.wall_shear_stiffness_N_per_m = 4e5;
  spec.sector.target_porosity = 0.36;
  spec.process.simulated_punch_speed_m_per_s = 1.0;
  return spec;
}

TEST(ResumeSphereBed, BitForBitAfterAnInterrupt) {
  const CoupledSpec spec = sector_resume_case();
  const RunOutcome whole = run_coupled(spec, test_cases::test_flc(), {});
  ASSERT_EQ(whole.status, RunStatus::finished);
  ASSERT_GE(whole.record.history.size(), 4U);
  {
    SCOPED_TRACE("at the second record point");
    interrupt_and_resume(spec, whole.record, at_second_record_point(), "during the stroke", true);
  }
  {
    SCOPED_TRACE("within the second interval: back to the first record point");
    int polls = 0;
    interrupt_and_resume(
        spec, whole.record, [&](const int records) { return records >= 1 && ++polls == 3; },
        "during the stroke", true);
  }
}

// A checkpoint of the slice does not resume a sphere bed's case, nor the reverse.
TEST(ResumeSphereBed, ACheckpointOfTheOtherBedIsRefused) {
  const Variant slice{Generation::lattice, CouplingScheme::concurrent, SliceSection::half};
  std::string checkpoint;
  RunCallbacks callbacks;
  callbacks.on_checkpoint = [&](const std::string& bytes) { checkpoint = bytes; };
  int records = 0;
  callbacks.on_record = [&](const RunRecord&) { ++records; };
  callbacks.interrupt_requested = [&]() { return records >= 1; };
  (void)run_coupled(resume_case(slice), test_cases::test_flc(), callbacks, {}, identity);
  ASSERT_TRUE(parse_checkpoint(checkpoint).has_state);
  try {
    (void)run_coupled(sector_resume_case(), test_cases::test_flc(), {}, checkpoint, identity);
    FAIL() << "a slice's checkpoint resumed a sphere bed";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("another bed"), std::string::npos) << error.what();
  }
}

}  // namespace
