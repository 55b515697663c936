#pragma once
/// \file kit_folder.h
/// Writing a kit's files into their output folder as one unit: a failed or interrupted run
/// leaves the folder as it was, and of two runs into one folder the last complete kit wins
/// whole (docs/robustness.md, "The output folder is the unit").

#include <functional>
#include <string>
#include <vector>

namespace qc {

/// One output file: its name inside the folder (no '/') and its bytes.
struct OutputFile {
  std::string name;
  std::string content;
};

/// Whether `name` is a file that a quadcraft run writes into its output folder (the kit's
/// files, `page-NN.svg` pages, and the temporary names of earlier versions): a folder holding
/// nothing else is a kit folder, which a new kit replaces whole.
bool is_kit_file_name(const std::string& name);

/// Writes `files` into `dir` as one unit. Every file is first written and flushed into a new
/// temporary folder beside `dir` (same parent, so the same file system); only when all are
/// complete does the kit move into place:
/// - `dir` missing, or holding only kit files (is_kit_file_name): the temporary folder and
///   `dir` are exchanged in one atomic rename (Linux renameat2 RENAME_EXCHANGE) and the old
///   kit is removed. Pages of a longer earlier kit go with it.
/// - `dir` holding other files too (the user's own): the kit's files are renamed into `dir`
///   one by one under an exclusive lock on `dir` (flock) with SIGINT, SIGTERM and SIGHUP
///   held back, and the earlier kit's surplus `page-NN.svg` files are removed; the user's
///   files are never touched.
/// A folder that is a mount point (another file system than its parent's) gets the temporary
/// folder inside it (`.qc-tmp-PID-N`) and the file-by-file move.
/// Parent folders that have to be made are removed again when the write fails. Temporary
/// folders of earlier runs into `dir` that were killed outright (their process is gone) are
/// removed first.
/// \param verify called with the temporary folder once every file is in it, before anything
///        moves into place: an exception it throws ends the write with the folder as it was
/// \throw OutputError naming the path and the reason when anything cannot be written; the
///        folder is then as it was and no temporary file is left.
void write_kit_folder(const std::string& dir, const std::vector<OutputFile>& files,
                      const std::function<void(const std::string&)>& verify = {});

/// Refuses a run that would replace or remove one of its own inputs: `input` is `dir` itself,
/// or a kit file name (is_kit_file_name) inside `dir`.
/// \throw UsageError naming both.
void check_output_spares_input(const std::string& dir, const std::string& input);

/// Installs handlers for SIGINT, SIGTERM and SIGHUP that remove the temporary folder of a
/// write_kit_folder in progress, then end the process as the signal would have. Call once,
/// early in main.
void install_output_cleanup_handlers();

}  // namespace qc
