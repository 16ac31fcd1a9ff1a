# The bed generation of the default case (bench/README.md): build/bench/bed_bench.
add_executable(bed_bench bed_bench.cpp)
target_link_libraries(bed_bench PRIVATE hgmf_io fmt::fmt)
hgmf_set_warnings(bed_bench)

# The coupled run's DEM step on the default case's bed (bench/README.md):
# build/bench/stroke_dem_bench.
add_executable(stroke_dem_bench stroke_dem_bench.cpp)
target_link_libraries(stroke_dem_bench PRIVATE hgmf_io fmt::fmt)
hgmf_set_warnings(stroke_dem_bench)
