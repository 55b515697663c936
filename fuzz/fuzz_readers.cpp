// libFuzzer targets for the mesh readers and the part-labels reader: any bytes must give a
// polygon soup or a qc::InputError, never a crash, a hang or a sanitizer report. One source,
// one target per reader (QC_FUZZ_READER selects it at compile time).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/errors.h"
#include "io/read_obj.h"
#include "io/read_off.h"
#include "io/read_parts.h"
#include "io/read_ply.h"
#include "io/read_stl.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
#if QC_FUZZ_READER == 1
    qc::io_detail::read_obj("fuzz.obj", bytes);
#elif QC_FUZZ_READER == 2
    qc::io_detail::read_off("fuzz.off", bytes);
#elif QC_FUZZ_READER == 3
    qc::io_detail::read_stl("fuzz.stl", bytes);
#elif QC_FUZZ_READER == 4
    qc::io_detail::read_ply("fuzz.ply", bytes);
#elif QC_FUZZ_READER == 5
    // Part labels for a mesh of four faces.
    qc::LoadedMesh mesh;
    mesh.mesh.V = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    mesh.mesh.F = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    mesh.face_polygon = {0, 1, 2, 3};
    mesh.input.polygons = 4;
    qc::parse_part_labels("fuzz.parts", bytes, mesh);
#endif
  } catch (const qc::InputError&) {
    // Rejected with a message: the expected outcome for bad bytes.
  }
  return 0;
}
