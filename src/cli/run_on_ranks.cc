#include "cli/run_on_ranks.h"

#include <exception>
#include <iostream>

#include "cli/train_skill.h"
#include "dist/mpi_session.h"

namespace sb::cli {

void RunOnRanks(const std::function<void(rl::Collective&)>& body) {
  dist::MpiSession mpi;
  if (mpi.size() == 1) return body(mpi.collective());
  try {
    body(mpi.collective());
  } catch (const rl::AgreedInputError& e) {
    // every rank stops with this error: rank 0 reports it, and only then (a barrier) may any
    // rank exit non-zero, since mpirun ends the job at the first such exit
    if (mpi.rank() == 0) std::cerr << "skillbridge: error: " << e.what() << "\n" << std::flush;
    mpi.collective().AllGather("");
    throw SilentFailure();
  } catch (const std::exception& e) {
    // this rank alone: the others may be waiting for it in a collective
    std::cerr << "skillbridge: error on MPI rank " << mpi.rank() << " of " << mpi.size() << ": "
              << e.what() << " (ending every rank)\n"
              << std::flush;
    mpi.Abort(1);
  }
}

}  // namespace sb::cli
