hgmf_add_module(material
  SOURCES flow_law.cpp sheet_material.cpp hill48.cpp
  DEPENDS hgmf_core)
