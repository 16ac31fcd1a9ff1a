#include "io/bed_cache.hpp"

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

#include "core/byte_stream.hpp"
#include "core/errors.hpp"
#include "core/fnv1a.hpp"
#include "dem/spheres/sphere_state_bytes.hpp"
#include "io/atomic_file.hpp"

namespace hgmf::io {

namespace {

constexpr char magic[8] = {'H', 'G', 'M', 'F', 'B', 'E', 'D', '\0'};
constexpr std::size_t checksum_bytes = sizeof(std::uint64_t);
/// What follows the bed's numbers: the slice's particles, or the sector's sphere state.
enum class BedKind : std::uint8_t { slice = 0, spheres = 1 };

[[noreturn]] void damaged(const std::string& why) {
  throw InputError(fmt::format("the cached bed is not usable: {}", why));
}

bool finite(const Vec2 v) noexcept { return std::isfinite(v.x) && std::isfinite(v.y); }
bool finite(const Vec3 v) noexcept {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// The slice's particles: ids 0..n-1, finite states, radii > 0.
void check_particles(const std::vector<coupling::ParticleRecord>& particles) {
  if (particles.empty()) damaged("its particle count does not fit its size");
  std::vector<bool> seen(particles.size(), false);
  for (const coupling::ParticleRecord& p : particles) {
    if (p.id >= particles.size() || seen[p.id]) damaged("its particle ids are not 0..n-1");
    seen[p.id] = true;
    if (!finite(p.position_m) || !finite(p.velocity_m_per_s) || !std::isfinite(p.spin_rad_per_s) ||
        !(p.radius_m > 0.0) || !std::isfinite(p.radius_m))
      damaged("a particle's state is not finite");
  }
}

/// The sector's spheres, as check_particles; the rest of the state (its walls, springs,
/// lists) is checked where the run restores it (dem::SphereSystem::restore_state).
void check_spheres(const dem::SphereSystemState& state) {
  const std::size_t n = state.n_spheres();
  if (n == 0) damaged("its particle count does not fit its size");
  if (state.position_m.size() != n || state.velocity_m_per_s.size() != n ||
      state.angular_velocity_rad_per_s.size() != n || state.radius_m.size() != n)
    damaged("its sphere arrays differ in length");
  std::vector<bool> seen(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    const auto id = static_cast<std::size_t>(state.id[k]);
    if (id >= n || seen[id]) damaged("its particle ids are not 0..n-1");
    seen[id] = true;
    if (!finite(state.position_m[k]) || !finite(state.velocity_m_per_s[k]) ||
        !finite(state.angular_velocity_rad_per_s[k]) || !(state.radius_m[k] > 0.0) ||
        !std::isfinite(state.radius_m[k]))
      damaged("a particle's state is not finite");
  }
  if (!(state.time_step_s > 0.0) || !std::isfinite(state.time_step_s))
    damaged("a number is not finite");
}

std::string read_file(const std::filesystem::path& file) {
  std::ifstream input(file, std::ios::binary);
  if (!input) throw RunError(fmt::format("cannot read {}", file.string()));
  std::ostringstream content;
  content << input.rdbuf();
  if (input.bad()) throw RunError(fmt::format("cannot read {}", file.string()));
  return content.str();
}

}  // namespace

std::filesystem::path default_bed_cache_folder() {
  const auto variable = [](const char* name) {
    const char* value = std::getenv(name);
    return value != nullptr ? std::string(value) : std::string();
  };
  if (const std::string own = variable("HGMF_CACHE_DIR"); !own.empty()) return own;
  if (const std::string xdg = variable("XDG_CACHE_HOME"); !xdg.empty())
    return std::filesystem::path(xdg) / "hgmf" / "beds";
  if (const std::string home = variable("HOME"); !home.empty())
    return std::filesystem::path(home) / ".cache" / "hgmf" / "beds";
  return {};
}

std::string serialize_bed(const coupling::BedState& bed, const std::string& inputs) {
  ByteWriter out;
  out.pod(magic);
  out.pod(coupling::bed_cache_format_version);
  out.str(inputs);
  out.pod(bed.spheres ? BedKind::spheres : BedKind::slice);
  out.pod(bed.top_m);
  out.pod(bed.porosity);
  out.pod(bed.porosity_spread);
  out.pod(static_cast<std::int64_t>(bed.settling_steps));
  out.pod(static_cast<std::uint8_t>(bed.settled ? 1 : 0));
  if (bed.spheres) {
    dem::write_sphere_state(out, *bed.spheres);
  } else {
    out.vec(bed.particles);
  }
  std::string bytes = out.take();
  const std::uint64_t checksum = fnv1a(bytes);
  bytes.append(reinterpret_cast<const char*>(&checksum), sizeof checksum);
  return bytes;
}

coupling::BedState parse_bed(const std::string& bytes, const std::string& inputs) {
  if (bytes.size() < sizeof magic + checksum_bytes ||
      std::memcmp(bytes.data(), magic, sizeof magic) != 0)
    damaged("not a bed of hgmf's cache");
  const std::string content = bytes.substr(0, bytes.size() - checksum_bytes);
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + content.size(), checksum_bytes);
  if (fnv1a(content) != stored) damaged("its checksum does not match its content (damaged)");
  ByteReader in(content, "cached bed");
  (void)in.pod<std::array<char, sizeof magic>>();
  const auto version = in.pod<std::uint32_t>();
  if (version != coupling::bed_cache_format_version)
    damaged(
        fmt::format("format {}, this hgmf reads {}", version, coupling::bed_cache_format_version));
  if (in.str() != inputs) damaged("it was made from other bed inputs (a key collision)");
  const auto kind = in.pod<std::uint8_t>();
  if (kind != static_cast<std::uint8_t>(BedKind::slice) &&
      kind != static_cast<std::uint8_t>(BedKind::spheres))
    damaged("its bed is of no known kind");
  coupling::BedState bed;
  bed.top_m = in.pod<double>();
  bed.porosity = in.pod<double>();
  bed.porosity_spread = in.pod<double>();
  bed.settling_steps = static_cast<long>(in.pod<std::int64_t>());
  bed.settled = in.pod<std::uint8_t>() != 0;
  if (kind == static_cast<std::uint8_t>(BedKind::spheres)) {
    bed.spheres = dem::read_sphere_state(in);
  } else {
    bed.particles = in.vec<coupling::ParticleRecord>();
  }
  if (!in.at_end()) damaged("it has bytes after its particles");
  // What no generation writes (a checksum does not catch a file written wrong).
  if (!std::isfinite(bed.top_m) || !std::isfinite(bed.porosity) ||
      !std::isfinite(bed.porosity_spread))
    damaged("a number is not finite");
  if (bed.spheres) {
    check_spheres(*bed.spheres);
  } else {
    check_particles(bed.particles);
  }
  return bed;
}

std::filesystem::path BedCache::entry(const std::string& key) const {
  return folder_ / fmt::format("bed-{}.bin", key);
}

std::optional<coupling::BedState> BedCache::find(const coupling::CoupledSpec& spec,
                                                 std::string& note) const {
  note.clear();
  const std::filesystem::path file = entry(coupling::bed_cache_key(spec));
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) return std::nullopt;
  try {
    return parse_bed(read_file(file), coupling::bed_inputs(spec));
  } catch (const std::exception& unusable) {
    note = fmt::format("{}: {}; generating the bed again", file.string(), unusable.what());
    return std::nullopt;
  }
}

std::string BedCache::store(const coupling::CoupledSpec& spec,
                            const coupling::BedState& bed) const {
  const std::filesystem::path file = entry(coupling::bed_cache_key(spec));
  const std::string inputs = coupling::bed_inputs(spec);
  try {
    std::filesystem::create_directories(folder_);
    const std::string bytes = serialize_bed(bed, inputs);
    if (write_file_atomically_if_absent(file, bytes))
      return fmt::format("stored in {}", file.string());
    // There already: another process's bed of the same inputs (the same bed), or a damaged
    // entry, which this one replaces.
    try {
      (void)parse_bed(read_file(file), inputs);
      return fmt::format("{} was stored by another run first; kept", file.string());
    } catch (const std::exception&) {
      write_file_atomically(file, bytes);
      return fmt::format("replaced the unusable {}", file.string());
    }
  } catch (const std::exception& failure) {
    return fmt::format("not stored ({}); the run goes on", failure.what());
  }
}

}  // namespace hgmf::io
