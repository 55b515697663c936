find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(quadcraft_tests
  test_main.cpp
  fixtures.cpp
  io_test.cpp
  mesh_test.cpp
  cli_test.cpp
  quadric_fixtures.cpp
  quadric_test.cpp
  segment_test.cpp
  seams_test.cpp
  cut_test.cpp
  unfold_test.cpp
  layout_test.cpp
  evaluate_test.cpp
  bad_input_test.cpp
  export_test.cpp
  kit_test.cpp
  core_test.cpp
)
target_link_libraries(quadcraft_tests PRIVATE quadcraft_core GTest::gtest assimp::assimp nlohmann_json::nlohmann_json qc_warnings)
target_compile_definitions(quadcraft_tests PRIVATE
  QC_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  QC_CSG_SET_DIR="${PROJECT_SOURCE_DIR}/tests/data/csg"
  QC_THESIS_SET_DIR="${PROJECT_SOURCE_DIR}/tests/data/thesis"
  QC_SHARED_MESHES_DIR="${PROJECT_SOURCE_DIR}/../shared/meshes"
  QC_CLI_PATH="$<TARGET_FILE:quadcraft>")
add_dependencies(quadcraft_tests quadcraft)
gtest_discover_tests(quadcraft_tests DISCOVERY_TIMEOUT 60)

# The viewer page in a real browser: headless Chromium driven by puppeteer-core
# (tests/viewer/viewer_test.mjs) on the kits of a CSG model, an organic one and a coloured one.
add_test(NAME Viewer.ThreeKitsInHeadlessChromium
         COMMAND ${PROJECT_SOURCE_DIR}/tests/viewer/run_viewer_tests.sh $<TARGET_FILE:quadcraft> ${PROJECT_SOURCE_DIR})
set_tests_properties(Viewer.ThreeKitsInHeadlessChromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)

# The library as another program uses it: installed into a prefix, found with find_package from
# a clean project (examples/consumer), run on a mesh.
add_test(NAME Consumer.InstalledPackageBuildsAndRunsTheExample
         COMMAND ${PROJECT_SOURCE_DIR}/tests/consumer/run_consumer_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 "${CMAKE_CXX_FLAGS}" "${CMAKE_EXE_LINKER_FLAGS}")
set_tests_properties(Consumer.InstalledPackageBuildsAndRunsTheExample PROPERTIES TIMEOUT 900)
