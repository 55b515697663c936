# libFuzzer targets (clang only): the mesh readers and the part-labels reader, built with
# AddressSanitizer and UndefinedBehaviorSanitizer from their own sources (no CGAL, no Eigen).
# scripts/fuzz builds the `fuzz` preset and runs each target for a bounded time. The OBJ reader
# reads the textures its material libraries name: libpng and libjpeg.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
set(QC_FUZZ_SOURCES
  ${PROJECT_SOURCE_DIR}/src/core/errors.cpp
  ${PROJECT_SOURCE_DIR}/src/io/read_file.cpp
  ${PROJECT_SOURCE_DIR}/src/io/image.cpp
  ${PROJECT_SOURCE_DIR}/src/io/read_error.cpp
  ${PROJECT_SOURCE_DIR}/src/io/read_obj.cpp
  ${PROJECT_SOURCE_DIR}/src/io/read_off.cpp
  ${PROJECT_SOURCE_DIR}/src/io/read_stl.cpp
  ${PROJECT_SOURCE_DIR}/src/io/read_ply.cpp
  ${PROJECT_SOURCE_DIR}/src/io/read_parts.cpp
)
set(QC_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
set(QC_FUZZ_READERS obj off stl ply parts)
foreach(target IN LISTS QC_FUZZ_READERS)
  list(FIND QC_FUZZ_READERS ${target} index)
  math(EXPR number "${index} + 1")
  add_executable(fuzz_${target} fuzz_readers.cpp ${QC_FUZZ_SOURCES})
  target_compile_definitions(fuzz_${target} PRIVATE QC_FUZZ_READER=${number})
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(fuzz_${target} PRIVATE ${QC_FUZZ_FLAGS})
  target_link_options(fuzz_${target} PRIVATE ${QC_FUZZ_FLAGS})
  target_link_libraries(fuzz_${target} PRIVATE PNG::PNG JPEG::JPEG)
endforeach()
