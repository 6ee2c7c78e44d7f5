// The data-parallel update (rl/parallel_for.h): the pool runs every task once, the fused
// surrogate + KL pass equals the separate ones, and the chunked passes give the same bits with
// and without a pool (and from run to run), and equal the serial formulas to rounding.
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>

#include <time.h>
#include <stdexcept>
#include <thread>
#include <vector>

#include <doctest/doctest.h>

#include "alloc_counter.h"
#include "point_mass_env.h"
#include "policy_fixtures.h"
#include "rl/gaussian.h"
#include "rl/parallel_for.h"
#include "rl/ppo.h"
#include "rl/training_batch.h"
#include "rl/trpo.h"
#include "rl/value_loss.h"

namespace sb::rl {
namespace {

ActorCritic Policy(uint64_t seed) { return testing::PointMassPolicy(7, seed, 0.2, -0.3); }

// W segments of `rows` rows each, old policy = ac, ratios != 1 after a parameter change.
TrainingBatch Batch(const ActorCritic& ac, int workers, int rows, Rng* rng) {
  const int n = workers * rows;
  Eigen::MatrixXd obs(ac.obs_dim(), n), actions(ac.act_dim(), n);
  for (int k = 0; k < obs.size(); ++k) obs.data()[k] = rng->Uniform(-2.0, 2.0);
  for (int k = 0; k < actions.size(); ++k) actions.data()[k] = rng->Normal();
  Eigen::VectorXd adv(n), ret(n);
  for (int j = 0; j < n; ++j) {
    adv[j] = rng->Uniform(-1.0, 1.0);
    ret[j] = rng->Uniform(-1.0, 1.0);
  }
  return MakeTrainingBatch(ac, obs, actions, adv, ret, rows, nullptr);
}

// A policy of `seed` and a batch of W segments of `rows` rows drawn with Rng(seed + 1), which
// the test goes on drawing from.
struct PolicyAndBatch {
  ActorCritic ac;
  Rng rng;
  TrainingBatch b;
  PolicyAndBatch(uint64_t seed, int workers, int rows)
      : ac(Policy(seed)), rng(seed + 1), b(Batch(ac, workers, rows, &rng)) {}
};

void Perturb(ActorCritic* ac, Rng* rng) {
  Eigen::VectorXd theta = ac->GetPolicyParams();
  for (int i = 0; i < theta.size(); ++i) theta[i] += 0.05 * rng->Uniform(-1.0, 1.0);
  ac->SetPolicyParams(theta);
}

double RelErr(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

TEST_CASE("worker pool: every task runs once; the lowest failing task's exception is rethrown") {
  WorkerPool pool(3);
  CHECK(pool.num_threads() == 3);
  for (int round = 0; round < 50; ++round) {
    std::vector<std::atomic<int>> hits(round % 7 + 1);
    pool.Run(static_cast<int>(hits.size()), [&](int i) { hits[i].fetch_add(1); });
    for (const auto& h : hits) CHECK(h.load() == 1);
  }
  std::vector<int> out(10, 0);
  ParallelFor(&pool, 10, [&](int i) { out[i] = i * i; });
  for (int i = 0; i < 10; ++i) CHECK(out[i] == i * i);
  ParallelFor(nullptr, 10, [&](int i) { out[i] = -i; });  // serial fallback
  CHECK(out[9] == -9);
  CHECK_THROWS_WITH(pool.Run(6,
                             [](int i) {
                               if (i == 2 || i == 4) throw std::runtime_error(std::to_string(i));
                             }),
                    "2");
  // still usable after a failure
  int sum = 0;
  std::vector<int> part(4, 0);
  pool.Run(4, [&](int i) { part[i] = i + 1; });
  for (int p : part) sum += p;
  CHECK(sum == 10);
}

TEST_CASE("worker pool: jobs handed over while helpers spin, after they block, and slow tasks") {
  WorkerPool pool(2);
  std::atomic<int> total{0};
  // back to back: helpers are still polling when the next job comes
  for (int round = 0; round < 2000; ++round) pool.Run(2, [&](int) { total.fetch_add(1); });
  CHECK(total.load() == 4000);
  // after a pause longer than the polling window: helpers are blocked and must be woken
  for (int round = 0; round < 5; ++round) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    pool.Run(2, [&](int) { total.fetch_add(1); });
  }
  CHECK(total.load() == 4010);
  // the helper's task outlasts the caller's polling: the caller blocks and is woken
  std::vector<int> out(2, 0);
  pool.Run(2, [&](int i) {
    if (i == 1) std::this_thread::sleep_for(std::chrono::milliseconds(3));
    out[i] = i + 1;
  });
  CHECK(out[0] == 1);
  CHECK(out[1] == 2);
}

TEST_CASE("trpo: the fused surrogate + KL pass equals TrpoSurrogate and MeanKl (W = 1 and 3)") {
  for (int workers : {1, 3}) {
    CAPTURE(workers);
    auto [ac, rng, b] = PolicyAndBatch(5, workers, 40);
    Perturb(&ac, &rng);
    Eigen::VectorXd g_sep, g_fused;
    const double surrogate = TrpoSurrogate(ac, b, 0.01, &g_sep);
    const double kl = MeanKl(ac, b);
    TrpoWorkspace ws;
    const SurrogateKl fused = TrpoSurrogateAndKl(ac, b, 0.01, &g_fused, &ws, nullptr);
    CHECK(fused.surrogate == doctest::Approx(surrogate).epsilon(1e-12));
    CHECK(fused.kl == doctest::Approx(kl).epsilon(1e-12));
    CHECK(kl > 1e-4);
    CHECK(RelErr(g_fused, g_sep) < 1e-12);
    // without the gradient: the same surrogate and KL, bit for bit
    const SurrogateKl no_grad = TrpoSurrogateAndKl(ac, b, 0.01, nullptr, &ws, nullptr);
    CHECK(no_grad.surrogate == fused.surrogate);
    CHECK(no_grad.kl == fused.kl);
  }
}

TEST_CASE("trpo: chunked passes and a whole update give the same bits with and without a pool") {
  auto [ac, rng, b] = PolicyAndBatch(7, 2, 300);
  WorkerPool pool(2);

  ActorCritic moved = ac;
  Perturb(&moved, &rng);
  TrpoWorkspace ws1, ws2;
  Eigen::VectorXd g1, g2;
  const SurrogateKl a = TrpoSurrogateAndKl(moved, b, 0.0, &g1, &ws1, nullptr);
  const SurrogateKl p = TrpoSurrogateAndKl(moved, b, 0.0, &g2, &ws2, &pool);
  CHECK(a.surrogate == p.surrogate);
  CHECK(a.kl == p.kl);
  CHECK(g1 == g2);

  // W = 1 too: its policy step and value fit run side by side on the two threads
  for (const int workers : {1, 2}) {
    CAPTURE(workers);
    const TrainingBatch batch = workers == 2 ? b : Batch(ac, 1, 500, &rng);
    TrpoConfig config;
    UpdateStats stats[3];
    ActorCritic after[3] = {ac, ac, ac};
    for (int run = 0; run < 3; ++run) {
      Adam adam(ac.vf().num_params(), config.vf_adam);
      Rng update_rng(9);
      TrpoWorkspace ws;
      stats[run] = TrpoUpdate(config, batch, &after[run], &adam, &update_rng, &ws,
                              run == 0 ? nullptr : &pool);
    }
    CHECK(stats[0].step_accepted);
    CHECK(after[0].GetPolicyParams() != ac.GetPolicyParams());
    CHECK(after[0].vf().params() != ac.vf().params());
    for (int run = 1; run < 3; ++run) {
      CHECK(after[run].GetParams() == after[0].GetParams());
      CHECK(stats[run].kl == stats[0].kl);
      CHECK(stats[run].policy_loss == stats[0].policy_loss);
      CHECK(stats[run].value_loss == stats[0].value_loss);
      CHECK(stats[run].explained_variance == stats[0].explained_variance);
    }
    // the reported KL is the line search's, which a fresh diagnostics pass reproduces
    UpdateStats fresh;
    ComputeDiagnostics(after[0], batch, &fresh);
    CHECK(stats[0].kl == doctest::Approx(fresh.kl).epsilon(1e-12));
    CHECK(stats[0].value_loss == doctest::Approx(fresh.value_loss).epsilon(1e-12));
    CHECK(stats[0].explained_variance == doctest::Approx(fresh.explained_variance).epsilon(1e-12));
    CHECK(stats[0].entropy == fresh.entropy);
  }
}

TEST_CASE("ppo: an update gives the same bits with and without a pool; diagnostics match") {
  // W = 1 too: its policy and value tasks run on the two threads
  for (const int workers : {1, 2, 3}) {
    CAPTURE(workers);
    auto [ac, rng, b] = PolicyAndBatch(11, workers, 200);
    WorkerPool pool(2);
    PpoConfig config;
    config.epochs = 3;
    config.entropy_coef = 0.01;
    UpdateStats stats[2];
    ActorCritic after[2] = {ac, ac};
    for (int run = 0; run < 2; ++run) {
      Adam adam(ac.num_params(), config.adam);
      Rng update_rng(13);
      PpoUpdateWorkspace ws;
      stats[run] = PpoUpdate(config, 1.0, b, &after[run], &adam, &update_rng, &ws,
                             run == 0 ? nullptr : &pool);
      CHECK(adam.t() == 3 * (200 / 64));
    }
    CHECK(after[1].GetParams() == after[0].GetParams());
    CHECK(after[0].GetParams() != ac.GetParams());
    CHECK(after[0].vf().params() != ac.vf().params());
    CHECK(stats[1].policy_loss == stats[0].policy_loss);
    CHECK(stats[1].clipfrac == stats[0].clipfrac);
    CHECK(stats[1].kl == stats[0].kl);
    UpdateStats fresh;
    ComputeDiagnostics(after[0], b, &fresh);
    CHECK(stats[0].kl == doctest::Approx(fresh.kl).epsilon(1e-12));
    CHECK(stats[0].value_loss == doctest::Approx(fresh.value_loss).epsilon(1e-12));
  }
}

TEST_CASE("ppo: the policy and value parts make up the whole loss and gradient, bit for bit") {
  auto [ac, rng, b] = PolicyAndBatch(16, 1, 40);
  Perturb(&ac, &rng);
  PpoWorkspace whole_ws, part_ws;
  Eigen::VectorXd whole;
  const PpoLossTerms terms = PpoLoss(ac, b, 0.2, 0.01, 0.5, &whole_ws, &whole);
  Eigen::VectorXd parts(ac.num_params());
  const PpoLossTerms policy =
      PpoPolicyLoss(ac, b, 0.2, 0.01, &part_ws, parts.head(ac.num_policy_params()));
  const double value =
      PpoValueLoss(ac, b.inputs, b.returns, 0.5, &part_ws, parts.tail(ac.vf().num_params()));
  CHECK(parts == whole);
  CHECK(policy.policy == terms.policy);
  CHECK(policy.clipfrac == terms.clipfrac);
  CHECK(value == terms.value);
  CHECK(PpoPolicyLoss(ac, b, 0.2, 0.01, &part_ws).total == policy.total);
  CHECK(PpoValueLoss(ac, b.inputs, b.returns, &part_ws) == value);
  CHECK(policy.total + 0.5 * value == doctest::Approx(terms.total).epsilon(1e-15));
}

TEST_CASE("training batch: the chunked MakeTrainingBatch equals the whole-batch one") {
  ActorCritic ac = Policy(14);
  Rng rng(15);
  const int n = 3 * 50;
  Eigen::MatrixXd obs(ac.obs_dim(), n), actions(ac.act_dim(), n);
  for (int k = 0; k < obs.size(); ++k) obs.data()[k] = rng.Uniform(-2.0, 2.0);
  for (int k = 0; k < actions.size(); ++k) actions.data()[k] = rng.Normal();
  const Eigen::VectorXd adv = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  const Eigen::VectorXd ret = Eigen::VectorXd::LinSpaced(n, 2.0, 0.0);
  ac.mutable_normalizer().Update(obs);
  const TrainingBatch whole = MakeTrainingBatch(ac, obs, actions, adv, ret);
  WorkerPool pool(2);
  const TrainingBatch serial = MakeTrainingBatch(ac, obs, actions, adv, ret, 50, nullptr);
  const TrainingBatch pooled = MakeTrainingBatch(ac, obs, actions, adv, ret, 50, &pool);
  CHECK(serial.rows_per_worker == 50);
  CHECK(serial.inputs == whole.inputs);
  CHECK(serial.actions == whole.actions);
  CHECK(RelErr(Eigen::Map<const Eigen::VectorXd>(serial.old_mean.data(), serial.old_mean.size()),
               Eigen::Map<const Eigen::VectorXd>(whole.old_mean.data(), whole.old_mean.size())) <
        1e-14);
  CHECK(RelErr(serial.old_logp, whole.old_logp) < 1e-14);
  CHECK(pooled.inputs == serial.inputs);
  CHECK(pooled.old_mean == serial.old_mean);
  CHECK(pooled.old_logp == serial.old_logp);
  // the chunked diagnostics equal the serial ones, and are the same bits with the pool
  UpdateStats s1, s2, s3;
  ComputeDiagnostics(ac, serial, &s1);
  DiagnosticsWorkspace d1, d2;
  ComputeDiagnostics(ac, serial, nullptr, &d1, nullptr, &s2);
  ComputeDiagnostics(ac, serial, nullptr, &d2, &pool, &s3);
  CHECK(s2.value_loss == doctest::Approx(s1.value_loss).epsilon(1e-12));
  CHECK(s2.explained_variance == doctest::Approx(s1.explained_variance).epsilon(1e-12));
  CHECK(std::abs(s2.kl - s1.kl) < 1e-15);
  CHECK(s3.value_loss == s2.value_loss);
  CHECK(s3.kl == s2.kl);
}

TEST_CASE("value loss, PPO loss and the fused TRPO pass allocate nothing once sized") {
  auto [ac, rng, b] = PolicyAndBatch(16, 1, 64);
  Mlp::Workspace vws;
  PpoWorkspace pws;
  TrpoWorkspace tws;
  Eigen::VectorXd vgrad, pgrad;
  double sum = ValueLoss(ac.vf(), b.inputs, b.returns, &vws, &vgrad);
  sum += PpoLoss(ac, b, 0.2, 0.01, 1.0, &pws, &pgrad).total;
  sum += TrpoSurrogateAndKl(ac, b, 0.0, nullptr, &tws, nullptr).surrogate;
  testing::g_malloc_count = 0;
  testing::g_counting = true;
  for (int k = 0; k < 5; ++k) {
    sum += ValueLoss(ac.vf(), b.inputs, b.returns, &vws, &vgrad);
    sum += PpoLoss(ac, b, 0.2, 0.01, 1.0, &pws, &pgrad).total;
    sum += TrpoSurrogateAndKl(ac, b, 0.0, nullptr, &tws, nullptr).surrogate;
  }
  testing::g_counting = false;
  CHECK(std::isfinite(sum));
  CHECK(testing::g_malloc_count.load() == 0);
}

// Walker-sized networks (17 inputs, 6 actions, 2 x 32 tanh) and batches of W x 10000 rows, W = 1
// and 2: wall and process CPU time of a TRPO and a PPO update with and without a pool of 2
// threads (the results are the same bits). Run by hand: test_rl -tc="bench: update*" -ns.
TEST_CASE("bench: update with and without a pool (walker sizes, W = 1, 2)" * doctest::skip()) {
  env::EnvSpec spec;
  spec.task = "bench";
  spec.obs_dim = 17;
  spec.act_dim = 6;
  spec.obs_groups = {{"obs", 0, 17}};
  Rng init(1);
  const ActorCritic ac(spec, {"obs"}, NetworkConfig{}, &init);
  WorkerPool pool(2);
  const auto thread_cpu = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  };
  // wall, process CPU (all threads), and CPU of this (the calling) thread
  const auto time = [&](auto&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const double m0 = thread_cpu();
    f();
    const double main = thread_cpu() - m0;
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return std::array<double, 3>{wall, cpu, main};
  };
  for (int rep = 0; rep < 6; ++rep) {
    const int workers = 1 + rep % 2;
    Rng rng(2);
    const TrainingBatch b = Batch(ac, workers, 10000, &rng);
    for (WorkerPool* p : {static_cast<WorkerPool*>(nullptr), &pool}) {
      ActorCritic trpo_ac = ac, ppo_ac = ac;
      TrpoConfig tc;
      Adam vf_adam(ac.vf().num_params(), tc.vf_adam);
      Rng r1(3), r2(3);
      TrpoWorkspace tws;
      const auto t = time([&] { TrpoUpdate(tc, b, &trpo_ac, &vf_adam, &r1, &tws, p); });
      PpoConfig pc;
      Adam adam(ac.num_params(), pc.adam);
      PpoUpdateWorkspace pws;
      const auto q = time([&] { PpoUpdate(pc, 1.0, b, &ppo_ac, &adam, &r2, &pws, p); });
      MESSAGE("W = " << workers << ", " << (p ? "pool of 2" : "serial   ") << ": TRPO update "
                     << t[0] << " s wall, " << t[1] << " s CPU, " << t[2]
                     << " s CPU on the calling thread; PPO update " << q[0] << " s wall, " << q[1]
                     << " s CPU, " << q[2] << " s on the calling thread");
    }
  }
}

}  // namespace
}  // namespace sb::rl
