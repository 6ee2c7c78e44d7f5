#include "dist/mpi_session.h"

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/error.h"

#ifdef SB_HAVE_MPI
#include <mpi.h>
#endif

namespace sb::dist {

namespace {

const char* LauncherSize() {
  // Open MPI's mpirun, then PMIx and PMI launchers (srun, MPICH's hydra)
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) return v;
  return nullptr;
}

#ifdef SB_HAVE_MPI
void Check(int rc, const char* what) {
  if (rc != MPI_SUCCESS)
    throw LogicError(std::string(what) + " failed (MPI error " + std::to_string(rc) + ")");
}

// Ranks of one communicator. MPI's default errors handler (MPI_ERRORS_ARE_FATAL) stays: a
// failed collective ends the job rather than returning to a rank that would wait alone.
class MpiCollective final : public rl::Collective {
 public:
  MpiCollective() {
    Check(MPI_Comm_dup(MPI_COMM_WORLD, &comm_), "MPI_Comm_dup");
    Check(MPI_Comm_rank(comm_, &rank_), "MPI_Comm_rank");
    Check(MPI_Comm_size(comm_, &size_), "MPI_Comm_size");
  }
  ~MpiCollective() override { MPI_Comm_free(&comm_); }
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  std::vector<std::string> AllGather(const std::string& mine) override {
    SB_CHECK(mine.size() < (1u << 31), "AllGather: " << mine.size() << " bytes is too many");
    const int n = static_cast<int>(mine.size());
    std::vector<int> sizes(size_), displs(size_);
    Check(MPI_Allgather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, comm_), "MPI_Allgather");
    long long total = 0;
    for (int r = 0; r < size_; ++r) {
      displs[r] = static_cast<int>(total);
      total += sizes[r];
    }
    SB_CHECK(total < (1ll << 31), "AllGather: " << total << " bytes in all is too many");
    std::string all(static_cast<size_t>(total), '\0');
    Check(MPI_Allgatherv(mine.data(), n, MPI_BYTE, all.data(), sizes.data(), displs.data(),
                         MPI_BYTE, comm_),
          "MPI_Allgatherv");
    std::vector<std::string> out;
    for (int r = 0; r < size_; ++r) out.push_back(all.substr(displs[r], sizes[r]));
    return out;
  }

 private:
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0;
  int size_ = 1;
};
#endif

}  // namespace

bool BuiltWithMpi() {
#ifdef SB_HAVE_MPI
  return true;
#else
  return false;
#endif
}

bool LaunchedByMpi() { return LauncherSize() != nullptr; }

int LaunchedRanks() {
  const char* v = LauncherSize();
  return v != nullptr ? std::max(1, std::atoi(v)) : 1;
}

MpiSession::MpiSession() {
  if (!LaunchedByMpi()) {
    collective_ = std::make_unique<rl::SingleProcess>();
    return;
  }
#ifdef SB_HAVE_MPI
  // why FUNNELED: only the main thread calls MPI; the worker pools' threads never do
  int provided = 0;
  Check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  initialised_ = true;
  collective_ = std::make_unique<MpiCollective>();
#else
  if (LaunchedRanks() > 1)
    throw InputError("launched by mpirun as one of " + std::to_string(LaunchedRanks()) +
                     " ranks, but this skillbridge was built without MPI (install "
                     "libopenmpi-dev with scripts/setup.sh and rebuild; SKILLBRIDGE_MPI)");
  collective_ = std::make_unique<rl::SingleProcess>();
#endif
}

MpiSession::~MpiSession() {
  collective_.reset();
#ifdef SB_HAVE_MPI
  if (initialised_) MPI_Finalize();
#endif
}

void MpiSession::Abort(int code) {
#ifdef SB_HAVE_MPI
  if (initialised_) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

}  // namespace sb::dist
