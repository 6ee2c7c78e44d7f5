// The per-rank part of an HRL checkpoint when the run spans ranks and trains predictors
// (docs/distributed.md): each rank's replay buffers and predictor streams, which stay with the
// rank as in the reference. Fields of a rank file (rl/checkpoint.h container):
//   kind "hrl-rank-state", task, rank, ranks, counters.iteration
//   rng.predictor.<p>, buf.<p>.* (buffer_fields.h; only with buffers)
// Why the iteration is in the name: a checkpoint names its rank files, which are written before
// it and removed only after the next checkpoint is in place, so a kill at any moment leaves the
// previous checkpoint with every file it names.
#include <cstdio>
#include <filesystem>

#include "common/error.h"
#include "hrl/buffer_fields.h"
#include "hrl/hrl_trainer.h"
#include "rl/checkpoint.h"
#include "rl/checkpoint_fields.h"

namespace sb::hrl {

namespace fs = std::filesystem;

namespace {

constexpr char kRankDir[] = "ranks";

std::string RankPrefix(const std::string& path, int rank) {
  return fs::path(path).stem().string() + ".rank" + std::to_string(rank) + ".";
}

}  // namespace

std::string HrlTrainer::RankStatePath(const std::string& path, int rank, int iteration) {
  char it[16];
  std::snprintf(it, sizeof(it), "%05d", iteration);
  return (fs::path(path).parent_path() / kRankDir / (RankPrefix(path, rank) + it + ".sbck"))
      .string();
}

std::string HrlTrainer::RanksMismatch(int stored, int have) {
  const auto run = [](int n) {
    return n == 1 ? std::string("in one process") : "over " + std::to_string(n) + " MPI ranks";
  };
  return "the run was trained " + run(stored) + ", this command runs " + run(have) +
         ": each rank keeps its own replay buffers, which cannot be dealt out to another rank " +
         "count; resume it " +
         (stored == 1 ? std::string("without mpirun")
                      : "with mpirun -np " + std::to_string(stored)) +
         " (docs/distributed.md)";
}

std::vector<Rng::State> HrlTrainer::AllWorkerRngs() const {
  std::vector<Rng::State> out;
  if (comm().size() == 1) {
    for (const auto& w : workers_) out.push_back(w->rng.GetState());
    return out;
  }
  rl::CheckpointWriter mine;
  for (const auto& w : workers_)
    rl::PutRngState("worker." + std::to_string(w->index), w->rng.GetState(), &mine);
  const std::vector<std::string> all = comm().AllGather(mine.Serialize());
  const int local = local_workers();
  for (int r = 0; r < static_cast<int>(all.size()); ++r) {
    const rl::CheckpointReader in("rank " + std::to_string(r) + "'s worker streams", all[r]);
    for (int w = r * local; w < (r + 1) * local; ++w)
      out.push_back(rl::GetRngState(in, "worker." + std::to_string(w)));
  }
  return out;
}

void HrlTrainer::SaveRankState(const std::string& path, bool with_buffers) const {
  const std::string file = RankStatePath(path, comm().rank(), iteration_);
  fs::create_directories(fs::path(file).parent_path());
  rl::CheckpointWriter out;
  out.PutString("kind", "hrl-rank-state");
  out.PutString("task", spec_.task);
  out.PutInt("rank", comm().rank());
  out.PutInt("ranks", ranks());
  out.PutInt("counters.iteration", iteration_);
  for (size_t p = 0; p < predictor_rngs_.size(); ++p)
    rl::PutRngState("rng.predictor." + std::to_string(p), predictor_rngs_[p].GetState(), &out);
  if (config_.buffers_in_checkpoint && with_buffers)
    for (size_t p = 0; p < buffers_.size(); ++p)
      PutBufferFields(static_cast<int>(p), buffers_[p], &out);
  out.WriteAtomic(file);
}

void HrlTrainer::LoadRankState(const std::string& path, int iteration,
                               std::vector<Rng::State>* rngs,
                               std::vector<ProximityBuffers>* buffers) const {
  if (!fs::exists(path))
    throw InputError(path + ": missing: rank " + std::to_string(comm().rank()) +
                     "'s replay buffers and streams for the checkpoint (is the run directory "
                     "shared by every rank?)");
  const rl::CheckpointReader in = rl::CheckpointReader::Open(path);
  in.ExpectString("kind", "hrl-rank-state");
  in.ExpectString("task", spec_.task);
  const auto expect = [&](const char* field, int64_t want) {
    if (in.GetInt(field) != want)
      in.Fail(field, "value '" + std::to_string(in.GetInt(field)) + "': expected '" +
                         std::to_string(want) + "' (the checkpoint's)");
  };
  expect("rank", comm().rank());
  expect("ranks", ranks());
  expect("counters.iteration", iteration);
  rngs->clear();
  for (size_t p = 0; p < predictor_rngs_.size(); ++p)
    rngs->push_back(rl::GetRngState(in, "rng.predictor." + std::to_string(p)));
  for (size_t p = 0; p < buffers->size(); ++p)
    if (HasBufferFields(in, static_cast<int>(p)))
      GetBufferFields(in, static_cast<int>(p), config_.buffer_capacity, &(*buffers)[p]);
}

void HrlTrainer::RemoveOlderRankStates(const std::string& path) const {
  const fs::path current = RankStatePath(path, comm().rank(), iteration_);
  const std::string prefix = RankPrefix(path, comm().rank());
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(current.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    // RankPrefix + 5 digits + .sbck: not a temporary file of a write in progress elsewhere
    if (name.rfind(prefix, 0) == 0 && name.size() == prefix.size() + 10 &&
        name.compare(name.size() - 5, 5, ".sbck") == 0 && e.path() != current)
      fs::remove(e.path(), ec);
  }
}

}  // namespace sb::hrl
