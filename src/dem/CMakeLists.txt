hgmf_add_module(dem
  SOURCES
    particle_store.cpp
    cell_list.cpp
    neighbour_lists.cpp
    wall.cpp
    contact_parameters.cpp
    force_stage.cpp
    integrator.cpp
    dem_system.cpp
  DEPENDS hgmf_core OpenMP::OpenMP_CXX)
