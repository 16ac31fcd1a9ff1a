# The DEM reference bench (bench/README.md): build/bench/dem_bench --threads N [--steps K].
add_executable(dem_bench dem_bench.cpp reference_bed.cpp)
target_link_libraries(dem_bench PRIVATE hgmf_dem fmt::fmt)
hgmf_set_warnings(dem_bench)
# The sphere engine's speed and memory: build/bench/sphere_bench [--side N] [--layers L] ...
add_executable(sphere_bench sphere_bench.cpp)
target_link_libraries(sphere_bench PRIVATE hgmf_dem fmt::fmt)
hgmf_set_warnings(sphere_bench)
