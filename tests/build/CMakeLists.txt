# Checks of the built machine code (docs/conventions.md, "Determinism").
find_program(HGMF_OBJDUMP objdump)
if(HGMF_OBJDUMP)
  add_test(NAME build.DemHasNoFusedMultiplyAdd
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_no_fused_multiply_add.sh
                   $<TARGET_FILE:hgmf_dem>)
  set_tests_properties(build.DemHasNoFusedMultiplyAdd PROPERTIES LABELS unit)
endif()
