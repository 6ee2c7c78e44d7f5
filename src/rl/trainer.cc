#include "rl/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <thread>

#include "common/error.h"
#include "rl/checkpoint.h"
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
// Over ranks every rank runs the whole update, so each keeps to its own workers' threads (the
// cores it was given); the thread count never changes a bit (learning_core.md, point 9).
int UpdateThreads(const TrainerConfig& c, int ranks) {
  if (c.update_threads > 0) return c.update_threads;
  if (ranks > 1) return c.num_workers / ranks;
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  return std::max(c.num_workers, std::min(2, cores));
}

// One rank's share of an iteration's batch, as bytes (checkpoint.h's container).
std::string PackShare(const Eigen::MatrixXd& obs, const Eigen::MatrixXd& actions,
                      const Eigen::VectorXd& advantages, const Eigen::VectorXd& returns, int at,
                      int n, const std::vector<EpisodeRecord>& episodes, int physics_diverged) {
  CheckpointWriter out;
  const auto flat = [](const auto& block) {
    return std::vector<double>(block.data(), block.data() + block.size());
  };
  out.PutDoubles("obs", flat(Eigen::MatrixXd(obs.middleCols(at, n))));
  out.PutDoubles("actions", flat(Eigen::MatrixXd(actions.middleCols(at, n))));
  out.PutDoubles("advantages", Eigen::VectorXd(advantages.segment(at, n)));
  out.PutDoubles("returns", Eigen::VectorXd(returns.segment(at, n)));
  std::vector<double> e;
  for (const EpisodeRecord& r : episodes) {
    e.push_back(r.episode_return);
    e.push_back(r.length);
    e.push_back(r.successes);
  }
  out.PutDoubles("episodes", e);
  out.PutInt("physics_diverged", physics_diverged);
  return out.Serialize();
}

}  // namespace

Trainer::Trainer(const TrainerConfig& config, const EnvFactory& factory, Collective* collective)
    : config_(config), collective_(collective), update_rng_(MixSeed(config.seed, kUpdateStream)) {
  config_.Validate();
  const RankWorkers mine = WorkersOfRank(comm(), config_.num_workers);
  const int local = mine.count;
  first_worker_ = mine.first;
  workers_ = MakeWorkers(factory, first_worker_, local, config_.seed);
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
  if (const int threads = UpdateThreads(config_, comm().size()); threads > 1)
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

  // GAE per worker, then concatenate in worker order (one pool task per worker); this rank's
  // workers fill their columns, GatherBatch the others'
  const int T = config_.steps_per_worker;
  const int W = static_cast<int>(workers_.size());
  const int N = T * config_.num_workers;
  WorkerPool* pool = update_.pool.get();
  Eigen::MatrixXd obs(spec_.obs_dim, N), actions(spec_.act_dim, N);
  Eigen::VectorXd advantages(N), returns(N);
  const double lambda = ppo ? config_.ppo.gae_lambda : config_.trpo.gae_lambda;
  ParallelFor(pool, W, [&](int w) {
    const Segment& s = segments[w];
    const GaeOutput g = ComputeGae(s.gae, config_.gamma, lambda, config_.bootstrap_truncation);
    const int at = (first_worker_ + w) * T;
    obs.middleCols(at, T) = s.obs;
    actions.middleCols(at, T) = s.actions;
    // advantages are normalised per worker, as each reference worker does locally
    Eigen::VectorXd adv = g.advantages;
    NormalizeAdvantages(ppo ? config_.ppo.adv_min_std : 0.0, &adv);
    advantages.segment(at, T) = adv;
    returns.segment(at, T) = g.returns;
  });
  std::vector<EpisodeRecord> ended;  // in worker order
  for (const Segment& s : segments) {
    ended.insert(ended.end(), s.episodes.begin(), s.episodes.end());
    stats.physics_diverged += s.physics_diverged;
  }
  if (comm().size() > 1)
    stats.comm_s =
        GatherBatch(&ended, &stats.physics_diverged, &obs, &actions, &advantages, &returns);
  double return_sum = 0.0, length_sum = 0.0, success_sum = 0.0;
  int successful = 0;
  for (const EpisodeRecord& e : ended) {
    ++stats.episodes;
    return_sum += e.episode_return;
    length_sum += e.length;
    success_sum += e.successes;
    if (e.successes > 0) ++successful;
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

double Trainer::GatherBatch(std::vector<EpisodeRecord>* episodes, int* physics_diverged,
                            Eigen::MatrixXd* obs, Eigen::MatrixXd* actions,
                            Eigen::VectorXd* advantages, Eigen::VectorXd* returns) const {
  const auto t0 = std::chrono::steady_clock::now();
  const int T = config_.steps_per_worker;
  const int share = static_cast<int>(workers_.size()) * T;
  const std::vector<std::string> all =
      comm().AllGather(PackShare(*obs, *actions, *advantages, *returns, first_worker_ * T, share,
                                 *episodes, *physics_diverged));
  episodes->clear();
  *physics_diverged = 0;
  for (int r = 0; r < static_cast<int>(all.size()); ++r) {
    const CheckpointReader in("rank " + std::to_string(r) + "'s batch", all[r]);
    const int at = r * share;
    if (r != comm().rank()) {
      const Eigen::VectorXd o = in.GetDoubles("obs", static_cast<int64_t>(obs->rows()) * share);
      obs->middleCols(at, share) = Eigen::Map<const Eigen::MatrixXd>(o.data(), obs->rows(), share);
      const Eigen::VectorXd a =
          in.GetDoubles("actions", static_cast<int64_t>(actions->rows()) * share);
      actions->middleCols(at, share) =
          Eigen::Map<const Eigen::MatrixXd>(a.data(), actions->rows(), share);
      advantages->segment(at, share) = in.GetDoubles("advantages", share);
      returns->segment(at, share) = in.GetDoubles("returns", share);
    }
    const Eigen::VectorXd e = in.GetDoubles("episodes");
    for (Eigen::Index k = 0; k + 2 < e.size(); k += 3)
      episodes->push_back({e[k], static_cast<int>(e[k + 1]), static_cast<int>(e[k + 2])});
    *physics_diverged += static_cast<int>(in.GetInt("physics_diverged"));
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int Trainer::Run(const RunOptions& options) {
  // over ranks only rank 0 writes; all of them take part in each checkpoint (worker states)
  const bool writer = comm().rank() == 0;
  std::ofstream csv;
  if (!options.out_dir.empty() && writer) csv = OpenProgressCsv(options.out_dir, CsvHeader());
  const auto save = [&]() {
    if (options.out_dir.empty()) return;
    SaveCheckpoint(NumberedCheckpointPath(options.out_dir, iteration_));
    SaveCheckpoint(options.out_dir + "/latest.sbck");
  };
  int ran = 0;
  // the stop flag is combined over ranks, so that they all stop after the same iteration
  while (iteration_ < config_.max_iters &&
         (options.max_iterations < 0 || ran < options.max_iterations) &&
         !AnyRank(comm(), options.stop != nullptr && options.stop->load())) {
    const IterationStats stats = RunIteration();
    ++ran;
    if (csv.is_open()) csv << CsvLine(stats) << "\n" << std::flush;
    if (options.on_iteration) options.on_iteration(stats);
    if (config_.save_every > 0 && iteration_ % config_.save_every == 0) save();
  }
  if (ran > 0 && !(config_.save_every > 0 && iteration_ % config_.save_every == 0)) save();
  // a fresh run asked for no iterations still leaves its initial policy to evaluate
  if (ran == 0 && !options.out_dir.empty() &&
      AnyRank(comm(), writer && !std::filesystem::exists(options.out_dir + "/latest.sbck")))
    save();
  return ran;
}

}  // namespace sb::rl
