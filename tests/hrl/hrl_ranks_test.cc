// HrlTrainer over ranks without MPI: ranks as threads behind an in-memory rl::Collective
// (tests/dist/thread_group.h). What must hold (docs/distributed.md): without predictors a run
// over N ranks x W threads is the N x W-worker run bit for bit; with them every rank keeps its
// own buffers, the ranks stay identical and the run is reproducible by (seed, N, W); a checkpoint
// with per-rank buffers resumes bit for bit on its own rank count and is refused on another.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "../dist/same_checkpoint.h"
#include "../dist/thread_group.h"
#include "hrl/hrl_trainer.h"
#include "support/small_run.h"
#include "two_skill_env.h"

namespace sb::hrl {
namespace {

namespace fs = std::filesystem;
using sb::testing::ThreadGroup;
using sb::testing::ThreadRank;

HrlConfig Config(const std::string& method) {
  HrlConfig c = sb::testing::SmallRun<HrlConfig>(
      {.seed = 9, .num_workers = 2, .steps_per_worker = 200, .max_iters = 10});
  c.method = method;
  c.ppo.learning_rate = 1e-3;
  c.ppo.max_steps = 40;
  c.proximity.steps = 20;
  c.proximity.learning_rate = 1e-3;
  c.buffer_capacity = 5000;
  return c;
}

std::vector<Eigen::MatrixXd> InitSets() {
  return {Eigen::MatrixXd(4, 0), testing::PassInitiationSet(300, 77)};
}

CompositeFactory Factory() {
  return [](int) { return testing::MakeTwoSkillParts(); };
}

std::string Temp(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("sb_hrl_ranks_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

// Runs body(trainer, rank) on n thread ranks, each with its own HrlTrainer of config.
void OnRanks(int n, const HrlConfig& config, const std::function<void(HrlTrainer&, int)>& body) {
  sb::testing::OnThreadRanks(n, [&](ThreadRank& comm) {
    HrlTrainer t(config, Factory(), InitSets(), &comm);
    body(t, comm.rank());
  });
}

TEST_CASE("tp-task: 2 ranks x 1 worker train the 2-worker run bit for bit, checkpoint included") {
  const std::string dir = Temp("tp-task");
  const HrlConfig cfg = Config("tp-task");
  HrlTrainer single(cfg, Factory(), InitSets());
  std::vector<HrlIterationStats> want;
  for (int i = 0; i < 3; ++i) want.push_back(single.RunIteration());
  single.SaveCheckpoint(dir + "/single.sbck");

  std::vector<std::vector<Eigen::VectorXd>> params(2);
  std::vector<std::vector<HrlIterationStats>> got(2);
  OnRanks(2, cfg, [&](HrlTrainer& t, int r) {
    for (int i = 0; i < 3; ++i) got[r].push_back(t.RunIteration());
    t.SaveCheckpoint(dir + "/ranks.sbck");  // collective; rank 0 writes
    for (const TransitionPolicy& tp : t.transitions()) params[r].push_back(tp.GetParams());
  });
  for (int r = 0; r < 2; ++r) {
    CAPTURE(r);
    for (int p = 0; p < 2; ++p) CHECK(params[r][p] == single.transitions()[p].GetParams());
    for (int i = 0; i < 3; ++i) {
      CHECK(got[r][i].env_steps == want[i].env_steps);
      CHECK(got[r][i].mean_successes == want[i].mean_successes);
      CHECK(got[r][i].primitives[1].update.policy_loss == want[i].primitives[1].update.policy_loss);
    }
  }
  CHECK(sb::testing::CheckSameCheckpoint(dir + "/single.sbck", dir + "/ranks.sbck") > 20);
  CHECK(HrlTrainer::ReadCheckpointRanks(dir + "/ranks.sbck") == 1);  // no per-rank state

  // without per-rank state the checkpoint is the single process's: 2 ranks resume it
  single.RunIteration();
  std::vector<Eigen::VectorXd> resumed(2);
  OnRanks(2, cfg, [&](HrlTrainer& t, int r) {
    t.LoadCheckpoint(dir + "/single.sbck");
    t.RunIteration();
    resumed[r] = t.transitions()[1].GetParams();
  });
  CHECK(resumed[0] == single.transitions()[1].GetParams());
  CHECK(resumed[1] == single.transitions()[1].GetParams());
}

TEST_CASE(
    "tp-dense over 2 ranks: per-rank buffers, identical ranks, reproducible by (seed, N, W)") {
  const HrlConfig cfg = Config("tp-dense");
  HrlTrainer single(cfg, Factory(), InitSets());
  const HrlIterationStats s1 = single.RunIteration();

  struct Seen {
    std::vector<Eigen::VectorXd> tp1, tp, pp, norm;
    Eigen::VectorXd pp1, norm1;  // predictor 1 after the first iteration
    int64_t failures = 0;
    HrlIterationStats first;
  };
  const auto train = [&](std::vector<Seen>* seen) {
    OnRanks(2, cfg, [&](HrlTrainer& t, int r) {
      Seen& s = (*seen)[r];
      s.first = t.RunIteration();
      s.tp1 = {t.transitions()[0].GetParams(), t.transitions()[1].GetParams()};
      s.failures = t.buffers()[1].failure().size();
      s.pp1 = t.predictors()[1].net().params();
      s.norm1 = t.predictors()[1].normalizer().sum();
      for (int i = 0; i < 2; ++i) t.RunIteration();
      for (int p = 0; p < 2; ++p) {
        s.tp.push_back(t.transitions()[p].GetParams());
        s.pp.push_back(t.predictors()[p].net().params());
        s.norm.push_back(t.predictors()[p].normalizer().sum());
      }
    });
  };
  std::vector<Seen> a(2), b(2);
  train(&a);
  train(&b);
  // the first iteration's PPO batch is the single process's (the predictors it collected with
  // are the shared initial ones), and the buffers are split: each rank holds its worker's states
  for (int r = 0; r < 2; ++r) {
    CHECK(a[r].tp1[1] == single.transitions()[1].GetParams());
    CHECK(a[r].norm1 == single.predictors()[1].normalizer().sum());
    CHECK(a[r].first.primitives[1].failure_buffer == s1.primitives[1].failure_buffer);
  }
  CHECK(a[0].failures + a[1].failures == single.buffers()[1].failure().size());
  CHECK(a[0].failures > 0);
  CHECK(a[1].failures > 0);
  // the ranks stay identical, and a second run gives the same bits; each update is computed by
  // one rank (task t on rank t mod 2: predictor 0 and the PPO on rank 0, predictor 1 on rank 1),
  // so these also check that the others receive its result whole, statistics included
  for (int p = 0; p < 2; ++p) {
    CAPTURE(p);
    // NaN where a predictor had nothing to train on (primitive 0: an empty initiation set)
    const auto same = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
    CHECK(same(a[0].first.primitives[p].predictor_loss, a[1].first.primitives[p].predictor_loss));
    CHECK(same(a[0].first.primitives[p].mean_p_success, a[1].first.primitives[p].mean_p_success));
    CHECK(a[0].first.primitives[p].update.policy_loss ==
          a[1].first.primitives[p].update.policy_loss);
    CHECK(a[0].first.primitives[p].update.adam_steps == a[1].first.primitives[p].update.adam_steps);
    CHECK(a[0].tp[p] == a[1].tp[p]);
    CHECK(a[0].pp[p] == a[1].pp[p]);
    CHECK(a[0].norm[p] == a[1].norm[p]);
    CHECK(a[0].tp[p] == b[0].tp[p]);
    CHECK(a[0].pp[p] == b[0].pp[p]);
  }
  // but the predictors learnt from per-rank batches: not the single process's bits
  CHECK(a[0].pp1 != single.predictors()[1].net().params());
  CHECK(std::isfinite(a[1].first.primitives[1].predictor_loss));  // predictor 1 did train
}

TEST_CASE("tp-dense over 2 ranks: per-rank checkpoint files resume bit for bit on 2 ranks only") {
  const std::string dir = Temp("tp-dense-run");
  HrlConfig cfg = Config("tp-dense");
  cfg.save_every = 1;
  // uninterrupted: 3 iterations
  std::vector<Eigen::VectorXd> want(2);
  OnRanks(2, cfg, [&](HrlTrainer& t, int r) {
    t.Run({.max_iterations = 3});
    want[r] = t.predictors()[1].net().params();
  });
  // 2 iterations into a run directory, then resumed for the third
  OnRanks(2, cfg, [&](HrlTrainer& t, int) { t.Run({.out_dir = dir, .max_iterations = 2}); });
  const std::string latest = dir + "/latest.sbck";
  CHECK(HrlTrainer::ReadCheckpointRanks(latest) == 2);
  for (int r = 0; r < 2; ++r) {
    CHECK(fs::exists(HrlTrainer::RankStatePath(latest, r, 2)));
    CHECK_FALSE(fs::exists(HrlTrainer::RankStatePath(latest, r, 1)));  // replaced
    CHECK(fs::exists(HrlTrainer::RankStatePath(dir + "/checkpoint_00001.sbck", r, 1)));
  }
  std::vector<Eigen::VectorXd> got(2);
  std::vector<int64_t> failures(2);
  OnRanks(2, cfg, [&](HrlTrainer& t, int r) {
    t.LoadCheckpoint(latest);
    failures[r] = t.buffers()[1].failure().size();
    t.Run({.max_iterations = 1});
    got[r] = t.predictors()[1].net().params();
  });
  CHECK(failures[0] > 0);
  CHECK(failures[0] != failures[1]);  // each rank restored its own buffers
  CHECK(got[0] == want[0]);
  CHECK(got[1] == want[1]);

  // another rank count is refused, naming the field and the way out
  HrlTrainer one(cfg, Factory(), InitSets());
  CHECK_THROWS_WITH_AS(one.LoadCheckpoint(latest),
                       doctest::Contains("trained over 2 MPI ranks, this command runs in one "
                                         "process"),
                       InputError);
  // and a 1-process checkpoint on 2 ranks
  one.RunIteration();
  one.SaveCheckpoint(dir + "/one.sbck");
  OnRanks(2, cfg, [&](HrlTrainer& t, int) {
    CHECK_THROWS_WITH_AS(t.LoadCheckpoint(dir + "/one.sbck"),
                         doctest::Contains("resume it without mpirun"), InputError);
  });
  // a rank file that another iteration's checkpoint left is refused, not mixed in
  fs::copy_file(HrlTrainer::RankStatePath(dir + "/checkpoint_00001.sbck", 1, 1),
                HrlTrainer::RankStatePath(latest, 1, 2), fs::copy_options::overwrite_existing);
  std::vector<std::string> errors(2);
  OnRanks(2, cfg, [&](HrlTrainer& t, int r) {
    try {
      t.LoadCheckpoint(latest);
    } catch (const InputError& e) {
      errors[r] = e.what();
    }
  });
  CHECK(errors[0].empty());
  CHECK(errors[1].find("field 'counters.iteration'") != std::string::npos);
  fs::remove_all(fs::path(dir).parent_path());
}

TEST_CASE("a worker count that the ranks do not divide is refused") {
  ThreadGroup group(2);
  ThreadRank comm(&group, 0);
  HrlConfig cfg = Config("tp-dense");
  cfg.num_workers = 3;
  CHECK_THROWS_WITH_AS(HrlTrainer(cfg, Factory(), InitSets(), &comm),
                       doctest::Contains("not a multiple of the 2 MPI ranks"), InputError);
}

}  // namespace
}  // namespace sb::hrl
