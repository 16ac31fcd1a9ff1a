hgmf_add_module(fe
  SOURCES
    through_thickness.cpp
    sheet_mesh.cpp
    rigid_profile.cpp
    conical_tooling.cpp
    sheet_solver.cpp
    flange_wrinkling.cpp
    wrinkle_restraint.cpp
    scenarios/bulge.cpp
  DEPENDS hgmf_core hgmf_material fmt::fmt OpenMP::OpenMP_CXX Eigen3::Eigen)
