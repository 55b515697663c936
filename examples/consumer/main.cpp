// consumer MESH DIR: writes the papercraft kit of MESH into DIR through the quadcraft library.
#include <quadcraft/quadcraft.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: consumer MESH DIR\n");
    return 2;
  }
  quadcraft::KitOptions options;
  options.progress = [](const std::string& stage, int index, int count) {
    std::fprintf(stderr, "consumer: %d/%d %s\n", index, count, stage.c_str());
  };
  try {
    const quadcraft::KitSummary kit = quadcraft::make_kit_files(argv[1], argv[2], options);
    std::printf("quadcraft %s: %d pieces on %d pages, %zu files in %s\n",
                quadcraft::version().c_str(), kit.pieces, kit.pages, kit.files.size(), argv[2]);
    return kit.failed_check.empty() ? 0 : 7;
  } catch (const quadcraft::Error& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return e.exit_code();
  }
}
