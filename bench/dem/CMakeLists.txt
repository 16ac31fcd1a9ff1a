# The DEM reference bench (bench/README.md): build/bench/dem_bench --threads N [--steps K].
add_executable(dem_bench dem_bench.cpp reference_bed.cpp)
target_link_libraries(dem_bench PRIVATE hgmf_dem fmt::fmt)
hgmf_set_warnings(dem_bench)
