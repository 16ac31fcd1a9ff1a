#pragma once
// A sphere system's saved state as bytes (core/byte_stream.hpp, the coupled run's
// checkpoint writer), to be embedded in a checkpoint: the caller writes the envelope (magic,
// version, checksum).  The layout: a version (u32), the three scalars, the sphere arrays,
// the plane walls, the revolved walls, the springs; each array with its size first.
#include <cstdint>

#include "core/byte_stream.hpp"
#include "dem/spheres/sphere_system_state.hpp"

namespace hgmf::dem {

/// The layout's version; a reader refuses another.
inline constexpr std::uint32_t sphere_state_format_version = 1;

void write_sphere_state(ByteWriter& out, const SphereSystemState& state);
/// Throws InputError for another layout version or truncated bytes.  The values are checked
/// on restore (SphereSystem::restore_state), not here.
[[nodiscard]] SphereSystemState read_sphere_state(ByteReader& in);

}  // namespace hgmf::dem
