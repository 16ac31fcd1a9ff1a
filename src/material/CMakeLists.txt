hgmf_add_module(material
  SOURCES flow_law.cpp sheet_material.cpp hill48.cpp non_quadratic_locus.cpp hosford.cpp
          yld2000.cpp yield_locus.cpp
  DEPENDS hgmf_core)
