// The output folder of a run, a sweep or an animation, claimed for the time
// vppsim writes into it (issue 14, docs/hardening.md "Output folders").
//
// A results folder may be shared, and anything may have been planted in it
// (a symlink named apex.csv.tmp, a user's own sweep_results_2023/). So
// nothing is ever written into the folder itself: claim() takes an exclusive
// lock on it (a second vppsim into the same folder is refused) and makes a
// fresh private staging folder inside it, `.vppsim-staging-XXXXXX`, where
// every file is created new (O_EXCL | O_NOFOLLOW). Only when every file is
// complete does commit() move them into the folder with rename(2), which
// replaces a planted symlink instead of following it, and remove the
// results of the previous run that the new one does not replace: only what
// that run's manifest `.vppsim-manifest` lists, and only names vppsim
// writes. A run that fails, throws or is interrupted before commit() leaves
// the folder as it was (the staging folder is removed; one left by a killed
// run is removed by the next claim).
#pragma once

#include <string>
#include <vector>

namespace vppsim {

// Whether name is a top-level entry vppsim writes into an output folder:
// the fixed result names (summary.json, apex.csv, variants, ...) and a
// map's sweep_<stem>.png / .dat and sweep_plots.gp, and the still frames
// frame_<k>.png and frames.gp of `vppsim animate --frames`. The one list, used to
// validate a manifest and to decide what a commit may move.
bool isResultEntryName(const std::string& name);

class OutputFolder {
 public:
  enum class Kind {
    Run,       // a run or a comparison: refuses a folder with files, unless force
    Sweep,     // the same, but goes on in a folder with its sweep.journal (a resume)
    Addition,  // adds to the results already there (animation.gif): no check, nothing removed
  };

  // Creates target (with its parents) and claims it as described above.
  // Throws ScenarioError (exit status 2) when target is not a folder, holds
  // files and force is not set, is in use by another vppsim, or holds one of
  // the result folders the run will write (`folders`, e.g. "variants") that
  // its manifest does not list: that is checked here, before the run, as
  // commit() would refuse it after.
  static OutputFolder claim(const std::string& target, bool force, Kind kind,
                            const std::vector<std::string>& folders = {});

  OutputFolder(OutputFolder&& other) noexcept;
  OutputFolder& operator=(OutputFolder&&) = delete;
  OutputFolder(const OutputFolder&) = delete;
  ~OutputFolder();  // without commit(): removes the staging folder

  const std::string& target() const { return target_; }
  // Where the files are written until commit().
  const std::string& staging() const { return staging_; }

  // Moves every result entry of the staging folder into the target, removes
  // the old manifest's entries that are not replaced, writes the new
  // manifest and removes the staging folder. Throws ScenarioError when a
  // folder to be replaced (variants/) is not listed in the old manifest (it
  // is someone else's), std::runtime_error when the file system fails.
  void commit();

 private:
  OutputFolder(std::string target, int fd, Kind kind);

  std::string target_;
  std::string staging_;
  int fd_ = -1;  // the target, open and locked
  Kind kind_ = Kind::Run;
};

// Creates path, which must not exist, with O_EXCL | O_NOFOLLOW, and writes
// text to it. Throws std::runtime_error "cannot write PATH: REASON" (a full
// disk, a file size limit); the partial file is removed.
void writeNewFile(const std::string& path, const std::string& text);

// A file written as it grows (the trajectory of a long run), created as
// writeNewFile does, through a bounded buffer.
class NewFileWriter {
 public:
  explicit NewFileWriter(const std::string& path);
  NewFileWriter(const NewFileWriter&) = delete;
  NewFileWriter& operator=(const NewFileWriter&) = delete;
  ~NewFileWriter();  // without close(): removes the partial file
  void write(const std::string& text);
  void close();

 private:
  void flush();
  std::string path_;
  int fd_ = -1;
  std::string buffer_;
};

// Creates a folder (and its parents) for result files, as
// std::filesystem::create_directories does, but never while an interrupted
// run removes its staging folder (which it would make again).
void createFolder(const std::string& path);

// Makes SIGINT and SIGTERM remove the staging folders of this process before
// it ends by the signal. Call once at the start of main(), before any thread
// is started (the signals are blocked in every thread and taken by one).
void removeStagingOnTermination();

}  // namespace vppsim
