// The trainer over ranks without MPI: ranks as threads of this process behind an in-memory
// rl::Collective, so the gather, the checkpoint gather and the rank-agreement helpers are tested
// in every build (the mpirun runs themselves: mpi_train_test.py).
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>

#include <doctest/doctest.h>

#include "../rl/point_mass_env.h"
#include "rl/checkpoint.h"
#include "rl/collective.h"
#include "rl/trainer.h"

namespace sb::rl {
namespace {

// An all-gather among n threads.
class ThreadGroup {
 public:
  explicit ThreadGroup(int n) : slots_(n) {}
  int size() const { return static_cast<int>(slots_.size()); }
  std::vector<std::string> AllGather(int rank, const std::string& mine) {
    std::unique_lock<std::mutex> lock(mutex_);
    const uint64_t round = round_;
    slots_[rank] = mine;
    if (++arrived_ == size()) {
      result_ = slots_;
      arrived_ = 0;
      ++round_;
      done_.notify_all();
      return result_;
    }
    done_.wait(lock, [&] { return round_ != round; });
    return result_;  // not overwritten before every thread has arrived again
  }

 private:
  std::mutex mutex_;
  std::condition_variable done_;
  std::vector<std::string> slots_, result_;
  int arrived_ = 0;
  uint64_t round_ = 0;
};

class ThreadRank final : public Collective {
 public:
  ThreadRank(ThreadGroup* group, int rank) : group_(group), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return group_->size(); }
  std::vector<std::string> AllGather(const std::string& mine) override {
    return group_->AllGather(rank_, mine);
  }

 private:
  ThreadGroup* group_;
  int rank_;
};

TrainerConfig Config(const std::string& algorithm, int workers) {
  TrainerConfig c;
  c.algorithm = algorithm;
  c.seed = 11;
  c.num_workers = workers;
  c.steps_per_worker = 64;
  c.max_iters = 4;  // the tests run 3, then resume for the 4th
  c.save_every = 0;
  c.update_threads = 1;
  return c;
}

EnvFactory PointMass() {
  return [](int) { return std::make_unique<testing::PointMassEnv>(testing::PointMassConfig{}); };
}

std::string Temp(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("sb_dist_test_" + std::to_string(::getpid())) / name;
  std::filesystem::create_directories(p);
  return p.string();
}

// Every record of two checkpoints but the wall clock, value for value.
void CheckSameCheckpoint(const std::string& a, const std::string& b) {
  const CheckpointReader ra = CheckpointReader::Open(a), rb = CheckpointReader::Open(b);
  REQUIRE(ra.FieldNames() == rb.FieldNames());
  std::istringstream lines(ra.Describe());
  std::string line;
  std::getline(lines, line);  // the header names the file
  int compared = 0;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string name, type;
    words >> name >> type;
    CAPTURE(name);
    if (name == "counters.wall_s") continue;
    if (type.rfind("float64", 0) == 0)
      CHECK(ra.GetDoubles(name) == rb.GetDoubles(name));
    else if (type.rfind("int64", 0) == 0)
      CHECK(ra.GetInts(name) == rb.GetInts(name));
    else if (type.rfind("uint64", 0) == 0)
      CHECK(ra.GetU64s(name) == rb.GetU64s(name));
    else
      CHECK(ra.GetStrings(name) == rb.GetStrings(name));
    ++compared;
  }
  CHECK(compared > 20);
}

}  // namespace

TEST_CASE("2 ranks x 2 workers train the 4-worker run bit for bit, checkpoint included") {
  for (const std::string algorithm : {"trpo", "ppo"}) {
    CAPTURE(algorithm);
    const std::string dir = Temp(algorithm);
    Trainer single(Config(algorithm, 4), PointMass());
    single.Run({.max_iterations = 3});
    single.SaveCheckpoint(dir + "/single.sbck");

    ThreadGroup group(2);
    std::vector<Eigen::VectorXd> pi(2), vf(2);
    std::vector<int64_t> steps(2);
    std::vector<std::thread> ranks;
    for (int r = 0; r < 2; ++r)
      ranks.emplace_back([&, r] {
        ThreadRank comm(&group, r);
        Trainer t(Config(algorithm, 4), PointMass(), &comm);
        t.Run({.max_iterations = 3});
        t.SaveCheckpoint(dir + "/ranks.sbck");  // collective; rank 0 writes
        pi[r] = t.policy().pi().params();
        vf[r] = t.policy().vf().params();
        steps[r] = t.env_steps();
      });
    for (auto& t : ranks) t.join();
    for (int r = 0; r < 2; ++r) {
      CHECK(pi[r] == single.policy().pi().params());
      CHECK(vf[r] == single.policy().vf().params());
      CHECK(steps[r] == single.env_steps());
    }
    CheckSameCheckpoint(dir + "/single.sbck", dir + "/ranks.sbck");

    // the 2-rank checkpoint resumes on 2 ranks as the single process continues
    single.Run({.max_iterations = 1});
    ThreadGroup again(2);
    std::vector<Eigen::VectorXd> resumed(2);
    ranks.clear();
    for (int r = 0; r < 2; ++r)
      ranks.emplace_back([&, r] {
        ThreadRank comm(&again, r);
        Trainer t(Config(algorithm, 4), PointMass(), &comm);
        t.LoadCheckpoint(dir + "/ranks.sbck");
        t.Run({.max_iterations = 1});
        resumed[r] = t.policy().pi().params();
      });
    for (auto& t : ranks) t.join();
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
  ThreadGroup group(2);
  std::vector<std::string> seen(2);
  std::vector<std::thread> ranks;
  for (int r = 0; r < 2; ++r)
    ranks.emplace_back([&, r] {
      ThreadRank comm(&group, r);
      try {
        RequireAllRanksOk(comm, r == 1 ? "no token" : "");
      } catch (const AgreedInputError& e) {
        seen[r] = e.what();
      }
      CHECK(AnyRank(comm, r == 0) == true);
      CHECK(AnyRank(comm, false) == false);
    });
  for (auto& t : ranks) t.join();
  CHECK(seen[0] == "rank 1: no token");
  CHECK(seen[1] == "rank 1: no token");
  SingleProcess one;
  CHECK_NOTHROW(RequireAllRanksOk(one, ""));
  CHECK_THROWS_WITH_AS(RequireAllRanksOk(one, "bad"), "bad", InputError);
}

}  // namespace sb::rl
