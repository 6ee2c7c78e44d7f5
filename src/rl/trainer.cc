#include "rl/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <thread>

#include "common/error.h"
#include "rl/gae.h"
#include "rl/ppo.h"
#include "rl/run_dir.h"
#include "rl/training_batch.h"
#include "rl/trpo.h"

namespace sb::rl {

namespace {

std::vector<std::string> InputGroups(const TrainerConfig& c, const env::EnvSpec& spec) {
  if (!c.input_groups.empty()) return SplitList(c.input_groups);
  return DefaultInputGroups(spec, SplitList(c.exclude_groups));
}

// why a pool at W = 1 too: both updates split into a policy part and a value part that can run
// side by side (PPO per minibatch, TRPO the whole step against the whole value fit)
int UpdateThreads(const TrainerConfig& c) {
  if (c.update_threads > 0) return c.update_threads;
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  return std::max(c.num_workers, std::min(2, cores));
}

}  // namespace

Trainer::Trainer(const TrainerConfig& config, const EnvFactory& factory)
    : config_(config), update_rng_(MixSeed(config.seed, kUpdateStream)) {
  config_.Validate();
  workers_ = MakeWorkers(factory, config_.num_workers, config_.seed);
  spec_ = workers_[0]->env().spec();
  for (const auto& w : workers_) {
    const env::EnvSpec& s = w->env().spec();
    SB_CHECK(s.task == spec_.task && s.obs_dim == spec_.obs_dim && s.act_dim == spec_.act_dim,
             "worker " << w->index() << " made a different env: " << s.task);
  }
  Rng init_rng(MixSeed(config_.seed, kInitStream));
  ac_ = ActorCritic(spec_, InputGroups(config_, spec_), config_.network, &init_rng);
  if (config_.algorithm == "ppo")
    adam_ = Adam(ac_.num_params(), config_.ppo.adam);
  else
    adam_ = Adam(ac_.vf().num_params(), config_.trpo.vf_adam);
  if (const int threads = UpdateThreads(config_); threads > 1)
    update_.pool = std::make_unique<WorkerPool>(threads);
}

double Trainer::LrMult() const {
  if (!config_.lr_decay || config_.max_iters <= 0) return 1.0;
  return std::max(1.0 - static_cast<double>(iteration_) / config_.max_iters, 0.0);
}

IterationStats Trainer::RunIteration() {
  const auto t0 = std::chrono::steady_clock::now();
  const bool ppo = config_.algorithm == "ppo";
  IterationStats stats;
  stats.lrmult = LrMult();

  // collect, one segment per worker, in worker order
  std::vector<Segment> segments;
  CollectParallel(ac_, config_.steps_per_worker, workers_, &segments, update_.pool.get());
  stats.collect_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // GAE per worker, then concatenate in worker order (one pool task per worker)
  const int T = config_.steps_per_worker;
  const int W = static_cast<int>(workers_.size());
  const int N = T * W;
  WorkerPool* pool = update_.pool.get();
  Eigen::MatrixXd obs(spec_.obs_dim, N), actions(spec_.act_dim, N);
  Eigen::VectorXd advantages(N), returns(N);
  const double lambda = ppo ? config_.ppo.gae_lambda : config_.trpo.gae_lambda;
  ParallelFor(pool, W, [&](int w) {
    const Segment& s = segments[w];
    const GaeOutput g = ComputeGae(s.gae, config_.gamma, lambda, config_.bootstrap_truncation);
    const int at = w * T;
    obs.middleCols(at, T) = s.obs;
    actions.middleCols(at, T) = s.actions;
    // advantages are normalised per worker, as each reference worker does locally
    Eigen::VectorXd adv = g.advantages;
    NormalizeAdvantages(ppo ? config_.ppo.adv_min_std : 0.0, &adv);
    advantages.segment(at, T) = adv;
    returns.segment(at, T) = g.returns;
  });
  double return_sum = 0.0, length_sum = 0.0, success_sum = 0.0;
  int successful = 0;
  for (const Segment& s : segments) {
    for (const EpisodeRecord& e : s.episodes) {
      ++stats.episodes;
      return_sum += e.episode_return;
      length_sum += e.length;
      success_sum += e.successes;
      if (e.successes > 0) ++successful;
    }
    stats.physics_diverged += s.physics_diverged;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double episodes = stats.episodes;
  stats.mean_return = stats.episodes ? return_sum / episodes : nan;
  stats.mean_length = stats.episodes ? length_sum / episodes : nan;
  stats.success_rate = stats.episodes ? successful / episodes : nan;
  stats.mean_successes = stats.episodes ? success_sum / episodes : nan;

  // normalisers, the old policy, the update
  ac_.mutable_normalizer().Update(obs);
  const TrainingBatch batch =
      MakeTrainingBatch(ac_, obs, actions, advantages, returns, T, pool, &update_.batch);
  if (ppo)
    stats.update =
        PpoUpdate(config_.ppo, stats.lrmult, batch, &ac_, &adam_, &update_rng_, &update_.ppo, pool);
  else
    stats.update = TrpoUpdate(config_.trpo, batch, &ac_, &adam_, &update_rng_, &update_.trpo, pool);

  ++iteration_;
  env_steps_ += N;
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  wall_s_ += dt;
  stats.iteration_s = dt;
  stats.iteration = iteration_;
  stats.env_steps = env_steps_;
  stats.wall_s = wall_s_;
  stats.steps_per_s = dt > 0.0 ? N / dt : 0.0;
  return stats;
}

int Trainer::Run(const RunOptions& options) {
  std::ofstream csv;
  if (!options.out_dir.empty()) csv = OpenProgressCsv(options.out_dir, CsvHeader());
  const auto save = [&]() {
    if (options.out_dir.empty()) return;
    SaveCheckpoint(NumberedCheckpointPath(options.out_dir, iteration_));
    SaveCheckpoint(options.out_dir + "/latest.sbck");
  };
  int ran = 0;
  while (iteration_ < config_.max_iters &&
         (options.max_iterations < 0 || ran < options.max_iterations) &&
         !(options.stop != nullptr && options.stop->load())) {
    const IterationStats stats = RunIteration();
    ++ran;
    if (csv.is_open()) csv << CsvLine(stats) << "\n" << std::flush;
    if (options.on_iteration) options.on_iteration(stats);
    if (config_.save_every > 0 && iteration_ % config_.save_every == 0) save();
  }
  if (ran > 0 && !(config_.save_every > 0 && iteration_ % config_.save_every == 0)) save();
  return ran;
}

}  // namespace sb::rl
