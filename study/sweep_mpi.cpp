// The MPI transport of distributed sweeps; see sweep_mpi.h.
#include "study/sweep_mpi.h"

#include <chrono>
#include <cstdlib>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <thread>

#ifdef VPPSIM_WITH_MPI
// The C API only: the deprecated C++ bindings would need their own library.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace vppsim {
namespace {
// The first of these variables that is set, as a number; -1 when none is.
int environmentNumber(std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (const char* value = std::getenv(name)) return std::atoi(value);
  return -1;
}

#ifdef VPPSIM_WITH_MPI
constexpr int kTagText = 1;   // worker -> coordinator: greeting or result
constexpr int kTagIndex = 2;  // coordinator -> worker: next index or stop
constexpr auto kPollInterval = std::chrono::microseconds(200);

class MpiTransport final : public SweepTransport {
 public:
  MpiTransport() {
    int provided = MPI_THREAD_SINGLE;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    if (provided < MPI_THREAD_FUNNELED) {
      MPI_Finalize();
      throw std::runtime_error("the MPI library does not support MPI_THREAD_FUNNELED");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiTransport() override { MPI_Finalize(); }

  int rank() const override { return rank_; }
  int size() const override { return size_; }

  Message receiveFromAnyWorker() override {
    MPI_Status status;
    for (int arrived = 0;;) {
      MPI_Iprobe(MPI_ANY_SOURCE, kTagText, MPI_COMM_WORLD, &arrived, &status);
      if (arrived) break;
      std::this_thread::sleep_for(kPollInterval);
    }
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    Message m;
    m.worker = status.MPI_SOURCE;
    m.text.resize(static_cast<std::size_t>(count));
    MPI_Recv(m.text.data(), count, MPI_CHAR, status.MPI_SOURCE, kTagText, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return m;
  }

  void sendIndex(int worker, long long index) override {
    MPI_Send(&index, 1, MPI_LONG_LONG, worker, kTagIndex, MPI_COMM_WORLD);
  }

  void sendToCoordinator(const std::string& text) override {
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kTagText, MPI_COMM_WORLD);
  }

  long long receiveIndex() override {
    long long index = kStop;
    MPI_Request request;
    MPI_Irecv(&index, 1, MPI_LONG_LONG, 0, kTagIndex, MPI_COMM_WORLD, &request);
    for (int done = 0;;) {
      MPI_Test(&request, &done, MPI_STATUS_IGNORE);
      if (done) return index;
      std::this_thread::sleep_for(kPollInterval);
    }
  }

  [[noreturn]] void abortAll(int status) override {
    MPI_Abort(MPI_COMM_WORLD, status);
    std::exit(status);  // MPI_Abort does not return; this keeps [[noreturn]] honest
  }

 private:
  int rank_ = 0;
  int size_ = 1;
};
#endif
}  // namespace

MpiLaunch mpiLaunch() {
  MpiLaunch launch;
  const int size = environmentNumber({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"});
  const int rank = environmentNumber({"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"});
  launch.launched = size >= 0 || std::getenv("PMIX_RANK") != nullptr;
  if (!launch.launched) return launch;
  launch.rank = rank < 0 ? 0 : rank;
  const int tasks = size >= 0 ? size : environmentNumber({"SLURM_STEP_NUM_TASKS"});
  launch.size = tasks > 0 ? tasks : 0;
  return launch;
}

std::unique_ptr<SweepTransport> startMpiTransport() {
#ifdef VPPSIM_WITH_MPI
  return std::make_unique<MpiTransport>();
#else
  throw std::runtime_error(
      "started by an MPI launcher, but this vppsim was built without MPI (install libopenmpi-dev and "
      "rebuild); a plain `vppsim sweep` runs on the threads of one machine");
#endif
}

}  // namespace vppsim
