#include "rl/collective.h"

namespace sb::rl {

RankWorkers WorkersOfRank(const Collective& c, int num_workers) {
  const int ranks = c.size();
  if (num_workers % ranks != 0)
    throw InputError("num_workers: value '" + std::to_string(num_workers) +
                     "': not a multiple of the " + std::to_string(ranks) +
                     " MPI ranks (each rank hosts num_workers / ranks workers)");
  const int local = num_workers / ranks;
  return {c.rank() * local, local};
}

bool AnyRank(Collective& c, bool mine) {
  if (c.size() == 1) return mine;
  for (const std::string& b : c.AllGather(mine ? "1" : "0"))
    if (b == "1") return true;
  return false;
}

void RequireAllRanksOk(Collective& c, const std::string& problem) {
  if (c.size() == 1) {
    if (!problem.empty()) throw InputError(problem);
    return;
  }
  const std::vector<std::string> all = c.AllGather(problem);
  bool same = true;
  for (const std::string& p : all) same = same && p == all[0];
  for (size_t r = 0; r < all.size(); ++r)
    if (!all[r].empty())
      throw AgreedInputError(same ? all[r] : "rank " + std::to_string(r) + ": " + all[r]);
}

}  // namespace sb::rl
