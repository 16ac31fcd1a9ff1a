# Test tiers (docs/conventions.md): tests/unit/<module>/*.cpp are fast checks of pure
# functions; tests/verification/<module>/*.cpp compare whole scenarios with analytical
# solutions (docs/verification.md); tests/cli/ checks the command line; tests/regression/ pins
# whole runs' key figures.  One GoogleTest executable
# per module and tier, each test registered with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

# Every tier links hgmf_test_support (tests/support/CMakeLists.txt): the modules' structs
# at the default case.

function(hgmf_add_test_tier tier module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${tier}/${module}/*.cpp)
  if(NOT sources OR NOT TARGET hgmf_${module})
    return()
  endif()
  set(exe ${tier}_${module})
  add_executable(${exe} ${sources})
  target_link_libraries(${exe} PRIVATE hgmf_${module} hgmf_test_support GTest::gtest
                                       GTest::gtest_main)
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # fuzz_budget.hpp
  hgmf_set_warnings(${exe})
  # Tests are named "<module>.<Suite>.<Test>" (select a module with ctest -R '^dem\.') and
  # labelled with their tier (ctest -L unit); gtest_discover_tests cannot pass a list of labels.
  gtest_discover_tests(${exe} TEST_PREFIX "${module}." PROPERTIES LABELS ${tier} DISCOVERY_TIMEOUT 60)
endfunction()

# The checkout's path only in the file that needs it: on every test file it would make each
# clone's build miss the compiler cache (ccache hashes the definition).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/unit/io/test_vtk_writer.cpp PROPERTIES
  COMPILE_DEFINITIONS HGMF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

foreach(module IN LISTS HGMF_MODULES)
  hgmf_add_test_tier(unit ${module})
  hgmf_add_test_tier(verification ${module})
endforeach()

add_subdirectory(build)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regression/CMakeLists.txt)
  add_subdirectory(regression)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plots/CMakeLists.txt)
  add_subdirectory(plots)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/report/CMakeLists.txt)
  add_subdirectory(report)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/docs/CMakeLists.txt)
  add_subdirectory(docs)
endif()
# The Python module (built when pybind11 is found) and the MPI sweep (built with MPI).
if(HGMF_PYTHON_ENABLED)
  add_subdirectory(python)
endif()
if(HGMF_MPI_ENABLED)
  add_subdirectory(mpi)
endif()
