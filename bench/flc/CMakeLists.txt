add_executable(bench_fld bench_fld.cpp)
target_link_libraries(bench_fld PRIVATE hgmf_flc hgmf_test_support benchmark::benchmark)
hgmf_set_warnings(bench_fld)
