// Running a parameter map (<sweep>): every grid point is a scenario already
// read and validated (scenario/scenario.h), studied with exactly what its chosen
// metrics need (a simulation for run metrics, the stability analysis for
// lambda_max, the robustness search for dvx_max, dphi_max, dphidot_max).
// Points are spread over worker threads, or over the processes of an MPI
// run (docs/distributed-sweeps.md); each point is independent and its
// result is stored by grid index, so the map is identical for any thread or
// process count. A point that fails (LQR design, fixed point, the run
// itself) keeps its outcome and reason and never stops the map.
//
// With a journal folder, every finished point is checkpointed as it goes
// (study/sweep_journal.h) and a rerun of the same sweep computes only the
// points the journal does not have yet.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "study/sweep_types.h"
#include "study/progress.h"
#include "scenario/scenario.h"
#include "study/sweep_transport.h"

namespace vppsim {

struct SweepRunOptions {
  unsigned threads = 0;  // 0: the scenario's <sweep threads>, and if that is 0 every core
  Progress::Mode progress = Progress::Mode::Auto;
  // Where the checkpoint lives: journal_dir/sweep.journal, created or
  // resumed. Empty: no journal, nothing is written (vppsim check).
  std::string journal_dir;
  // The --set overrides as written: part of the journal's fingerprint.
  std::vector<std::string> overrides;
};

// One configuration studied for the given metrics, as a grid point is
// (values and variant left empty): its outcome, and the metrics when it is
// ok; claim columns (claimMetricNames) evaluate the scenario's claims.
SweepPoint studyMetrics(const Scenario& sc, const std::vector<std::string>& metrics);

// On this process's threads. With a journal, the points it already holds
// are taken from it (checked against the grid: a ScenarioError otherwise)
// and only the others are computed; a line on stderr says so, even when
// the progress display is quiet.
SweepResult runSweep(const Scenario& scenario, const SweepRunOptions& options);

// On every process of the transport: the coordinator (rank 0) owns the
// journal (options.journal_dir must be set), hands out the unfinished grid
// indices in increasing order, one at a time to whichever process asks
// (dynamic load balance), computes points itself on one thread besides,
// and collects the results; each worker computes one point at a time.
// options.threads is not used. Every worker must have read the same
// scenario: its greeting carries its fingerprint, and a different one fails
// the run with a ScenarioError. When the coordinator fails (a bad journal,
// a bad message), it answers every worker "stop" and then throws; a worker
// that fails outside a point ends the whole run (abortAll). Returns the
// result on the coordinator, nullopt on the workers.
std::optional<SweepResult> runDistributedSweep(const Scenario& scenario, const SweepRunOptions& options,
                                               SweepTransport& transport);

// The sweep as the command line runs it: distributed over MPI when this
// process was started by an MPI launcher with several processes
// (study/sweep_mpi.h), runSweep otherwise. Returns nullopt on the MPI workers:
// only the coordinator writes the outputs.
std::optional<SweepResult> runSweepJob(const Scenario& scenario, const SweepRunOptions& options);

}  // namespace vppsim
