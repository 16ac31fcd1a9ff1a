// The bed cache's key covers every case key that the bed depends on, and no other: each key
// of the schema is changed in turn, the bed generated again (a small under-compaction bed,
// as `hgmf run` makes it: io's case path, then coupling::generate_bed_state) and compared
// with the unchanged case's bit for bit.  A key that changes the bed must change the cache
// key (else a run would reuse a wrong bed), and a key that changes the cache key must
// change the bed (else a sweep over it would generate the same bed again).  The reference
// is the generation itself, not the list in coupling::bed_inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/byte_stream.hpp"
#include "core/errors.hpp"
#include "coupling/bed_state.hpp"
#include "coupling/process_model.hpp"
#include "dem/spheres/sphere_state_bytes.hpp"
#include "io/case_reader.hpp"
#include "io/case_schema.hpp"

namespace hgmf::io {
namespace {

// About 230 particles in 2 layers: a fraction of a second per bed.
const std::vector<std::string> small_bed{"bed.height=8 mm", "bed.size_amplification=10",
                                         "bed.layers=2"};

/// A sector's sphere state as bytes: every array, wall and spring, bit for bit.
std::string state_bytes(const dem::SphereSystemState& state) {
  ByteWriter out;
  dem::write_sphere_state(out, state);
  return out.take();
}

bool same_bed(const coupling::BedState& a, const coupling::BedState& b) {
  if (a.particles.size() != b.particles.size() || a.top_m != b.top_m || a.porosity != b.porosity ||
      a.settling_steps != b.settling_steps || a.spheres.has_value() != b.spheres.has_value())
    return false;
  if (a.spheres && state_bytes(*a.spheres) != state_bytes(*b.spheres)) return false;
  for (std::size_t k = 0; k < a.particles.size(); ++k) {
    const coupling::ParticleRecord& p = a.particles[k];
    const coupling::ParticleRecord& q = b.particles[k];
    if (p.position_m.x != q.position_m.x || p.position_m.y != q.position_m.y ||
        p.velocity_m_per_s.x != q.velocity_m_per_s.x ||
        p.velocity_m_per_s.y != q.velocity_m_per_s.y || p.spin_rad_per_s != q.spin_rad_per_s ||
        p.radius_m != q.radius_m || p.id != q.id)
      return false;
  }
  return true;
}

std::string number_text(const double value) { return fmt::format("{:.17g}", value); }

/// Values to try for a key, as --set text: a few per cent off the current value either way
/// (or a small step from zero), the other choice, the other boolean.
std::vector<std::string> candidates(const KeyDeclaration& key, const Value& current) {
  std::vector<std::string> out;
  const auto near = [](const double v) {
    return v == 0.0 ? std::vector<double>{0.01, 1.0, 1e-6}
                    : std::vector<double>{v * 1.05, v * 0.95, v * 1.5, v * 0.5};
  };
  switch (key.kind) {
    case KeyKind::quantity:
      for (const double v : near(std::get<double>(current)))
        out.push_back(number_text(v) + " " + key.unit);
      break;
    case KeyKind::number:
      for (const double v : near(std::get<double>(current))) out.push_back(number_text(v));
      break;
    case KeyKind::integer: {
      const std::int64_t v = std::get<std::int64_t>(current);
      out = {std::to_string(v + 1), std::to_string(v - 1), std::to_string(v + 2)};
      break;
    }
    case KeyKind::boolean:
      out = {std::get<bool>(current) ? "false" : "true"};
      break;
    case KeyKind::choice:
      for (const std::string& choice : key.choices)
        if (choice != std::get<std::string>(current)) out.push_back(choice);
      break;
    case KeyKind::quantity_list:
    case KeyKind::number_list: {
      const std::vector<double> values = std::get<std::vector<double>>(current);
      for (const double factor : {1.05, 0.95}) {
        std::vector<std::string> items;
        for (std::size_t k = 0; k < values.size(); ++k) {
          const double v = k == 0 ? values[k] * factor : values[k];
          items.push_back(key.kind == KeyKind::quantity_list ? number_text(v) + " " + key.unit
                                                             : number_text(v));
        }
        out.push_back(fmt::format("{}", fmt::join(items, ",")));
      }
      break;
    }
    case KeyKind::path:
      break;
  }
  return out;
}

/// The case with one more assignment, if the case accepts it.
std::optional<LoadedCase> with(const std::vector<std::string>& base,
                               const std::string& assignment) {
  std::vector<std::string> overrides = base;
  overrides.push_back(assignment);
  try {
    return load_case(std::nullopt, overrides);
  } catch (const InputError&) {
    return std::nullopt;
  }
}

coupling::BedState bed_of(const LoadedCase& loaded) {
  coupling::CoupledSpec spec = loaded.resolved.coupled;
  spec.n_threads = 1;
  return coupling::generate_bed_state(spec);
}

/// Every key of the schema changed in turn from the case of `overrides`; returns the keys
/// that changed the cache key.
std::set<std::string> check_every_key(const std::vector<std::string>& overrides) {
  const LoadedCase base = load_case(std::nullopt, overrides);
  const std::string base_key = coupling::bed_cache_key(base.resolved.coupled);
  const coupling::BedState base_bed = bed_of(base);
  std::printf("the small bed: %zu particles\n",
              base_bed.spheres ? base_bed.spheres->n_spheres() : base_bed.particles.size());
  std::set<std::string> in_key;
  std::vector<std::string> untested;
  for (const KeyDeclaration& key : case_schema()) {
    std::optional<LoadedCase> changed;
    std::optional<coupling::BedState> changed_bed;
    std::string used;
    for (const std::string& value : candidates(key, key.read(base.spec))) {
      used = key.key + "=" + value;
      changed = with(overrides, used);
      if (changed && !(key.read(changed->spec) == key.read(base.spec))) {
        // A value whose bed the generation refuses (a sphere within reach of its image in
        // the narrow sector) tests nothing: the next value is tried.
        try {
          changed_bed = bed_of(*changed);
          break;
        } catch (const std::exception& refused) {
          std::printf("%s: not generated (%s)\n", used.c_str(), refused.what());
        }
      }
      changed.reset();
    }
    if (!changed) {
      untested.push_back(key.key);
      continue;
    }
    const bool key_changed = coupling::bed_cache_key(changed->resolved.coupled) != base_key;
    const bool bed_changed = !same_bed(*changed_bed, base_bed);
    EXPECT_FALSE(bed_changed && !key_changed)
        << used << " changes the bed but not its cache key: a run would reuse a wrong bed";
    EXPECT_FALSE(key_changed && !bed_changed)
        << used << " changes the cache key but not the bed: a sweep over it would not share it";
    if (key_changed) in_key.insert(key.key);
  }
  std::printf("keys in the bed's cache key: %s\nkeys not tested (no other valid value): %s\n",
              fmt::format("{}", fmt::join(in_key, " ")).c_str(),
              fmt::format("{}", fmt::join(untested, " ")).c_str());
  // Only file names go untested, the two choices whose other value needs a file (a
  // tabulated flow curve, a measured FLC): no bed key names a file; for the slice
  // bed.geometry, whose other value (a sector of spheres) needs the sphere stiffnesses set;
  // for the narrow sector bed.sector_axis, whose other value (mirror planes) closes 90 deg
  // only (bed.sector_angle is tested).
  const bool sector = base.resolved.coupled.bed_geometry == coupling::BedGeometry::sector;
  for (const std::string& name : untested)
    EXPECT_TRUE(find_key(name)->kind == KeyKind::path || name == "sheet.flow_model" ||
                name == "flc.method" || (name == "bed.geometry" && !sector) ||
                (name == "bed.sector_axis" && sector))
        << name << " was not tested";
  return in_key;
}

TEST(BedCacheKey, ChangesExactlyWithTheUnderCompactionBed) {
  const std::set<std::string> in_key = check_every_key(small_bed);
  // The studies of the issue: a gap or temperature sweep shares its bed, a seed or a
  // friction sweep does not.
  for (const char* shared : {"tools.holder_gap_ratio", "process.temperature",
                             "tools.holder_edge_radius", "sheet.elements", "tools.cone_depth"})
    EXPECT_EQ(in_key.count(shared), 0U) << shared;
  for (const char* own : {"bed.seed", "bed.friction", "bed.height", "sheet.thickness",
                          "tools.chamber_diameter", "bed.size_amplification"})
    EXPECT_EQ(in_key.count(own), 1U) << own;
}

// The lattice settles with the run's damping, which the under-compaction replaces by its own.
TEST(BedCacheKey, ChangesExactlyWithTheLatticeBed) {
  std::vector<std::string> lattice = small_bed;
  lattice.push_back("bed.generation=lattice");
  const std::set<std::string> in_key = check_every_key(lattice);
  for (const char* own : {"bed.local_damping", "bed.viscous_damping_ratio", "bed.seed"})
    EXPECT_EQ(in_key.count(own), 1U) << own;
  for (const char* shared : {"bed.layers", "bed.target_porosity", "bed.generation_local_damping",
                             "tools.holder_gap_ratio", "process.temperature"})
    EXPECT_EQ(in_key.count(shared), 0U) << shared;
}

// The sector of spheres (a small quadrant filled by the under-compaction, as `hgmf run
// --set bed.geometry=sector` makes it).  Its bed is generated in the run's own chamber, so
// the holder's gap and round, the blank's edge and the sheet's mesh (the sheet face's
// vertices) are bed inputs; the slice's stiffnesses [N/m^2] and its section are not, the
// spheres' [N/m] and the volume porosity are; a slice's key is never a sector's.
// A narrow periodic sector (20 deg, its core 2 d / Theta) of beads 20 times their size, two
// layers: about 340 spheres (compress's and pressure-test's cylinders, too narrow for it,
// refuse only their own commands).
const std::vector<std::string> small_sector{"bed.geometry=sector",
                                            "bed.sector_axis=core",
                                            "bed.sector_angle=20 deg",
                                            "bed.height=15 mm",
                                            "bed.size_amplification=20",
                                            "bed.layers=2",
                                            "sheet.elements=20",
                                            "bed.sphere_normal_stiffness=1e6 N/m",
                                            "bed.sphere_shear_stiffness=4e5 N/m",
                                            "bed.sphere_wall_normal_stiffness=1e6 N/m"};

TEST(BedCacheKey, ChangesExactlyWithTheSphereSectorBed) {
  const std::set<std::string> in_key = check_every_key(small_sector);
  // The core's wall reaches below the cone (tools.cone_depth).
  for (const char* own :
       {"bed.geometry", "bed.sphere_normal_stiffness", "bed.sphere_wall_normal_stiffness",
        "bed.sphere_target_porosity", "bed.sector_angle", "bed.seed", "bed.size_amplification",
        "bed.height", "tools.chamber_diameter", "tools.holder_gap_ratio", "sheet.elements",
        "tools.cone_depth"})
    EXPECT_EQ(in_key.count(own), 1U) << own;
  for (const char* shared : {"process.temperature", "bed.normal_stiffness", "bed.slice",
                             "bed.target_porosity", "sheet.thickness_points"})
    EXPECT_EQ(in_key.count(shared), 0U) << shared;
}

// A bed stored by a build whose bed code differs (the engine, its scenarios, the coupling's
// generation) is not the bed this build generates bit for bit: the key's header carries the
// SHA-256 of those sources (cmake/hgmf_source_digest.cmake), which is not the digest of an
// empty listing (a glob that found no file).
TEST(BedCacheKey, CarriesTheDigestOfTheBedSources) {
  const LoadedCase base = load_case(std::nullopt, small_bed);
  const std::string inputs = coupling::bed_inputs(base.resolved.coupled);
  const std::string first_line = inputs.substr(0, inputs.find('\n'));
  const std::size_t at = first_line.find("sources ");
  ASSERT_NE(at, std::string::npos) << first_line;
  const std::string digest = first_line.substr(at + 8, 64);
  ASSERT_EQ(digest.size(), 64U) << first_line;
  EXPECT_EQ(digest.find_first_not_of("0123456789abcdef"), std::string::npos) << digest;
  EXPECT_NE(digest, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

}  // namespace
}  // namespace hgmf::io
