// How the processes of a distributed sweep talk (docs/distributed-sweeps.md).
// The sweep logic (study/sweep_run.h, runDistributedSweep) is written against
// this interface only; study/sweep_mpi.h implements it with MPI. Keeping the
// two apart lets the protocol be tested in one process with threads.
//
// The protocol is a work queue with one coordinator (rank 0) and workers
// (ranks 1 .. size-1): a worker sends a message (its greeting first, then
// each result), and every message asks for the next grid index; the
// coordinator answers each with one index or with "stop". Messages are text
// (journal lines, study/sweep_journal.h), indices are integers.
#pragma once

#include <string>

namespace vppsim {

class SweepTransport {
 public:
  virtual ~SweepTransport() = default;

  virtual int rank() const = 0;  // 0: the coordinator
  virtual int size() const = 0;  // number of processes, coordinator included

  // Coordinator side.
  struct Message {
    int worker = 0;
    std::string text;
  };
  // Blocks until some worker's message arrives.
  virtual Message receiveFromAnyWorker() = 0;
  // kStop: no more work, the worker leaves.
  virtual void sendIndex(int worker, long long index) = 0;

  // Worker side.
  virtual void sendToCoordinator(const std::string& text) = 0;
  // Blocks until the coordinator's answer arrives: an index or kStop.
  virtual long long receiveIndex() = 0;

  // Ends every process of the run at once with this exit status: for a
  // worker that cannot go on, since the coordinator would wait for its
  // answer for ever.
  [[noreturn]] virtual void abortAll(int status) = 0;

  static constexpr long long kStop = -1;
};

}  // namespace vppsim
