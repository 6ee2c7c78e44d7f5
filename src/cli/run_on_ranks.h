#pragma once
// How a training command runs under mpirun (docs/distributed.md): one MPI session for the
// command, and the rules for ending every rank on an error without a hang.
#include <functional>
#include <string>

#include "common/error.h"
#include "rl/collective.h"

namespace sb::cli {

// Runs body on this process's collective: one process without mpirun, else this rank of the
// job. An error every rank agreed on (rl::AgreedInputError) is printed by rank 0, and every rank
// then throws SilentFailure after a barrier; an error on one rank alone aborts the whole job.
void RunOnRanks(const std::function<void(rl::Collective&)>& body);

// A resume over `ranks` ranks of `workers_per_rank` each must give the run's stored worker
// count: a checkpoint of S workers is the single-process one, so any ranks x --workers = S
// resumes it bit for bit. InputError naming config_path's num_workers otherwise (ranks > 1).
void RequireWorkerSplit(const std::string& config_path, int stored_workers, int ranks,
                        int workers_per_rank);

// Runs fn; over ranks an InputError on any rank stops all of them together (AgreedInputError).
template <typename Fn>
void Agreed(rl::Collective& comm, Fn&& fn) {
  if (comm.size() == 1) return fn();
  std::string problem;
  try {
    fn();
  } catch (const rl::AgreedInputError&) {
    throw;  // fn has already agreed with the other ranks (a collective inside it)
  } catch (const InputError& e) {
    problem = e.what();
  }
  rl::RequireAllRanksOk(comm, problem);
}

}  // namespace sb::cli
