add_executable(bench_hill48 bench_hill48.cpp)
target_link_libraries(bench_hill48 PRIVATE hgmf_material benchmark::benchmark)
hgmf_set_warnings(bench_hill48)
