// Claiming an output folder, writing into its private staging folder and
// committing the new results; why it is done this way is in output_folder.h.
#include "output/output_folder.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>
#include <system_error>
#include <thread>

#include <fcntl.h>
#include <pthread.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "output/output_files.h"
#include "scenario/scenario.h"  // ScenarioError
#include "study/sweep_journal.h"

namespace vppsim {
namespace {
namespace fs = std::filesystem;

constexpr const char* kManifest = ".vppsim-manifest";
constexpr const char* kStagingPrefix = ".vppsim-staging-";
// A manifest longer than this is not one vppsim wrote (it lists a few dozen names).
constexpr std::size_t kMaxManifestBytes = 64 * 1024;
// NewFileWriter's buffer: what a streamed file holds in memory at most.
constexpr std::size_t kWriteBuffer = 1 << 20;

// The staging folders of this process, removed on SIGINT / SIGTERM, and
// the mutex held while an entry is created in a staging folder or a
// staging folder is made, committed or removed. The SIGTERM thread takes it and never lets
// go (output/output_folder.h): a run that goes on writing then blocks at its
// next new file or folder instead of making the removed staging folder
// again. Recursive: commit() writes the manifest while it holds it.
std::recursive_mutex& stagingMutex() {
  static std::recursive_mutex m;
  return m;
}
std::set<std::string>& stagingFolders() {
  static std::set<std::string> folders;
  return folders;
}

bool isHiddenOwnEntry(const std::string& name) {
  return name == kManifest || name.rfind(kStagingPrefix, 0) == 0;
}

// The entry `name` of the folder open as fd, not followed if it is a symlink.
bool statEntry(int fd, const std::string& name, struct stat& st) {
  return ::fstatat(fd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0;
}

std::runtime_error systemFailure(const std::string& what, const std::string& path, int error) {
  return std::runtime_error("cannot " + what + " " + path + ": " + std::strerror(error));
}

// The valid entries of the folder's manifest, or none: the manifest is read
// without following a symlink, and a line that is not a result name vppsim
// writes (a path, "..", "/etc/passwd") is ignored.
std::set<std::string> readManifest(int dir_fd) {
  std::set<std::string> entries;
  // O_NONBLOCK: a FIFO planted under the manifest's name must not block.
  const int fd = ::openat(dir_fd, kManifest, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return entries;
  struct stat st;
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return entries;
  }
  std::string text;
  char buf[4096];
  ssize_t n;
  while (text.size() <= kMaxManifestBytes && (n = ::read(fd, buf, sizeof buf)) > 0)
    text.append(buf, static_cast<std::size_t>(n));
  ::close(fd);
  if (text.size() > kMaxManifestBytes) return entries;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    if (isResultEntryName(line)) entries.insert(line);
    start = end + 1;
  }
  return entries;
}

void removeQuietly(const std::string& path) {
  std::error_code ec;
  fs::remove_all(path, ec);  // does not follow symlinks
}
}  // namespace

bool isResultEntryName(const std::string& name) {
  for (const std::string& entry : resultEntries())
    if (name == entry) return true;
  // A map's files: sweep_<metric>.png, sweep_grid_<metric>.dat, sweep_line_<metric>.dat,
  // sweep_plots.gp; <metric> is letters, digits and '_' (output/sweep_output.cpp).
  const auto endsWith = [&](const std::string& suffix) {
    return name.size() > suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  // The still frames of `vppsim animate --frames`: frame_<k>.png, k decimal, and their frames.gp.
  if (name == files::kFramesScript) return true;
  if (name.rfind("frame_", 0) == 0 && endsWith(".png"))
    return name.size() > 10 && name.size() <= 19 &&
           std::all_of(name.begin() + 6, name.end() - 4, [](char c) { return c >= '0' && c <= '9'; });
  if (name.rfind("sweep_", 0) != 0) return false;
  if (!(endsWith(".png") || endsWith(".dat") || endsWith(".gp"))) return false;
  const std::string stem = name.substr(6, name.rfind('.') - 6);
  if (stem.empty() || stem.size() > 100) return false;
  return std::all_of(stem.begin(), stem.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

OutputFolder::OutputFolder(std::string target, int fd, Kind kind)
    : target_(std::move(target)), fd_(fd), kind_(kind) {}

OutputFolder::OutputFolder(OutputFolder&& other) noexcept
    : target_(std::move(other.target_)),
      staging_(std::move(other.staging_)),
      fd_(other.fd_),
      kind_(other.kind_) {
  other.staging_.clear();
  other.fd_ = -1;
}

OutputFolder::~OutputFolder() {
  if (!staging_.empty()) {
    std::lock_guard<std::recursive_mutex> lock(stagingMutex());
    removeQuietly(staging_);
    stagingFolders().erase(staging_);
  }
  if (fd_ >= 0) ::close(fd_);
}

OutputFolder OutputFolder::claim(const std::string& target, bool force, Kind kind,
                                 const std::vector<std::string>& folders) {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(target)) && !fs::is_directory(target))
    throw ScenarioError(target + ": --out names a file, not a folder");
  fs::create_directories(target, ec);
  if (ec) throw systemFailure("create", target, ec.value());
  const int fd = ::open(target.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw systemFailure("open", target, errno);
  OutputFolder folder(target, fd, kind);  // closes fd if anything below throws
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EWOULDBLOCK)
      throw ScenarioError(target +
                          ": in use by another vppsim (pid unknown); wait for it to finish, "
                          "or choose another --out");
    throw systemFailure("lock", target, errno);
  }
  // Staging folders of a killed run: vppsim's own, and no run is using them
  // while this one holds the lock.
  bool holds_files = false, has_journal = false;
  for (const fs::directory_entry& e : fs::directory_iterator(target)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(kStagingPrefix, 0) == 0) removeQuietly(e.path().string());
    holds_files = holds_files || !isHiddenOwnEntry(name);
    has_journal = has_journal || name == SweepJournal::kFileName;
  }
  // A typo in --out must not destroy an earlier study; a sweep goes on in
  // its journal's folder (the journal refuses another scenario's).
  if (kind != Kind::Addition && holds_files && !force && !(kind == Kind::Sweep && has_journal))
    throw ScenarioError(target +
                        ": the output folder already holds files; pass --force to replace "
                        "its results, or choose another --out");
  // A results folder the run will write (variants/) is replaced whole, so it
  // must be one a vppsim listed: refused here, before the run, rather than
  // after it in commit() (which checks again).
  if (!folders.empty() && holds_files) {
    const std::set<std::string> listed = readManifest(fd);
    for (const std::string& name : folders) {
      struct stat st;
      if (!listed.count(name) && statEntry(fd, name, st) && S_ISDIR(st.st_mode))
        throw ScenarioError((fs::path(target) / name).string() + ": a folder vppsim did not write (not in " +
                            (fs::path(target) / kManifest).string() +
                            "; someone else's, or a vppsim's from before manifests); move it away or "
                            "choose another --out");
    }
  }
  std::string pattern = (fs::path(target) / kStagingPrefix).string() + "XXXXXX";
  std::lock_guard<std::recursive_mutex> lock(stagingMutex());
  if (!::mkdtemp(pattern.data())) throw systemFailure("create a staging folder in", target, errno);
  folder.staging_ = pattern;
  stagingFolders().insert(pattern);
  return folder;
}

void OutputFolder::commit() {
  std::lock_guard<std::recursive_mutex> lock(stagingMutex());
  const std::set<std::string> old_entries = readManifest(fd_);
  std::set<std::string> new_entries;
  for (const fs::directory_entry& e : fs::directory_iterator(staging_)) {
    const std::string name = e.path().filename().string();
    if (isResultEntryName(name)) new_entries.insert(name);
  }
  const fs::path target(target_), staging(staging_);
  // A folder is replaced whole, so it must be vppsim's: listed in the old manifest.
  for (const std::string& name : new_entries) {
    struct stat st;
    if (statEntry(fd_, name, st) && S_ISDIR(st.st_mode) && old_entries.count(name) == 0)
      throw ScenarioError((target / name).string() + ": a folder vppsim did not write (not in " +
                          (target / kManifest).string() + "); move it away or choose another --out");
  }
  std::set<std::string> manifest = new_entries;
  if (kind_ == Kind::Addition) {
    manifest.insert(old_entries.begin(), old_entries.end());
  } else {
    for (const std::string& name : old_entries) {
      struct stat st;
      if (new_entries.count(name) || !statEntry(fd_, name, st)) continue;
      if (S_ISREG(st.st_mode) || S_ISDIR(st.st_mode)) removeQuietly((target / name).string());
    }
  }
  for (const std::string& name : new_entries) {
    struct stat st;
    // rename(2) replaces a file or a symlink in one step; an old folder is
    // first moved into the staging folder, which is removed below.
    if (statEntry(fd_, name, st) && S_ISDIR(st.st_mode) &&
        ::rename((target / name).c_str(), (staging / (".old-" + name)).c_str()) != 0)
      throw systemFailure("replace", (target / name).string(), errno);
    if (::rename((staging / name).c_str(), (target / name).c_str()) != 0)
      throw systemFailure("move into place", (target / name).string(), errno);
  }
  std::string text;
  for (const std::string& name : manifest) text += name + "\n";
  writeNewFile((staging / kManifest).string(), text);
  if (::rename((staging / kManifest).c_str(), (target / kManifest).c_str()) != 0)
    throw systemFailure("move into place", (target / kManifest).string(), errno);
  removeQuietly(staging_);
  stagingFolders().erase(staging_);
  staging_.clear();
}

NewFileWriter::NewFileWriter(const std::string& path) : path_(path) {
  std::lock_guard<std::recursive_mutex> lock(stagingMutex());
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0) throw systemFailure("create", path, errno);
  buffer_.reserve(kWriteBuffer);
}

NewFileWriter::~NewFileWriter() {
  if (fd_ < 0) return;
  ::close(fd_);
  ::unlink(path_.c_str());
}

void NewFileWriter::write(const std::string& text) {
  buffer_ += text;
  if (buffer_.size() >= kWriteBuffer) flush();
}

void NewFileWriter::flush() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw systemFailure("write", path_, n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void NewFileWriter::close() {
  flush();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(path_.c_str());
    throw systemFailure("write", path_, error);
  }
}

void writeNewFile(const std::string& path, const std::string& text) {
  NewFileWriter out(path);
  out.write(text);
  out.close();
}

void createFolder(const std::string& path) {
  std::lock_guard<std::recursive_mutex> lock(stagingMutex());
  fs::create_directories(path);
}

void removeStagingOnTermination() {
  // A full disk or a file size limit must be an error the run reports and
  // cleans up after (EFBIG), not a signal that kills it.
  std::signal(SIGXFSZ, SIG_IGN);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set] {
    int sig = 0;
    sigwait(&set, &sig);
    // Held to the end, so that no commit starts after the removal.
    stagingMutex().lock();
    // The run's other threads block at their next new file or folder; a
    // file an open writer extends meanwhile can keep the folder: try again.
    for (const std::string& folder : stagingFolders())
      for (int attempt = 0; attempt < 100 && fs::exists(fs::symlink_status(folder)); ++attempt)
        removeQuietly(folder);
    // End by the signal itself, as without this handler.
    std::signal(sig, SIG_DFL);
    pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
    std::raise(sig);
  }).detach();
}

}  // namespace vppsim
