#pragma once
// The program's version (CMake's project version), for `hgmf --version` and the
// fingerprint of a checkpoint: a checkpoint of another version is not resumed.
#ifndef HGMF_VERSION
#error "HGMF_VERSION is set by src/core/CMakeLists.txt"
#endif

namespace hgmf {

inline constexpr const char* program_version = HGMF_VERSION;

}  // namespace hgmf
