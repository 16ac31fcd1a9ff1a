# What the DEM reference benches share: options, timing, memory report, bed cache.
add_library(hgmf_bench_common STATIC bench_common.cpp)
target_include_directories(hgmf_bench_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hgmf_bench_common PRIVATE fmt::fmt)
hgmf_set_warnings(hgmf_bench_common)
# The DEM reference bench (bench/README.md): build/bench/dem_bench --threads N [--steps K].
add_executable(dem_bench dem_bench.cpp reference_bed.cpp)
target_link_libraries(dem_bench PRIVATE hgmf_dem hgmf_bench_common fmt::fmt)
hgmf_set_warnings(dem_bench)
# Its 3D sibling against LAMMPS (bench/README.md): build/bench/dem_bench3d [--threads N] ...
add_executable(dem_bench3d dem_bench3d.cpp sphere_reference_bed.cpp)
target_link_libraries(dem_bench3d PRIVATE hgmf_dem hgmf_bench_common fmt::fmt)
hgmf_set_warnings(dem_bench3d)
# The sphere engine's speed and memory: build/bench/sphere_bench [--side N] [--layers L] ...
add_executable(sphere_bench sphere_bench.cpp)
target_link_libraries(sphere_bench PRIVATE hgmf_dem fmt::fmt)
hgmf_set_warnings(sphere_bench)
