hgmf_add_module(io
  SOURCES case_schema.cpp case_reader.cpp case_writer.cpp atomic_file.cpp csv.cpp vtk_writer.cpp
  DEPENDS hgmf_core fmt::fmt PkgConfig::TOMLPP)
