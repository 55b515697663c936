cmake_minimum_required(VERSION 3.25)
project(quadcraft VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QC_WERROR "Treat warnings as errors (on in CI)" OFF)
option(QC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(QC_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(QC_FUZZ "Build only the libFuzzer targets (needs clang)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(QC_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

# Third-party packages, all from Debian. Their headers are SYSTEM includes so that
# -Werror applies to project code only.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)

add_library(qc_warnings INTERFACE)
target_compile_options(qc_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
                       $<$<BOOL:${QC_WERROR}>:-Werror>)

include(GNUInstallDirs)
add_subdirectory(src)
add_subdirectory(apps)

# cmake --install: the quadcraft program, libquadcraft with its header, and the CMake package
# (find_package(quadcraft CONFIG), target quadcraft::core).
include(CMakePackageConfigHelpers)
install(TARGETS quadcraft RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS quadcraft_lib EXPORT quadcraftTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/quadcraft DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT quadcraftTargets NAMESPACE quadcraft:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quadcraft)
configure_package_config_file(cmake/quadcraftConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/quadcraftConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quadcraft)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/quadcraftConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/quadcraftConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/quadcraftConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quadcraft)

if(QC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(QC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
