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
