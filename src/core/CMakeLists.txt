hgmf_add_module(core
  SOURCES units.cpp errors.cpp nearest_name.cpp
  DEPENDS fmt::fmt)
target_compile_definitions(hgmf_core PUBLIC HGMF_VERSION="${PROJECT_VERSION}")
