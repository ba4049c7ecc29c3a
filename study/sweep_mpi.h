// The MPI transport of distributed sweeps (study/sweep_transport.h,
// docs/distributed-sweeps.md). Only this file's .cpp includes mpi.h, and
// only when vppsim was built with MPI (VPPSIM_WITH_MPI, set by CMake when
// find_package(MPI COMPONENTS C) succeeds); without it the code builds and
// startMpiTransport() refuses.
//
// Whether to start MPI at all is decided from the launcher's environment,
// before MPI_Init: a plain `vppsim` never initialises MPI (Open MPI's
// singleton start would spawn a helper daemon), so it behaves exactly as a
// build without MPI and needs the MPI library only to be loadable.
#pragma once

#include <memory>

#include "study/sweep_transport.h"

namespace vppsim {

struct MpiLaunch {
  // Started by an MPI launcher: OMPI_COMM_WORLD_SIZE (Open MPI's mpirun),
  // PMI_SIZE (MPICH, Slurm PMI-2) or PMIX_RANK (PMIx, e.g. srun --mpi=pmix)
  // is set.
  bool launched = false;
  int rank = 0;  // OMPI_COMM_WORLD_RANK, PMI_RANK or PMIX_RANK; 0 when not launched
  // OMPI_COMM_WORLD_SIZE, PMI_SIZE, or Slurm's SLURM_STEP_NUM_TASKS under
  // PMIx; 1 when not launched, 0 when launched and the size is not known.
  int size = 1;
};
MpiLaunch mpiLaunch();

// MPI_Init_thread (MPI_THREAD_FUNNELED: rank 0 computes on a second thread
// that makes no MPI calls) and a transport over MPI_COMM_WORLD; MPI is
// finalised when it is destroyed. Waiting for a message polls every 0.2 ms
// and sleeps in between, where a blocking MPI call would spin a core that a
// computing thread needs. Throws std::runtime_error when vppsim was built
// without MPI or the library cannot give MPI_THREAD_FUNNELED.
std::unique_ptr<SweepTransport> startMpiTransport();

}  // namespace vppsim
