hgmf_add_module(coupling
  SOURCES
    fracture_zone.cpp
    part_limit.cpp
    flange_analysis.cpp
    stop_rules.cpp
    bed_state.cpp
    slice_bed.cpp
    sector_bed.cpp
    sector_model.cpp
    process_model.cpp
    schemes.cpp
    checkpoint.cpp
    coupled_run.cpp
  DEPENDS hgmf_core hgmf_dem hgmf_fe hgmf_flc fmt::fmt)

# The digest of the sources a generated bed depends on (the engine, its scenarios and the
# coupling's generation), part of the bed cache's key (bed_state.cpp).  It is computed at
# every build; its header changes only with the sources.
set(HGMF_BED_DIGEST_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(hgmf_bed_sources_digest
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/src
          -DOUTPUT=${HGMF_BED_DIGEST_DIR}/coupling/bed_sources_digest.hpp
          -DNAME=bed_sources_digest -DFOLDERS=core,dem,coupling
          -P ${PROJECT_SOURCE_DIR}/cmake/hgmf_source_digest.cmake
  BYPRODUCTS ${HGMF_BED_DIGEST_DIR}/coupling/bed_sources_digest.hpp
  COMMENT "Digest of the bed's sources"
  VERBATIM)
add_dependencies(hgmf_coupling hgmf_bed_sources_digest)
target_include_directories(hgmf_coupling PRIVATE ${HGMF_BED_DIGEST_DIR})
