hgmf_add_module(dem
  SOURCES
    particle_store.cpp
    cell_list.cpp
    neighbour_lists.cpp
    wall.cpp
    material.cpp
    contact_parameters.cpp
    force_stage.cpp
    dem_system.cpp
    bed_generation.cpp
    measurements.cpp
    scenarios/box_bed.cpp
    scenarios/confined_compression.cpp
    scenarios/calibration.cpp
    scenarios/pressure_transfer.cpp
  DEPENDS hgmf_core OpenMP::OpenMP_CXX)
# No fused multiply-add contraction: a contact evaluated in a SIMD lane and one evaluated
# alone must round identically, whichever entries a thread's range puts in which form
# (determinism across thread counts, style R6; simd.hpp).  PUBLIC, so that the inline laws
# round the same in every target that includes them (the tests check the bits).
# -fno-math-errno lets sqrt stay an instruction.
target_compile_options(hgmf_dem PUBLIC -ffp-contract=off -fno-math-errno)
