#include "cli/run_on_ranks.h"

#include <exception>
#include <iostream>
#include <string>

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

void RequireWorkerSplit(const std::string& config_path, int stored_workers, int ranks,
                        int workers_per_rank) {
  const int now = ranks * workers_per_rank;
  if (ranks <= 1 || stored_workers == now) return;
  const std::string total = std::to_string(stored_workers), n = std::to_string(ranks);
  throw InputError(config_path + ": key 'num_workers': the run has " + total +
                   " workers, this command " + n + " ranks x --workers " +
                   std::to_string(workers_per_rank) + " = " + std::to_string(now) +
                   (stored_workers % ranks == 0
                        ? "; resume it with --workers " + std::to_string(stored_workers / ranks) +
                              " on " + n + " ranks"
                        : "; " + total + " workers cannot be split over " + n +
                              " ranks (use a rank count that divides it)"));
}

}  // namespace sb::cli
