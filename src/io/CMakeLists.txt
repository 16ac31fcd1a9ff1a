hgmf_add_module(io
  SOURCES case_schema.cpp case_reader.cpp case_writer.cpp parameter_keys.cpp resolved_case.cpp
          sheet_from_case.cpp flc_from_case.cpp bulge_from_case.cpp
          tooling_from_case.cpp bed_from_case.cpp sector_bed_from_case.cpp dem_outputs.cpp coupled_from_case.cpp
          run_outputs.cpp pressure_window.cpp run_vtk.cpp atomic_file.cpp csv.cpp vtk_writer.cpp
          sphere_vtk.cpp
          case_fingerprint.cpp output_manifest.cpp toml_prescan.cpp case_json.cpp bed_cache.cpp
  DEPENDS hgmf_core hgmf_material hgmf_flc hgmf_fe hgmf_dem hgmf_coupling fmt::fmt
          PkgConfig::TOMLPP nlohmann_json::nlohmann_json ZLIB::ZLIB)
