# The core library: every pipeline stage. Sources are listed explicitly (no GLOB).
add_library(quadcraft_core STATIC
  core/errors.cpp
  core/base64.cpp
  mesh/adjacency.cpp
  mesh/mesh_facts.cpp
  mesh/triangle_grid.cpp
  mesh/mesh_distance.cpp
  mesh/cluster_vertices.cpp
  mesh/simplify_mesh.cpp
  mesh/torus_mesh.cpp
  io/read_obj.cpp
  io/read_error.cpp
  io/read_off.cpp
  io/read_stl.cpp
  io/read_ply.cpp
  io/read_assimp.cpp
  io/image.cpp
  io/surface_colour.cpp
  io/triangulate_polygon.cpp
  io/repair.cpp
  io/read_file.cpp
  io/read_mesh.cpp
  io/read_parts.cpp
  quadric/quadric.cpp
  quadric/curvature.cpp
  quadric/moments.cpp
  quadric/fit.cpp
  quadric/distance.cpp
  quadric/classify.cpp
  quadric/chart.cpp
  quadric/project.cpp
  quadric/proxy.cpp
  quadric/select.cpp
  quadric/intersect.cpp
  segment/fuzzy.cpp
  segment/segmentation.cpp
  seams/seam_graph.cpp
  seams/seam_curves.cpp
  seams/marching.cpp
  seams/seams.cpp
  cut/split_mesh.cpp
  cut/cut_pieces.cpp
  cut/stretch_rules.cpp
  cut/piece_split.cpp
  cut/discrete_chart.cpp
  cut/remove_folds.cpp
  unfold/method.cpp
  unfold/piece.cpp
  unfold/sparse_solver.cpp
  unfold/lscm.cpp
  unfold/tutte.cpp
  unfold/untangle.cpp
  unfold/abf.cpp
  unfold/bff.cpp
  unfold/arap.cpp
  unfold/developable_surface.cpp
  unfold/measure.cpp
  unfold/choose.cpp
  unfold/flatten_pieces.cpp
  unfold/close_cuts.cpp
  core/polygon2d.cpp
  core/polyline.cpp
  core/deadline.cpp
  core/number_text.cpp
  core/huge_pages.cpp
  layout/text_metrics.cpp
  layout/label_placement.cpp
  layout/nest.cpp
  layout/layout.cpp
  evaluate/evaluate_kit.cpp
  evaluate/printed_colour.cpp
  cgal/pmp_repair.cpp
  cgal/sdf_parts.cpp
  cgal/triangulate_domain.cpp
  cgal/minkowski_sum.cpp
  cgal/simplify_polygon.cpp
  cgal/polygon_boolean.cpp
  export/atomic_file.cpp
  export/kit_folder.cpp
  export/mesh_info.cpp
  export/fit_report.cpp
  export/segmentation_files.cpp
  export/seam_files.cpp
  export/piece_files.cpp
  export/kit_files.cpp
  export/piece_raster.cpp
  export/assembled_model.cpp
  export/viewer_page.cpp
  kit/make_kit.cpp
  kit/working_mesh.cpp
)
target_include_directories(quadcraft_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The viewer page (export/viewer_page.cpp) carries its template and its script, viewer/src/viewer.js
# bundled with three.js (npm, pinned in viewer/package-lock.json) by esbuild; scripts/setup
# installs both into viewer/node_modules.
set(QC_VIEWER_DIR ${PROJECT_SOURCE_DIR}/viewer)
find_program(QC_ESBUILD esbuild PATHS ${QC_VIEWER_DIR}/node_modules/.bin NO_DEFAULT_PATH)
if(NOT QC_ESBUILD OR NOT EXISTS ${QC_VIEWER_DIR}/node_modules/three/package.json)
  message(FATAL_ERROR "the viewer's npm packages are missing (three, esbuild in viewer/node_modules): run scripts/setup")
endif()
set(QC_VIEWER_SCRIPT ${CMAKE_CURRENT_BINARY_DIR}/viewer.bundle.js)
add_custom_command(
  OUTPUT ${QC_VIEWER_SCRIPT}
  COMMAND ${QC_ESBUILD} ${QC_VIEWER_DIR}/src/viewer.js --bundle --format=iife --minify --target=es2020
          --legal-comments=eof --log-level=warning --outfile=${QC_VIEWER_SCRIPT}
  DEPENDS ${QC_VIEWER_DIR}/src/viewer.js ${QC_VIEWER_DIR}/package-lock.json
  WORKING_DIRECTORY ${QC_VIEWER_DIR}
  COMMENT "Bundling the viewer's script with three.js (esbuild)"
  VERBATIM)
add_custom_target(qc_viewer_bundle DEPENDS ${QC_VIEWER_SCRIPT})
add_dependencies(quadcraft_core qc_viewer_bundle)
set_source_files_properties(export/viewer_page.cpp PROPERTIES
  COMPILE_DEFINITIONS "QC_VIEWER_TEMPLATE=\"${QC_VIEWER_DIR}/src/viewer.html\";QC_VIEWER_SCRIPT=\"${QC_VIEWER_SCRIPT}\""
  OBJECT_DEPENDS "${QC_VIEWER_DIR}/src/viewer.html;${QC_VIEWER_SCRIPT}")

# Cairo draws the PDF pages and the PNG preview (export/kit_files.cpp only).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# Pango (pangocairo) lays out and measures the label text (layout/text_metrics.cpp only).
pkg_check_modules(PANGOCAIRO REQUIRED IMPORTED_TARGET pangocairo)
target_link_libraries(quadcraft_core PRIVATE PkgConfig::CAIRO PkgConfig::PANGOCAIRO)
# Texture images (io/image.cpp only).
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
target_link_libraries(quadcraft_core PRIVATE PNG::PNG JPEG::JPEG)
target_link_libraries(quadcraft_core
  PUBLIC qc_warnings
  PRIVATE Eigen3::Eigen CGAL::CGAL assimp::assimp nlohmann_json::nlohmann_json TBB::tbb Threads::Threads)
# The two polygon facades instantiate CGAL's Arrangement_2, whose face iterators cast the
# DCEL's base face to the arrangement's face type: UBSan's vptr check reports that cast
# ("downcast ... which does not point to an object of type 'Face'") though CGAL only reads the
# base. And GCC 12 at -O1 (the sanitizer build) sees a pair in CGAL's Epic_converter as maybe
# uninitialised. Both are false positives inside CGAL's headers; both flags are no-ops elsewhere.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(cgal/minkowski_sum.cpp cgal/polygon_boolean.cpp
                              PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized;-fno-sanitize=vptr")
endif()
# CGAL and assimp headers are third-party: keep their warnings out of -Werror.
get_target_property(_cgal_inc CGAL::CGAL INTERFACE_INCLUDE_DIRECTORIES)
if(_cgal_inc)
  target_include_directories(quadcraft_core SYSTEM PRIVATE ${_cgal_inc})
endif()

# Sparse Cholesky for the unfolding methods (only unfold/sparse_solver.cpp sees it): SuiteSparse
# CHOLMOD (Debian libsuitesparse-dev) when found, else Eigen's SimplicialLDLT. QC_UNFOLD_SOLVER=eigen
# picks Eigen's even when CHOLMOD is there (docs/unfold.md compares the two).
set(QC_UNFOLD_SOLVER "cholmod" CACHE STRING "Sparse Cholesky of the unfolding methods: cholmod or eigen")
set_property(CACHE QC_UNFOLD_SOLVER PROPERTY STRINGS cholmod eigen)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
if(QC_UNFOLD_SOLVER STREQUAL "cholmod" AND CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
  message(STATUS "unfold: sparse Cholesky by CHOLMOD (${CHOLMOD_LIBRARY})")
  set_source_files_properties(unfold/sparse_solver.cpp PROPERTIES COMPILE_DEFINITIONS QC_HAVE_CHOLMOD)
  target_include_directories(quadcraft_core SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(quadcraft_core PRIVATE ${CHOLMOD_LIBRARY})
elseif(QC_UNFOLD_SOLVER STREQUAL "cholmod")
  message(STATUS "unfold: CHOLMOD not found, sparse Cholesky by Eigen::SimplicialLDLT")
else()
  message(STATUS "unfold: sparse Cholesky by Eigen::SimplicialLDLT (QC_UNFOLD_SOLVER=${QC_UNFOLD_SOLVER})")
endif()

# The installable library: libquadcraft.so, whose one public header is include/quadcraft/quadcraft.h
# (the pipeline's own headers and its dependencies stay inside). Exported as quadcraft::core.
set_target_properties(quadcraft_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(quadcraft_lib SHARED kit/quadcraft.cpp)
target_link_libraries(quadcraft_lib PRIVATE quadcraft_core qc_warnings)
target_include_directories(quadcraft_lib PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(quadcraft_lib PRIVATE QC_VERSION="${PROJECT_VERSION}")
target_compile_features(quadcraft_lib PUBLIC cxx_std_20)
set_target_properties(quadcraft_lib PROPERTIES OUTPUT_NAME quadcraft EXPORT_NAME core VERSION ${PROJECT_VERSION}
                                               SOVERSION ${PROJECT_VERSION_MAJOR})
add_library(quadcraft::core ALIAS quadcraft_lib)
