// The checkpoint journal of a sweep; see sweep_journal.h.
#include "study/sweep_journal.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "analysis/metric_names.h"
#include "controllers/plugins.h"
#include "study/outcomes.h"
#include "scenario/text_rules.h"

namespace vppsim {
namespace {
// Bumped whenever the line format, the fingerprint's contents or the
// meaning of a value change, so that an old journal is refused rather than
// misread or mixed in. 2: the shortest number text, and settling times
// absent at a fallen point and measured against a running gait's own fixed
// point (analysis/metrics.h).
constexpr const char* kFormat = "vppsim-sweep-journal 2";

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t hash = 14695981039346656037ull) {
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

std::string hex16(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

// The result files' number text (scenario/text_rules.h): strtod reads it
// back to the same double.
std::string number(double v) { return formatNumber(v); }

bool parseNumber(const std::string& text, double& v) {
  if (text.empty()) return false;
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\\')
      out += "\\\\";
    else if (c == '\t')
      out += "\\t";
    else if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else
      out += c;
  }
  return out;
}

bool unescape(const std::string& s, std::string& out) {
  out.clear();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\\') {
      out += s[i];
      continue;
    }
    if (++i == s.size()) return false;
    switch (s[i]) {
      case '\\':
        out += '\\';
        break;
      case 't':
        out += '\t';
        break;
      case 'n':
        out += '\n';
        break;
      case 'r':
        out += '\r';
        break;
      default:
        return false;
    }
  }
  return true;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t end = s.find(sep, begin);
    parts.push_back(s.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

// text + TAB + its checksum + '\n'.
std::string sealed(const std::string& text) { return text + '\t' + hex16(fnv1a(text)) + '\n'; }

// The text before the checksum, when the line (without '\n') carries a
// matching one.
bool unseal(const std::string& line, std::string& text) {
  const std::size_t tab = line.rfind('\t');
  if (tab == std::string::npos || line.size() - tab - 1 != 16) return false;
  text = line.substr(0, tab);
  return hex16(fnv1a(text)) == line.substr(tab + 1);
}

// The plugin libraries loaded (controllers/plugins.h), one line each:
// "name version sha256 path". The loader admits no blank in a name or a
// version, so the first three words are the library's identity.
std::string pluginsRecord() {
  std::string text;
  for (const LoadedPlugin& p : loadedPlugins())
    text += (text.empty() ? "" : "\n") + p.name + ' ' + p.version + ' ' + p.sha256 + ' ' + p.path;
  return text;
}

// What a resumed sweep must match: the libraries' names, versions and
// SHA-256, not where they are now.
std::string pluginsIdentity(const std::string& record) {
  std::string identity;
  for (const std::string& line : split(record, '\n')) {
    std::size_t end = 0;
    for (int word = 0; word < 3 && end != std::string::npos; ++word) end = line.find(' ', end + (word ? 1 : 0));
    identity += line.substr(0, end) + '\n';
  }
  return record.empty() ? "" : identity;
}

// The header, with the plugins' record as a fifth field when some are
// loaded: a sweep without plugins keeps the header it always had.
std::string headerLine(const std::string& fingerprint, const std::string& scenario_name, std::size_t points) {
  const std::string plugins = pluginsRecord();
  return sealed(std::string(kFormat) + '\t' + fingerprint + '\t' + std::to_string(points) + '\t' +
                escape(scenario_name) + (plugins.empty() ? "" : '\t' + escape(plugins)));
}

std::runtime_error systemError(const std::string& what, const std::string& path) {
  return std::runtime_error("cannot " + what + " " + path + ": " + std::strerror(errno));
}

// Writes bytes with as many writes as it takes (one, for a journal line).
void writeUnsynced(int fd, const std::string& bytes, const std::string& path) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw systemError("write", path);
    done += static_cast<std::size_t>(n);
  }
}

void writeAll(int fd, const std::string& bytes, const std::string& path) {
  writeUnsynced(fd, bytes, path);
  if (::fdatasync(fd) != 0) throw systemError("fsync", path);
}

std::string readAll(int fd, const std::string& path) {
  std::string bytes;
  char buf[1 << 16];
  for (off_t offset = 0;;) {
    const ssize_t n = ::pread(fd, buf, sizeof buf, offset);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw systemError("read", path);
    if (n == 0) return bytes;
    bytes.append(buf, static_cast<std::size_t>(n));
    offset += n;
  }
}

// What is wrong with a record whose line checks out, or "" when nothing is.
// The checksum only shows that a line was written whole, not by whom: a
// line written by hand with a recomputed checksum would otherwise go into
// sweep.csv unchecked. A record must be one vppsim can write: a known
// outcome (study/outcomes.h, sweepPointOutcomeNames), a reason that is free
// text, no metrics at a failed point, and at an ok point finite values of
// the metrics that an ok point always has.
std::string recordProblem(const JournalRecord& r) {
  const std::vector<std::string>& outcomes = sweepPointOutcomeNames();
  // Every ok run has these, and lambda_max (the stability analysis
  // succeeded, else the point is no_stability); the others, a settling time
  // or a robustness limit, may be undefined (NaN).
  static const std::vector<std::string> always_finite = [] {
    std::vector<std::string> names = alwaysFiniteRunMetricNames();
    for (const std::string& n : stabilityMetricNames()) names.push_back(n);
    return names;
  }();
  const auto& p = r.point;
  bool known = false;
  for (const std::string& o : outcomes) known = known || o == p.outcome;
  if (!known) return "unknown outcome \"" + quotedForMessage(p.outcome) + "\"";
  if (const std::string problem = freeTextProblem(p.reason); !problem.empty()) return "reason: " + problem;
  if (!p.variant.empty())
    if (const std::string problem = nameProblem(p.variant); !problem.empty()) return "variant: " + problem;
  for (double v : p.values)
    if (!std::isfinite(v)) return "a parameter value is not finite";
  if (!isOkOutcome(p.outcome)) {
    if (!p.metrics.empty()) return "metrics at a failed point (" + p.outcome + ")";
    return "";
  }
  for (const auto& [name, v] : p.metrics)
    for (const std::string& f : always_finite)
      if (f == name && !std::isfinite(v)) return "metric " + name + " is not finite at an ok point";
  return "";
}

// The new file's directory entry must be durable too, or a power cut could
// lose the whole journal.
void syncDirectory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw systemError("open", dir);
  const int status = ::fsync(fd);
  ::close(fd);
  if (status != 0) throw systemError("fsync", dir);
}
}  // namespace

std::string sweepFingerprint(const Scenario& sc, const std::vector<std::string>& overrides) {
  if (sc.file.empty()) throw std::invalid_argument("a sweep journal needs a scenario read from a file");
  // Read with the scenario reader's own bounds: the file may have been
  // replaced (by a FIFO, a device) since it was read.
  const std::string bytes = readScenarioBytes(sc.file);
  // Each part is preceded by its length, so no two different inputs give
  // the same byte sequence.
  std::uint64_t hash = fnv1a(kFormat);
  auto add = [&](const std::string& part) { hash = fnv1a(std::to_string(part.size()) + ':' + part, hash); };
  add(bytes);
  add(std::to_string(overrides.size()));
  for (const std::string& o : overrides) add(o);
  add(std::to_string(sc.sweep.metrics.size()));
  for (const std::string& m : sc.sweep.metrics) add(m);
  add(std::to_string(sc.sweep.parameters.size()));
  for (const SweepParameter& p : sc.sweep.parameters) {
    add(p.path);
    add(std::to_string(p.values.size()));
    for (double v : p.values) add(number(v));
  }
  // Only with variants, so that a sweep without them keeps the fingerprint
  // it had before variants existed.
  if (!sc.sweep.variants.empty()) {
    add("variants " + std::to_string(sc.sweep.variants.size()));
    for (const std::string& v : sc.sweep.variants) add(v);
  }
  // Likewise only with plugins: their libraries decide the results too.
  if (const std::string plugins = pluginsIdentity(pluginsRecord()); !plugins.empty()) add("plugins " + plugins);
  return hex16(hash);
}

std::string journalLine(const JournalRecord& r) {
  std::string values;
  for (double v : r.point.values) values += (values.empty() ? "" : ",") + number(v);
  std::string metrics;
  for (const auto& [name, v] : r.point.metrics)
    metrics += (metrics.empty() ? "" : ",") + name + "=" + number(v);
  // The variant, when there is one, after the index: the key of a job is
  // (variant, point); a line without it is one of a sweep without variants.
  const std::string variant = r.point.variant.empty() ? "" : escape(r.point.variant) + '\t';
  return sealed(std::to_string(r.index) + '\t' + variant + values + '\t' + r.point.outcome + '\t' + metrics +
                '\t' + escape(r.point.reason));
}

bool parseJournalLine(const std::string& line_in, JournalRecord& r) {
  std::string line = line_in;
  if (!line.empty() && line.back() == '\n') line.pop_back();
  std::string text;
  if (!unseal(line, text)) return false;
  std::vector<std::string> fields = split(text, '\t');
  std::string variant;
  if (fields.size() == 6) {
    if (fields[1].empty() || !unescape(fields[1], variant)) return false;
    fields.erase(fields.begin() + 1);
  }
  if (fields.size() != 5) return false;
  const std::string& index = fields[0];
  if (index.empty() || index.size() > 18 || index.find_first_not_of("0123456789") != std::string::npos)
    return false;
  JournalRecord parsed;
  parsed.index = std::stoull(index);
  parsed.point.variant = variant;
  for (const std::string& v : split(fields[1], ',')) {
    double value;
    if (!parseNumber(v, value)) return false;
    parsed.point.values.push_back(value);
  }
  parsed.point.outcome = fields[2];
  if (parsed.point.outcome.empty()) return false;
  if (!fields[3].empty())
    for (const std::string& m : split(fields[3], ',')) {
      const std::size_t eq = m.find('=');
      double value;
      if (eq == 0 || eq == std::string::npos || !parseNumber(m.substr(eq + 1), value)) return false;
      if (!parsed.point.metrics.emplace(m.substr(0, eq), value).second) return false;
    }
  if (!unescape(fields[4], parsed.point.reason)) return false;
  r = std::move(parsed);
  return true;
}

namespace {
// Opens (or creates) the journal, never through a symbolic link: a results
// folder may come from someone else, and a link would make the sweep write
// wherever it points. O_NONBLOCK: a FIFO in its place must not block the
// open.
int openJournalFile(const std::string& path) {
  const int flags = O_RDWR | O_APPEND | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK;
  int fd = ::open(path.c_str(), flags);
  if (fd < 0 && errno == ENOENT) fd = ::open(path.c_str(), flags | O_CREAT | O_EXCL, 0644);
  if (fd < 0 && errno == ELOOP)
    throw ScenarioError(path +
                        ": is a symbolic link; a sweep journal is a file of its own. Remove the link "
                        "or use another --out");
  if (fd < 0) throw systemError("open", path);
  return fd;
}

// Refuses anything but a regular file, and takes the file's lock, or warns
// where the filesystem has none.
void checkAndLock(int fd, const std::string& path) {
  struct stat st;
  if (::fstat(fd, &st) != 0) throw systemError("stat", path);
  if (!S_ISREG(st.st_mode))
    throw ScenarioError(path + ": is not a regular file; remove it or use another --out");
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EWOULDBLOCK)
      throw ScenarioError(path +
                          ": in use by another vppsim sweep (it holds the file's lock); "
                          "let it finish or stop it first");
    // Some cluster filesystems have no locks (Lustre without -o flock):
    // the sweep still works, the guard against a second writer does not.
    std::fprintf(stderr, "vppsim: cannot lock %s (%s): make sure no other vppsim uses this folder\n",
                 path.c_str(), std::strerror(errno));
  }
}

// A journal without a whole header line: empty, or killed while the header
// was being written: nothing was recorded, so it starts afresh with
// `header`. Anything else is not ours to overwrite.
void startAfresh(int fd, const std::string& bytes, const std::string& header, const std::string& path,
                 const std::string& dir) {
  const std::string magic = kFormat;
  const bool torn_header = (bytes.size() <= magic.size() && magic.compare(0, bytes.size(), bytes) == 0) ||
                           bytes.rfind(magic, 0) == 0;
  if (!torn_header)
    throw ScenarioError(path + ": is not a vppsim sweep journal; move it away or use another --out");
  if (::ftruncate(fd, 0) != 0) throw systemError("truncate", path);
  writeAll(fd, header, path);
  syncDirectory(dir);
}

// Refuses a header line of another version or another sweep.
void checkHeader(const std::string& header_line, const std::string& path, const std::string& fingerprint,
                 std::size_t points) {
  std::string text;
  const std::vector<std::string> fields =
      unseal(header_line, text) ? split(text, '\t') : std::vector<std::string>{};
  std::string theirs;
  if ((fields.size() != 4 && fields.size() != 5) || fields[0] != kFormat ||
      (fields.size() == 5 && !unescape(fields[4], theirs)))
    throw ScenarioError(path + ":1: is not a vppsim sweep journal of this version (" + kFormat +
                        "); move it away or use another --out");
  // Before the fingerprint, which holds the plugins too: this says why.
  const std::string ours = pluginsRecord();
  if (pluginsIdentity(theirs) != pluginsIdentity(ours)) {
    const auto with = [](const std::string& record) {
      return record.empty() ? std::string("without plugin libraries")
                            : "with the plugin libraries [" + escape(record) + "]";
    };
    throw ScenarioError(path + ":1: was written " + with(theirs) + ", and this vppsim runs " + with(ours) +
                        " (name version sha256 path, \\n between libraries): a sweep resumes only with the "
                        "same plugin libraries, byte for byte. Load those, or delete the journal (or use "
                        "another --out) to start again");
  }
  if (fields[1] != fingerprint || fields[2] != std::to_string(points))
    throw ScenarioError(path + ": belongs to another sweep (fingerprint " + fields[1] + " with " + fields[2] +
                        " points; this one is " + fingerprint + " with " + std::to_string(points) +
                        "): the scenario file, the --set overrides or the grid differ. Rerun the same "
                        "command to resume it, or delete the journal (or use another --out) to start again");
}

// Refuses a valid record on line_number that vppsim would not have
// written there: a forged one, one outside the grid, or a repeated index.
void checkRecord(const JournalRecord& record, int line_number, const std::string& path, std::size_t points,
                 std::map<std::size_t, int>& line_of_index) {
  const std::string where = path + ":" + std::to_string(line_number) + ": ";
  if (const std::string problem = recordProblem(record); !problem.empty()) {
    throw ScenarioError(where + problem +
                        ": not a record vppsim writes; the journal was changed by "
                        "something else than vppsim. Delete it (or use another --out) to start again");
  } else if (record.index >= points) {
    throw ScenarioError(where + "grid index " + std::to_string(record.index) + " outside the " +
                        std::to_string(points) + " points of the sweep");
  } else if (!line_of_index.emplace(record.index, line_number).second) {
    throw ScenarioError(where + "repeats grid point " + std::to_string(record.index) + " (first on line " +
                        std::to_string(line_of_index[record.index]) + "); delete the journal to start again");
  }
}

// The records after the header, one per line, into `records`; returns the
// offset of the damaged tail (npos: none). A damaged line may only be the
// start of the tail the last kill left behind: nothing valid may follow it.
std::size_t readRecords(const std::string& bytes, std::size_t header_end, const std::string& path,
                        std::size_t points, std::vector<JournalRecord>& records) {
  std::map<std::size_t, int> line_of_index;
  std::size_t damaged_at = std::string::npos;
  int damaged_line = 0;
  int line_number = 2;  // the header is line 1
  for (std::size_t begin = header_end + 1; begin < bytes.size(); ++line_number) {
    const std::size_t end = bytes.find('\n', begin);
    const bool complete = end != std::string::npos;
    const std::size_t next = complete ? end + 1 : bytes.size();
    JournalRecord record;
    // A line without its newline was cut short, even if what is there
    // happens to check out.
    const bool valid = complete && parseJournalLine(bytes.substr(begin, end - begin), record);
    if (!valid) {
      if (damaged_at == std::string::npos) {
        damaged_at = begin;
        damaged_line = line_number;
      }
    } else if (damaged_at != std::string::npos) {
      throw ScenarioError(path + ":" + std::to_string(damaged_line) +
                          ": damaged, and valid records follow it: the journal was changed by something "
                          "else than vppsim; delete it to start again");
    } else {
      checkRecord(record, line_number, path, points, line_of_index);
      records.push_back(std::move(record));
    }
    begin = next;
  }
  return damaged_at;
}
}  // namespace

SweepJournal::SweepJournal(const std::string& dir, const std::string& fingerprint,
                           const std::string& scenario_name, std::size_t points)
    : path_((std::filesystem::path(dir) / kFileName).string()) {
  std::filesystem::create_directories(dir);
  fd_ = openJournalFile(path_);
  try {
    checkAndLock(fd_, path_);
    const std::string bytes = readAll(fd_, path_);
    const std::size_t header_end = bytes.find('\n');
    if (header_end == std::string::npos) {
      startAfresh(fd_, bytes, headerLine(fingerprint, scenario_name, points), path_, dir);
      return;
    }
    checkHeader(bytes.substr(0, header_end), path_, fingerprint, points);
    const std::size_t damaged_at = readRecords(bytes, header_end, path_, points, records_);
    if (damaged_at != std::string::npos) {
      dropped_bytes_ = bytes.size() - damaged_at;
      if (::ftruncate(fd_, static_cast<off_t>(damaged_at)) != 0 || ::fsync(fd_) != 0)
        throw systemError("cut the torn tail of", path_);
    }
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

SweepJournal::~SweepJournal() {
  // A sweep that ends normally has synced (sync()); one that unwinds keeps
  // what it wrote as far as the disk allows.
  if (unsynced_) ::fdatasync(fd_);
  ::close(fd_);
}

void SweepJournal::append(const JournalRecord& record) {
  const std::string line = journalLine(record);
  std::lock_guard<std::mutex> lock(mutex_);
  writeUnsynced(fd_, line, path_);
  unsynced_ = true;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_sync_ < kSyncInterval) return;
  if (::fdatasync(fd_) != 0) throw systemError("fsync", path_);
  last_sync_ = now;
  unsynced_ = false;
}

void SweepJournal::sync() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!unsynced_) return;
  if (::fdatasync(fd_) != 0) throw systemError("fsync", path_);
  last_sync_ = std::chrono::steady_clock::now();
  unsynced_ = false;
}

}  // namespace vppsim
