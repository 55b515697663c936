# A program that uses quadcraft as a library, found as an installed CMake package:
#   cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build/consumer
#   build/consumer/consumer MESH DIR
cmake_minimum_required(VERSION 3.25)
project(quadcraft_consumer LANGUAGES CXX)
find_package(quadcraft 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE quadcraft::core)
