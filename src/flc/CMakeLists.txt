hgmf_add_module(flc
  SOURCES marciniak_kuczynski.cpp hill_localized_necking.cpp forming_limit_curve.cpp fld.cpp
  DEPENDS hgmf_material OpenMP::OpenMP_CXX)
