// The trainer over ranks without MPI: ranks as threads of this process behind an in-memory
// rl::Collective, so the gather, the checkpoint gather and the rank-agreement helpers are tested
// in every build (the mpirun runs themselves: mpi_train_test.py).
#include <filesystem>
#include <functional>

#include <doctest/doctest.h>

#include "../rl/point_mass_env.h"
#include "dist/build_identity.h"
#include "dist/rank_checks.h"
#include "rl/checkpoint.h"
#include "rl/collective.h"
#include "rl/trainer.h"
#include "same_checkpoint.h"
#include "support/small_run.h"
#include "thread_group.h"

namespace sb::rl {
namespace {

using sb::testing::OnThreadRanks;
using sb::testing::ThreadGroup;
using sb::testing::ThreadRank;

TrainerConfig Config(const std::string& algorithm, int workers) {
  // the tests run 3 iterations, then resume for the 4th
  TrainerConfig c = sb::testing::SmallRun<TrainerConfig>(
      {.seed = 11, .num_workers = workers, .steps_per_worker = 64, .max_iters = 4});
  c.algorithm = algorithm;
  c.update_threads = 1;
  return c;
}

EnvFactory PointMass() {
  return [](int) { return std::make_unique<testing::PointMassEnv>(testing::PointMassConfig{}); };
}

// Runs body on n thread ranks; each rank's AgreedInputError message ("" where none).
std::vector<std::string> AgreedErrorsOnRanks(int n, const std::function<void(ThreadRank&)>& body) {
  std::vector<std::string> seen(n);
  OnThreadRanks(n, [&](ThreadRank& comm) {
    try {
      body(comm);
    } catch (const AgreedInputError& e) {
      seen[comm.rank()] = e.what();
    }
  });
  return seen;
}

std::string Temp(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("sb_dist_test_" + std::to_string(::getpid())) / name;
  std::filesystem::create_directories(p);
  return p.string();
}

}  // namespace

TEST_CASE("2 ranks x 2 workers train the 4-worker run bit for bit, checkpoint included") {
  for (const std::string algorithm : {"trpo", "ppo"}) {
    CAPTURE(algorithm);
    const std::string dir = Temp(algorithm);
    Trainer single(Config(algorithm, 4), PointMass());
    single.Run({.max_iterations = 3});
    single.SaveCheckpoint(dir + "/single.sbck");

    std::vector<Eigen::VectorXd> pi(2), vf(2);
    std::vector<int64_t> steps(2);
    OnThreadRanks(2, [&](ThreadRank& comm) {
      Trainer t(Config(algorithm, 4), PointMass(), &comm);
      t.Run({.max_iterations = 3});
      t.SaveCheckpoint(dir + "/ranks.sbck");  // collective; rank 0 writes
      pi[comm.rank()] = t.policy().pi().params();
      vf[comm.rank()] = t.policy().vf().params();
      steps[comm.rank()] = t.env_steps();
    });
    for (int r = 0; r < 2; ++r) {
      CHECK(pi[r] == single.policy().pi().params());
      CHECK(vf[r] == single.policy().vf().params());
      CHECK(steps[r] == single.env_steps());
    }
    CHECK(sb::testing::CheckSameCheckpoint(dir + "/single.sbck", dir + "/ranks.sbck") > 20);

    // the 2-rank checkpoint resumes on 2 ranks as the single process continues
    single.Run({.max_iterations = 1});
    std::vector<Eigen::VectorXd> resumed(2);
    OnThreadRanks(2, [&](ThreadRank& comm) {
      Trainer t(Config(algorithm, 4), PointMass(), &comm);
      t.LoadCheckpoint(dir + "/ranks.sbck");
      t.Run({.max_iterations = 1});
      resumed[comm.rank()] = t.policy().pi().params();
    });
    CHECK(resumed[0] == single.policy().pi().params());
    CHECK(resumed[1] == single.policy().pi().params());
  }
}

TEST_CASE("a worker count that the ranks do not divide is refused") {
  ThreadGroup group(2);
  ThreadRank comm(&group, 0);
  CHECK_THROWS_WITH_AS(Trainer(Config("trpo", 3), PointMass(), &comm),
                       doctest::Contains("not a multiple of the 2 MPI ranks"), InputError);
}

TEST_CASE("RequireAllRanksOk: one rank's problem stops every rank, naming it") {
  const std::vector<std::string> seen = AgreedErrorsOnRanks(
      2, [](ThreadRank& comm) { RequireAllRanksOk(comm, comm.rank() == 1 ? "no token" : ""); });
  OnThreadRanks(2, [](ThreadRank& comm) {
    CHECK(AnyRank(comm, comm.rank() == 0) == true);
    CHECK(AnyRank(comm, false) == false);
  });
  CHECK(seen[0] == "rank 1: no token");
  CHECK(seen[1] == "rank 1: no token");
  SingleProcess one;
  CHECK_NOTHROW(RequireAllRanksOk(one, ""));
  CHECK_THROWS_WITH_AS(RequireAllRanksOk(one, "bad"), "bad", InputError);
}

TEST_CASE("RequireRanksAgree: a rank on another binary, task version or command is refused") {
  const dist::RankIdentity same = dist::ThisRankIdentity("seed = 1", "walker-patrol", 3);
  CHECK(same.binary == dist::ExecutableDigest());
  CHECK(same.binary != "unknown");
  struct Case {
    const char* what;
    dist::RankIdentity rank1;
    const char* needle;
  };
  dist::RankIdentity binary = same, task = same, config = same;
  binary.binary = "0123456789abcdef";  // forged: as another build's executable would digest
  task.task = "walker-patrol v4";
  config = dist::ThisRankIdentity("seed = 2", "walker-patrol", 3);
  for (const Case& c :
       {Case{"binary", binary,
             "rank 1: its skillbridge binary (digest of the "
             "executable) is 0123456789abcdef, rank 0's is "},
        Case{"task", task,
             "rank 1: its task version is walker-patrol v4, "
             "rank 0's is walker-patrol v3"},
        Case{"config", config, "rank 1: its configuration and flags (the flags)"}}) {
    CAPTURE(c.what);
    const std::vector<std::string> seen = AgreedErrorsOnRanks(2, [&](ThreadRank& comm) {
      dist::RequireRanksAgree(comm, comm.rank() == 1 ? c.rank1 : same, "the flags");
    });
    CHECK(seen[0].find(c.needle) != std::string::npos);
    CHECK(seen[1] == seen[0]);  // every rank stops, with the same message
  }
  // the same identity on every rank passes
  OnThreadRanks(2, [&](ThreadRank& comm) {
    CHECK_NOTHROW(dist::RequireRanksAgree(comm, same, "the flags"));
  });
}

}  // namespace sb::rl
