find_package(benchmark REQUIRED)
add_executable(quadcraft_bench io_bench.cpp quadric_bench.cpp)
target_link_libraries(quadcraft_bench PRIVATE quadcraft_core benchmark::benchmark assimp::assimp qc_warnings)
