# Benchmarks: one folder per module (bench/<module>/CMakeLists.txt).  Every benchmark
# executable goes to build/bench/ and prints its figures; none is a test.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
foreach(module IN LISTS HGMF_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt AND TARGET hgmf_${module})
    add_subdirectory(${module})
  endif()
endforeach()
