// The parameter map over the grid points of a <sweep>; see sweep_run.h.
#include "study/sweep_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "analysis/metric_names.h"
#include "study/claims.h"
#include "study/outcomes.h"
#include "study/parallel.h"
#include "study/study.h"
#include "study/sweep_journal.h"
#include "study/sweep_mpi.h"

namespace vppsim {
namespace {
// The first message of a worker: "ready" TAB its scenario's fingerprint.
constexpr const char* kGreeting = "ready\t";

bool anyOf(const std::vector<std::string>& chosen, const std::vector<std::string>& group) {
  for (const auto& m : chosen)
    if (std::find(group.begin(), group.end(), m) != group.end()) return true;
  return false;
}

// The point's own metrics (not its claims'): what the study of the
// scenario itself measures. No metric: nothing is run.
SweepPoint studyOwnMetrics(const Scenario& sc, const std::vector<std::string>& metrics) {
  StudyOptions options;
  options.vpp_estimate = anyOf(metrics, vppEstimateMetricNames());
  options.trajectory = options.vpp_estimate;
  options.simulate = options.vpp_estimate || anyOf(metrics, metricNames());
  options.stability = anyOf(metrics, stabilityMetricNames());
  for (const std::string& m : metrics) options.stability = options.stability || eigenvalueMetricIndex(m) > 0;
  options.robustness = anyOf(metrics, robustnessMetricNames());
  SweepPoint point;
  point.outcome = studyOutcomeName(StudyOutcome::Ok);
  if (metrics.empty()) return point;
  StudyRun run;
  try {
    run = runStudy(sc, options);
  } catch (const std::exception& e) {
    // Bad parameter combinations are rejected when the scenario is read;
    // whatever still goes wrong at one point is that point's outcome.
    point.outcome = studyOutcomeName(StudyOutcome::Error);
    point.reason = e.what();
    return point;
  }
  if (!run.endedNormally()) {
    point.outcome = run.outcome();
    point.reason = run.reason();
  } else if (run.stability && !run.stability->ok) {
    point.outcome = studyOutcomeName(StudyOutcome::NoStability);
    point.reason = run.stability->failure;
  }
  if (!isOkOutcome(point.outcome)) return point;
  const std::vector<double> magnitudes =
      run.stability ? sortedEigenvalueMagnitudes(*run.stability) : std::vector<double>{};
  for (const auto& m : metrics) {
    const std::size_t k = eigenvalueMetricIndex(m);
    if (k == 0)
      point.metrics[m] = run.metrics.at(m);
    else
      point.metrics[m] = k <= magnitudes.size() ? magnitudes[k - 1] : std::nan("");
  }
  return point;
}

}  // namespace

SweepPoint studyMetrics(const Scenario& sc, const std::vector<std::string>& metrics) {
  const std::vector<std::string> claim_metrics = claimMetricNames(sc.claims);
  std::vector<std::string> own;
  bool claims = false;
  for (const std::string& m : metrics) {
    if (std::find(claim_metrics.begin(), claim_metrics.end(), m) != claim_metrics.end())
      claims = true;
    else
      own.push_back(m);
  }
  SweepPoint point = studyOwnMetrics(sc, own);
  if (claims && isOkOutcome(point.outcome)) {
    Metrics values;
    putClaimMetrics(evaluateClaims(sc.claims), values);
    for (const std::string& m : metrics)
      if (values.count(m)) point.metrics[m] = values.at(m);
  }
  return point;
}

namespace {
SweepPoint studyPoint(const SweepGridPoint& grid, const std::vector<std::string>& metrics) {
  SweepPoint point = studyMetrics(grid.scenario, metrics);
  point.variant = grid.variant;
  point.values = grid.values;
  return point;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A result read back (from the journal or from a worker) must be a point
// of this grid: the fingerprint makes a mismatch nearly impossible, and
// this makes it certain.
void checkAgainstGrid(const JournalRecord& r, const SweepOptions& sweep, const std::string& where) {
  const std::string at = where + ": grid point " + std::to_string(r.index);
  if (r.index >= sweep.points.size())
    throw ScenarioError(at + " is outside the " + std::to_string(sweep.points.size()) +
                        " points of the sweep");
  if (r.point.values != sweep.points[r.index].values || r.point.variant != sweep.points[r.index].variant)
    throw ScenarioError(at + " has other parameter values or another variant than the grid");
  if (!isOkOutcome(r.point.outcome)) return;
  bool same = r.point.metrics.size() == sweep.metrics.size();
  for (const std::string& m : sweep.metrics) same = same && r.point.metrics.count(m) == 1;
  if (!same) throw ScenarioError(at + " has other metrics than the sweep's");
}

// The points of a sweep as they finish: stored by grid index, journaled
// first when there is a journal, and counted on the progress display.
// record() is thread-safe.
class SweepState {
 public:
  SweepState(const Scenario& sc, const SweepRunOptions& options, unsigned threads) : sweep_(sc.sweep) {
    result_.axes = sweep_.parameters;
    result_.metrics = sweep_.metrics;
    result_.variants = sweep_.variants;
    result_.threads = threads;
    result_.points.resize(sweep_.points.size());
    done_.assign(sweep_.points.size(), false);
    std::size_t resumed = 0;
    if (!options.journal_dir.empty()) {
      journal_ = std::make_unique<SweepJournal>(options.journal_dir, sweepFingerprint(sc, options.overrides),
                                                sc.name, sweep_.points.size());
      for (const JournalRecord& r : journal_->records()) {
        checkAgainstGrid(r, sweep_, journal_->path());
        result_.points[r.index] = r.point;
        done_[r.index] = true;
        ++resumed;
      }
      // Said even when quiet: results taken from a file should never go unnoticed.
      if (resumed > 0 || journal_->droppedBytes() > 0)
        std::fprintf(stderr, "sweep: resuming from %s: %zu of %zu points done%s\n", journal_->path().c_str(),
                     resumed, sweep_.points.size(),
                     journal_->droppedBytes() > 0 ? ", a torn last line dropped" : "");
    }
    // The display counts only what this run computes, so that its ETA is
    // not skewed by the points taken from the journal.
    const std::size_t left = sweep_.points.size() - resumed;
    progress_ =
        std::make_unique<Progress>("sweep", left, left > 0 ? options.progress : Progress::Mode::Quiet);
  }

  // Grid indices still to compute, increasing.
  std::vector<std::size_t> unfinished() const {
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < done_.size(); ++i)
      if (!done_[i]) todo.push_back(i);
    return todo;
  }

  void record(std::size_t index, const SweepPoint& point) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_.at(index))
      throw std::logic_error("sweep: grid point " + std::to_string(index) + " finished twice");
    if (journal_) journal_->append({index, point});
    result_.points[index] = point;
    done_[index] = true;
    progress_->update(++computed_);
  }

  SweepResult finish(double seconds) {
    if (journal_) journal_->sync();
    progress_->finish();
    result_.seconds = seconds;
    return std::move(result_);
  }

 private:
  const SweepOptions& sweep_;
  SweepResult result_;
  std::vector<bool> done_;
  std::unique_ptr<SweepJournal> journal_;
  std::unique_ptr<Progress> progress_;
  std::size_t computed_ = 0;
  std::mutex mutex_;
};

// The coordinator's queue of unfinished indices, shared by its own compute
// thread and the workers' requests. The first failure stops it: no index
// is handed out after that.
class WorkQueue {
 public:
  std::optional<std::size_t> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (failure_ || next_ == todo_.size()) return std::nullopt;
    return todo_[next_++];
  }
  void fill(std::vector<std::size_t> todo) {
    std::lock_guard<std::mutex> lock(mutex_);
    todo_ = std::move(todo);
  }
  void fail(std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!failure_) failure_ = e;
  }
  std::exception_ptr failure() {
    std::lock_guard<std::mutex> lock(mutex_);
    return failure_;
  }

 private:
  std::mutex mutex_;
  std::vector<std::size_t> todo_;
  std::size_t next_ = 0;
  std::exception_ptr failure_;
};

// Opens the journal and fills the queue; a failure is kept in the queue,
// so that the workers are still served below, each with "stop", and none
// waits for ever. Returns the fingerprint ("" when it failed first).
std::string startCoordinator(const Scenario& sc, const SweepRunOptions& options,
                             const SweepTransport& transport, WorkQueue& queue,
                             std::unique_ptr<SweepState>& state) {
  std::string fingerprint;
  try {
    if (options.journal_dir.empty())
      throw std::invalid_argument("a distributed sweep needs its journal folder (--out)");
    fingerprint = sweepFingerprint(sc, options.overrides);
    state = std::make_unique<SweepState>(sc, options, static_cast<unsigned>(transport.size()));
    queue.fill(state->unfinished());
  } catch (...) {
    queue.fail(std::current_exception());
  }
  return fingerprint;
}

// A worker's message: its greeting, checked against our fingerprint, or
// the result of the grid point it was given. Throws when it is neither.
void takeWorkerMessage(const SweepTransport::Message& m, const std::string& fingerprint, long long assigned,
                       const Scenario& sc, const std::unique_ptr<SweepState>& state) {
  const std::string who = "rank " + std::to_string(m.worker);
  if (m.text.rfind(kGreeting, 0) == 0) {
    const std::string theirs = m.text.substr(std::string(kGreeting).size());
    if (!fingerprint.empty() && theirs != fingerprint)
      throw ScenarioError(who + " read another scenario (fingerprint " + theirs + ", rank 0 has " +
                          fingerprint + "): every process needs the same scenario file and --set options");
    return;
  }
  JournalRecord r;
  if (!parseJournalLine(m.text, r)) throw std::runtime_error(who + " sent a damaged result");
  if (static_cast<long long>(r.index) != assigned)
    throw std::runtime_error(who + " sent grid point " + std::to_string(r.index) + ", it was given " +
                             std::to_string(assigned));
  checkAgainstGrid(r, sc.sweep, who);
  state->record(r.index, r.point);
}

// Answers every worker's messages with the next index, until each has been
// told to stop. Throws only when the transport itself fails.
void serveWorkers(const Scenario& sc, const std::string& fingerprint, SweepTransport& transport,
                  WorkQueue& queue, const std::unique_ptr<SweepState>& state) {
  std::vector<long long> assigned(transport.size(), SweepTransport::kStop);
  for (int active = transport.size() - 1; active > 0;) {
    const SweepTransport::Message m = transport.receiveFromAnyWorker();
    try {
      takeWorkerMessage(m, fingerprint, assigned[m.worker], sc, state);
    } catch (...) {
      queue.fail(std::current_exception());
    }
    const auto next = queue.take();
    assigned[m.worker] = next ? static_cast<long long>(*next) : SweepTransport::kStop;
    transport.sendIndex(m.worker, assigned[m.worker]);
    if (!next) --active;
  }
}

SweepResult coordinate(const Scenario& sc, const SweepRunOptions& options, SweepTransport& transport) {
  const auto start = std::chrono::steady_clock::now();
  WorkQueue queue;
  std::unique_ptr<SweepState> state;
  const std::string fingerprint = startCoordinator(sc, options, transport, queue, state);

  // The coordinator computes too: its main thread only answers messages.
  std::thread local([&] {
    try {
      while (const auto i = queue.take())
        state->record(*i, studyPoint(sc.sweep.points[*i], sc.sweep.metrics));
    } catch (...) {
      queue.fail(std::current_exception());
    }
  });
  try {
    serveWorkers(sc, fingerprint, transport, queue, state);
  } catch (const std::exception& e) {
    // The transport itself failed, so the workers cannot be told to stop.
    queue.fail(std::current_exception());
    local.join();
    std::fprintf(stderr, "vppsim: rank 0: %s\n", e.what());
    transport.abortAll(4);
  }
  local.join();
  if (const std::exception_ptr failure = queue.failure()) std::rethrow_exception(failure);
  return state->finish(secondsSince(start));
}

void work(const Scenario& sc, const SweepRunOptions& options, SweepTransport& transport) {
  try {
    std::string message = kGreeting + sweepFingerprint(sc, options.overrides);
    for (;;) {
      transport.sendToCoordinator(message);
      const long long index = transport.receiveIndex();
      if (index == SweepTransport::kStop) return;
      const auto i = static_cast<std::size_t>(index);
      message = journalLine({i, studyPoint(sc.sweep.points.at(i), sc.sweep.metrics)});
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vppsim: rank %d: %s\n", transport.rank(), e.what());
    transport.abortAll(4);
  }
}
}  // namespace

SweepResult runSweep(const Scenario& sc, const SweepRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const unsigned threads = resolveThreadCount(options.threads ? options.threads : sc.sweep.threads);
  SweepState state(sc, options, threads);
  const std::vector<std::size_t> todo = state.unfinished();
  parallelFor(todo.size(), threads, [&](std::size_t k, unsigned) {
    state.record(todo[k], studyPoint(sc.sweep.points[todo[k]], sc.sweep.metrics));
  });
  return state.finish(secondsSince(start));
}

std::optional<SweepResult> runDistributedSweep(const Scenario& sc, const SweepRunOptions& options,
                                               SweepTransport& transport) {
  if (transport.rank() == 0) return coordinate(sc, options, transport);
  work(sc, options, transport);
  return std::nullopt;
}

std::optional<SweepResult> runSweepJob(const Scenario& sc, const SweepRunOptions& options) {
  const MpiLaunch launch = mpiLaunch();
  if (!launch.launched || launch.size == 1) return runSweep(sc, options);
  const std::unique_ptr<SweepTransport> transport = startMpiTransport();
  if (transport->size() == 1) return runSweep(sc, options);
  if (transport->rank() == 0 && options.threads > 1 && options.progress != Progress::Mode::Quiet)
    std::fprintf(stderr,
                 "vppsim: --threads is not used under MPI: every process computes one point at a time\n");
  return runDistributedSweep(sc, options, *transport);
}

}  // namespace vppsim
