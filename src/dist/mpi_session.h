#pragma once
// The MPI layer (docs/distributed.md): one MpiSession per process, RAII over MPI_Init and
// MPI_Finalize, and the rl::Collective of its ranks on a duplicate of MPI_COMM_WORLD. MPI is
// initialised only when mpirun (or another PMI/PMIx launcher) started the process; a plain run
// makes no MPI call at all, so it needs no daemon and behaves as a build without MPI.
#include <memory>

#include "rl/collective.h"

namespace sb::dist {

// Whether this binary was built with MPI (CMake option SKILLBRIDGE_MPI).
bool BuiltWithMpi();
// Whether a launcher started this process as one of a job's ranks (its environment variables).
bool LaunchedByMpi();
// The job's rank count as the launcher's environment gives it, before MPI_Init; 1 without one.
int LaunchedRanks();

class MpiSession {
 public:
  // Initialises MPI when LaunchedByMpi(); throws InputError when launched by mpirun but built
  // without MPI (each rank would otherwise train alone).
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  rl::Collective& collective() { return *collective_; }
  int rank() const { return collective_->rank(); }
  int size() const { return collective_->size(); }
  // Ends every rank of the job (MPI_Abort): for an error this rank alone has met, which would
  // leave the others waiting in a collective. Without MPI: std::exit(code).
  [[noreturn]] void Abort(int code);

 private:
  bool initialised_ = false;
  std::unique_ptr<rl::Collective> collective_;
};

}  // namespace sb::dist
