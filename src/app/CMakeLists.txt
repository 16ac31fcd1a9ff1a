# The hgmf executable: one file per subcommand on top of the libraries.
add_library(hgmf_app STATIC command.cpp python_tools.cpp progress_display.cpp sweep_plan.cpp
  cmd_check.cpp cmd_fld.cpp cmd_bulge.cpp cmd_compress.cpp cmd_pressure_test.cpp cmd_run.cpp
  cmd_sweep.cpp cmd_report.cpp cmd_summary.cpp interrupts.cpp command_line.cpp hgmf_executable.cpp
  sweep_ranks.cpp)
target_include_directories(hgmf_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hgmf_app PUBLIC hgmf_io CLI11::CLI11 OpenMP::OpenMP_CXX fmt::fmt
  nlohmann_json::nlohmann_json)
# The checkout's path only where it is used: on every file it would make each clone's build
# miss the compiler cache (ccache hashes the definition).
set_source_files_properties(python_tools.cpp PROPERTIES
  COMPILE_DEFINITIONS HGMF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hgmf_set_warnings(hgmf_app)
if(HGMF_MPI_ENABLED)
  target_link_libraries(hgmf_app PUBLIC MPI::MPI_CXX)
  target_compile_definitions(hgmf_app PRIVATE HGMF_WITH_MPI)
endif()

add_executable(hgmf main.cpp)
target_link_libraries(hgmf PRIVATE hgmf_app)
set_target_properties(hgmf PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
hgmf_set_warnings(hgmf)
