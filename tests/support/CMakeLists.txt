# The modules' structs at the default case (io/case_schema.cpp, the one place defaults
# live), for the tests and the benchmarks: built by io from io::default_case().  Its headers
# (support/<module>_defaults.hpp) include only their module, so that a module's tests and
# benchmarks stay off io's headers (tools/check_includes.sh).
add_library(hgmf_test_support STATIC defaults.cpp)
target_include_directories(hgmf_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(hgmf_test_support PUBLIC hgmf_io)
hgmf_set_warnings(hgmf_test_support)
