hgmf_add_module(core
  SOURCES units.cpp errors.cpp nearest_name.cpp build_info.cpp openmp_wait_policy.cpp
  DEPENDS fmt::fmt)
target_compile_definitions(hgmf_core PUBLIC HGMF_VERSION="${PROJECT_VERSION}")
# The git commit baked into the binary (core/build_info.hpp), looked up at every build.
set(hgmf_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(hgmf_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${hgmf_generated}/hgmf_git_commit.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/hgmf_git_commit.cmake
  BYPRODUCTS ${hgmf_generated}/hgmf_git_commit.hpp
  COMMENT "git commit of the build")
add_dependencies(hgmf_core hgmf_git_commit)
target_include_directories(hgmf_core PRIVATE ${hgmf_generated})
