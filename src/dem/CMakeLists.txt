hgmf_add_module(dem
  SOURCES
    particle_store.cpp
    cell_list.cpp
    neighbour_lists.cpp
    wall_candidates.cpp
    wall.cpp
    material.cpp
    contact_parameters.cpp
    force_stage.cpp
    dem_system.cpp
    bed_generation.cpp
    measurements.cpp
    scenarios/box_bed.cpp
    scenarios/confined_compression.cpp
    scenarios/sector_compression.cpp
    scenarios/calibration.cpp
    scenarios/pressure_transfer.cpp
    scenarios/sector_pressure_transfer.cpp
    spheres/sphere_store.cpp
    spheres/sphere_material.cpp
    spheres/sphere_contact_parameters.cpp
    spheres/plane_wall.cpp
    spheres/revolved_wall.cpp
    spheres/periodic_sector.cpp
    spheres/sector_ring_loads.cpp
    spheres/sphere_cell_grid.cpp
    spheres/sphere_contact_lists.cpp
    spheres/sphere_force_stage.cpp
    spheres/sphere_pair_packs.cpp
    spheres/sphere_wall_packs.cpp
    spheres/sphere_system.cpp
    spheres/sphere_system_state.cpp
    spheres/sphere_state_bytes.cpp
    spheres/sphere_bed_generation.cpp
    spheres/sphere_bulk_porosity.cpp
  DEPENDS hgmf_core OpenMP::OpenMP_CXX)
# No fused multiply-add contraction: a contact evaluated in a SIMD lane and one evaluated
# alone must round identically, whichever entries a thread's range puts in which form
# (determinism across thread counts, style R6; simd.hpp).  PUBLIC, so that the inline laws
# round the same in every target that includes them (the tests check the bits).
# -fno-math-errno lets sqrt stay an instruction.
target_compile_options(hgmf_dem PUBLIC -ffp-contract=off -fno-math-errno)
