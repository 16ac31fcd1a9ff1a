add_executable(bench_sheet bench_sheet.cpp)
target_link_libraries(bench_sheet PRIVATE hgmf_fe)
hgmf_set_warnings(bench_sheet)
