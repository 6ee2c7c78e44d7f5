#pragma once
// What a trainer needs from the processes it runs in (docs/distributed.md): its rank, their
// number, and an all-gather of bytes in rank order. The learning core sees only this interface,
// so src/rl never includes mpi.h; src/dist implements it on MPI. SingleProcess is the plain run:
// rank 0 of 1, and the gather is the identity.
#include <string>
#include <vector>

#include "common/error.h"

namespace sb::rl {

class Collective {
 public:
  virtual ~Collective() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Every rank's `mine`, indexed by rank, on every rank. Blocks until all ranks have called it;
  // each call must be matched by one call on every rank, in the same order.
  virtual std::vector<std::string> AllGather(const std::string& mine) = 0;
};

class SingleProcess final : public Collective {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  std::vector<std::string> AllGather(const std::string& mine) override { return {mine}; }
};

// This rank's share of a run's `num_workers` workers: the first one's global index and how many.
struct RankWorkers {
  int first = 0, count = 0;
};
// The split of num_workers over the ranks of `c`, num_workers / size each in rank order; an
// InputError unless num_workers is a multiple of the rank count.
RankWorkers WorkersOfRank(const Collective& c, int num_workers);

// True on every rank when `mine` is true on any rank (e.g. a stop flag: all ranks then stop
// after the same iteration).
bool AnyRank(Collective& c, bool mine);

// An InputError that every rank raised together (RequireAllRanksOk): each rank knows, so rank 0
// alone needs to print it and no rank needs to abort the others.
class AgreedInputError : public InputError {
 public:
  using InputError::InputError;
};

// Every rank reports a problem or "" (no problem). When any rank has one, every rank throws
// AgreedInputError with the first one in rank order (prefixed by its rank unless every rank
// found the same), so all ranks stop together before any work. One process: throws InputError.
void RequireAllRanksOk(Collective& c, const std::string& problem);

}  // namespace sb::rl
