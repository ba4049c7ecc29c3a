// The checkpoint of a parameter map (docs/distributed-sweeps.md): every
// finished grid point is appended to DIR/sweep.journal as one self-checking
// text line and fsync'ed before the next is written, so a sweep killed at
// any moment (SIGKILL, a lost node, a power cut) loses at most the points
// that were still running. Started again with the same command, the sweep
// reads the journal back, skips the points in it and computes the rest.
//
// Why text lines with a checksum: a write cut short by the kill leaves a
// torn last line, which the checksum (or the missing newline) exposes, so it
// is dropped; every line before it was fsync'ed whole. Numbers are written
// as the result files write them (formatNumber: the shortest text that
// strtod reads back to the same double), so a resumed map writes the same
// sweep.csv bytes as an uninterrupted one.
//
// The journal is tied to its sweep by a fingerprint of everything that
// decides the results (the scenario file's bytes, the --set overrides, the
// metrics and the grid). A journal of another sweep is refused with a
// ScenarioError (exit status 2), never mixed in.
#pragma once

#include <cstddef>
#include <chrono>
#include <mutex>
#include <string>
#include <vector>

#include "study/sweep_types.h"
#include "scenario/scenario.h"

namespace vppsim {

// 16 lowercase hex digits: FNV-1a (64 bit) of the journal format version,
// the bytes of scenario.file, each override as written, in order, the
// metric names, every axis (path and values) and, when there are some, the
// variant names. Throws std::invalid_argument
// when the scenario was not read from a file, ScenarioError when the file
// cannot be read.
std::string sweepFingerprint(const Scenario& scenario, const std::vector<std::string>& overrides);

// One finished grid point as it is journaled and sent between MPI ranks.
struct JournalRecord {
  std::size_t index = 0;  // index into the sweep's points: variant slowest, then the first axis
  SweepPoint point;
};

// The line of a record, '\n' included:
//   index TAB values TAB outcome TAB metrics TAB reason TAB checksum
// and, in a sweep with variants (<compare> or a law axis), the point's
// variant after the index (escaped as the reason):
//   index TAB variant TAB values TAB outcome TAB metrics TAB reason TAB checksum
// values "v1,v2" and metrics "name=v,name=v" in %.17g ("nan", "inf" for
// those), metrics empty for a failed point; the reason with backslash,
// tab, CR and LF escaped as \\ \t \r \n; the checksum is FNV-1a 64 of
// everything before the last tab, as 16 hex digits.
std::string journalLine(const JournalRecord& record);
// Parses a line (with or without its '\n'). False when it is not a
// well-formed record with a matching checksum: a torn or damaged line.
bool parseJournalLine(const std::string& line, JournalRecord& record);

// DIR/sweep.journal, open for appending, with the records already in it.
class SweepJournal {
 public:
  static constexpr const char* kFileName = "sweep.journal";

  // Creates dir and a new journal (header line: format, fingerprint, number
  // of points, scenario name), or opens the existing one, locks it (flock)
  // so that a second vppsim cannot append to it at the same time (a
  // filesystem without locks only gets a warning on stderr), reads its
  // records and cuts off a damaged tail (a torn last line). Throws
  // ScenarioError, naming the file and the line, when the journal belongs
  // to another fingerprint, is not a sweep journal, has a damaged line with
  // valid records after it, holds a record vppsim does not write (an
  // unknown outcome, a reason that is not free text, metrics at a failed
  // point, a non-finite value of a metric every ok point has: a line forged
  // with a recomputed checksum is refused, not recomputed), repeats a grid
  // index or has an index outside [0, points), is a symbolic link or not a
  // regular file (never followed: created with O_EXCL, opened with
  // O_NOFOLLOW), or is locked by another process; std::runtime_error when
  // it cannot be created, read or written.
  SweepJournal(const std::string& dir, const std::string& fingerprint, const std::string& scenario_name,
               std::size_t points);
  ~SweepJournal();
  SweepJournal(const SweepJournal&) = delete;
  SweepJournal& operator=(const SweepJournal&) = delete;

  const std::string& path() const { return path_; }
  // The records found when it was opened, in file order.
  const std::vector<JournalRecord>& records() const { return records_; }
  // Bytes of a damaged tail that were cut off when it was opened (0: none).
  std::size_t droppedBytes() const { return dropped_bytes_; }

  // Appends the record's line with one write, at once (a killed process
  // loses nothing written), and fdatasyncs the journal when the last sync
  // is kSyncInterval old (a power cut loses at most the lines of that
  // interval): a sync per line cost as much as a native-engine point
  // (docs/distributed-sweeps.md). Thread-safe. Throws std::runtime_error
  // when the write or the fsync fails.
  void append(const JournalRecord& record);
  // Syncs what append wrote since the last sync; at the end of a sweep.
  void sync();
  static constexpr std::chrono::milliseconds kSyncInterval{100};

 private:
  std::string path_;
  int fd_ = -1;
  std::vector<JournalRecord> records_;
  std::size_t dropped_bytes_ = 0;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_sync_ = std::chrono::steady_clock::now();
  bool unsynced_ = false;
};

}  // namespace vppsim
