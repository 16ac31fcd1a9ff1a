hgmf_add_module(core
  SOURCES units.cpp errors.cpp
  DEPENDS fmt::fmt)
