find_package(benchmark REQUIRED)
add_executable(quadcraft_bench io_bench.cpp quadric_bench.cpp segment_bench.cpp cgal_vsa.cpp
               unfold_bench.cpp cgal_param.cpp kit_bench.cpp mesh_bench.cpp)
target_link_libraries(quadcraft_bench PRIVATE quadcraft_core benchmark::benchmark assimp::assimp
                      CGAL::CGAL Eigen3::Eigen qc_warnings)
target_compile_definitions(quadcraft_bench PRIVATE QC_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
get_target_property(_cgal_inc CGAL::CGAL INTERFACE_INCLUDE_DIRECTORIES)
if(_cgal_inc)
  target_include_directories(quadcraft_bench SYSTEM PRIVATE ${_cgal_inc})
endif()
# CGAL's parameterisation solves with Eigen.
set_source_files_properties(cgal_param.cpp PROPERTIES COMPILE_DEFINITIONS CGAL_EIGEN3_ENABLED)

# The flat-facet peer of the whole pipeline (scripts/bench): CGAL VSA + CGAL LSCM per patch.
add_executable(qc_cgal_baseline cgal_baseline.cpp cgal_vsa.cpp cgal_param.cpp)
target_link_libraries(qc_cgal_baseline PRIVATE quadcraft_core CGAL::CGAL Eigen3::Eigen qc_warnings)
if(_cgal_inc)
  target_include_directories(qc_cgal_baseline SYSTEM PRIVATE ${_cgal_inc})
endif()
