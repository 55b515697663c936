add_executable(quadcraft quadcraft.cpp)
target_link_libraries(quadcraft PRIVATE quadcraft_core CLI11::CLI11 qc_warnings)
