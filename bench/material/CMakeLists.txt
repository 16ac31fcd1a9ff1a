add_executable(bench_hill48 bench_hill48.cpp)
target_link_libraries(bench_hill48 PRIVATE hgmf_material hgmf_test_support benchmark::benchmark)
hgmf_set_warnings(bench_hill48)

add_executable(bench_yield_functions bench_yield_functions.cpp)
target_link_libraries(bench_yield_functions PRIVATE hgmf_material hgmf_test_support
                      benchmark::benchmark)
hgmf_set_warnings(bench_yield_functions)
