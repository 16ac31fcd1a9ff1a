hgmf_add_module(dem
  SOURCES
    particle_store.cpp
    cell_list.cpp
    neighbour_lists.cpp
    wall.cpp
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
# No fused multiply-add contraction: the one-thread scatter and the many-thread gather
# must round identically (determinism across thread counts, style R6).
target_compile_options(hgmf_dem PRIVATE -ffp-contract=off -fno-math-errno)
