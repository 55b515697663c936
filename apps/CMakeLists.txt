add_executable(quadcraft quadcraft.cpp option_checks.cpp)
target_link_libraries(quadcraft PRIVATE quadcraft_core CLI11::CLI11 qc_warnings)
