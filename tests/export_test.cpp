// The output folder as one unit (src/export/kit_folder): a kit replaces the one before it whole,
// a failed or interrupted write leaves the folder as it was, and no run replaces its own input.
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "export/kit_folder.h"
#include "fixtures.h"

namespace qc {
namespace {
namespace fs = std::filesystem;

using test::slurp;

std::set<std::string> names_in(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

std::vector<OutputFile> kit(const std::string& mark, int pages) {
  std::vector<OutputFile> files = {{"report.json", "{\"mark\": \"" + mark + "\"}\n"}, {"pieces.obj", "# " + mark + "\n"}};
  for (int p = 1; p <= pages; ++p) files.push_back({"page-0" + std::to_string(p) + ".svg", "<svg>" + mark + "</svg>"});
  return files;
}

TEST(KitFolder, KitFileNames) {
  for (const char* n : {"report.json", "pieces.obj", "page-01.svg", "page-123.svg", "patterns.pdf", "pieces.obj.tmp.42"})
    EXPECT_TRUE(is_kit_file_name(n)) << n;
  for (const char* n : {"mesh.obj", "page-.svg", "page-0a.svg", "notes.txt", "report.json~"})
    EXPECT_FALSE(is_kit_file_name(n)) << n;
}

TEST(KitFolder, ANewKitReplacesTheOldOneWholeWithItsParentsMade) {
  test::TempDir dir;
  const std::string out = dir.path("a/b/kit");
  write_kit_folder(out, kit("one", 3));
  EXPECT_EQ(names_in(out), (std::set<std::string>{"report.json", "pieces.obj", "page-01.svg", "page-02.svg", "page-03.svg"}));
  write_kit_folder(out, kit("two", 1));
  // The shorter kit's folder has no page of the longer one.
  EXPECT_EQ(names_in(out), (std::set<std::string>{"report.json", "pieces.obj", "page-01.svg"}));
  EXPECT_EQ(slurp(out + "/pieces.obj"), "# two\n");
  EXPECT_EQ(names_in(dir.path("a/b")), std::set<std::string>{"kit"});  // no temporary folder left
}

TEST(KitFolder, TheUsersOwnFilesStayAndOldPagesGo) {
  test::TempDir dir;
  const std::string out = dir.path("kit");
  write_kit_folder(out, kit("one", 3));
  test::write_text(out + "/my notes.txt", "mine");
  write_kit_folder(out, kit("two", 2));
  EXPECT_EQ(names_in(out), (std::set<std::string>{"my notes.txt", "report.json", "pieces.obj", "page-01.svg", "page-02.svg"}));
  EXPECT_EQ(slurp(out + "/my notes.txt"), "mine");
  EXPECT_EQ(slurp(out + "/page-02.svg"), "<svg>two</svg>");
}

TEST(KitFolder, AFailedWriteLeavesTheFolderAsItWas) {
  test::TempDir dir;
  const std::string out = dir.path("kit");
  write_kit_folder(out, kit("one", 2));
  // A file that cannot be written (its folder does not exist), and a check that refuses.
  std::vector<OutputFile> bad = kit("two", 1);
  bad.push_back({"no/such/folder.txt", "x"});
  EXPECT_THROW(write_kit_folder(out, bad), OutputError);
  EXPECT_THROW(write_kit_folder(out, kit("three", 1), [](const std::string&) { throw KitCheckError("no"); }),
               KitCheckError);
  EXPECT_EQ(names_in(out), (std::set<std::string>{"report.json", "pieces.obj", "page-01.svg", "page-02.svg"}));
  EXPECT_EQ(slurp(out + "/pieces.obj"), "# one\n");
  EXPECT_EQ(names_in(dir.dir()), std::set<std::string>{"kit"});
  // A failed write into a new folder leaves none of the parents it made behind, and a folder
  // behind a file cannot be made.
  EXPECT_THROW(write_kit_folder(dir.path("new/deeper/kit"), bad), OutputError);
  test::write_text(dir.path("file"), "a file");
  EXPECT_THROW(write_kit_folder(dir.path("file/sub/kit"), kit("four", 1)), OutputError);
  EXPECT_EQ(names_in(dir.dir()), (std::set<std::string>{"kit", "file"}));
}

TEST(KitFolder, ATerminatedWriteLeavesNoTemporaryFolder) {
  test::TempDir dir;
  const std::string out = dir.path("kit");
  write_kit_folder(out, kit("one", 1));
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    install_output_cleanup_handlers();
    // SIGTERM arrives once every file is in the temporary folder, before the kit moves.
    write_kit_folder(out, kit("two", 2), [](const std::string&) { ::kill(::getpid(), SIGTERM); });
    ::_exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_EQ(names_in(dir.dir()), std::set<std::string>{"kit"});
  EXPECT_EQ(slurp(out + "/pieces.obj"), "# one\n");
}

TEST(KitFolder, TemporaryFoldersOfKilledRunsAreRemoved) {
  test::TempDir dir;
  // The temporary folder a run killed outright left behind: its process is gone.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) ::_exit(0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  const std::string stale = dir.path(".kit.qc-tmp-" + std::to_string(child) + "-0");
  fs::create_directory(stale);
  test::write_text(stale + "/pieces.obj", "# half\n");
  // One of a live process (this one) stays: it may still be writing.
  const std::string live = dir.path(".kit.qc-tmp-" + std::to_string(::getpid()) + "-99");
  fs::create_directory(live);
  write_kit_folder(dir.path("kit"), kit("one", 1));
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
}

TEST(KitFolder, NoRunReplacesItsOwnInput) {
  test::TempDir dir;
  const std::string out = dir.path("kit");
  write_kit_folder(out, kit("one", 1));
  EXPECT_THROW(check_output_spares_input(out, out + "/pieces.obj"), UsageError);
  EXPECT_THROW(check_output_spares_input(dir.path("kit/"), out + "/pieces.obj"), UsageError);
  test::write_text(dir.path("mesh.obj"), "v 0 0 0\n");
  EXPECT_THROW(check_output_spares_input(dir.path("mesh.obj"), dir.path("mesh.obj")), UsageError);
  // A mesh of another name beside the kit is safe: the kit moves in file by file around it.
  test::write_text(out + "/cow.obj", "v 0 0 0\n");
  EXPECT_NO_THROW(check_output_spares_input(out, out + "/cow.obj"));
  write_kit_folder(out, kit("two", 1));
  EXPECT_EQ(slurp(out + "/cow.obj"), "v 0 0 0\n");
}

}  // namespace
}  // namespace qc
