#include "hrl/hrl_trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "common/error.h"
#include "hrl/segment_bytes.h"
#include "hrl/transition_labels.h"
#include "rl/checkpoint.h"
#include "rl/run_dir.h"
#include "rl/trainer_config.h"
#include "rl/training_batch.h"

namespace sb::hrl {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

uint32_t FloatCrc(const Eigen::MatrixXd& states, int rows) {
  std::string bytes;
  bytes.reserve(static_cast<size_t>(rows) * states.cols() * sizeof(float));
  for (Eigen::Index j = 0; j < states.cols(); ++j)
    for (int k = 0; k < rows; ++k) {
      const float f = static_cast<float>(states(k, j));
      bytes.append(reinterpret_cast<const char*>(&f), sizeof(f));
    }
  return rl::Crc32(bytes);
}

}  // namespace

std::vector<std::string> TransitionInputGroups(const env::EnvSpec& complex_spec,
                                               const env::EnvSpec& primitive_spec,
                                               const std::vector<std::string>& exclude) {
  std::vector<std::string> out = rl::DefaultInputGroups(primitive_spec, exclude);
  for (const std::string& g : out)
    if (complex_spec.FindGroup(g) == nullptr)
      throw InputError(primitive_spec.task + ": observation group '" + g + "': the task '" +
                       complex_spec.task + "' has no such group");
  return out;
}

HrlTrainer::HrlTrainer(const HrlConfig& config, const CompositeFactory& factory,
                       const std::vector<Eigen::MatrixXd>& initiation_sets,
                       rl::Collective* collective)
    : config_(config), collective_(collective), update_rng_(MixSeed(config.seed, kUpdateStream)) {
  config_.Validate();
  method_ = config_.Method();
  const rl::RankWorkers mine = rl::WorkersOfRank(comm(), config_.num_workers);
  const int local = mine.count;
  first_worker_ = mine.first;
  if (local > 1) pool_ = std::make_unique<rl::WorkerPool>(local);

  // this rank's workers, each with its own env, primitives and stream
  for (int w = first_worker_; w < first_worker_ + local; ++w) {
    auto worker = std::make_unique<Worker>();
    worker->index = w;
    worker->parts = factory(w);
    worker->rng = Rng(MixSeed(config_.seed, static_cast<uint64_t>(w)));
    SB_CHECK(worker->parts.env != nullptr, "factory gave no env for worker " << w);
    workers_.push_back(std::move(worker));
  }
  spec_ = workers_[0]->parts.env->spec();
  const int K = static_cast<int>(spec_.primitives.size());
  if (K < 1) throw InputError(spec_.task + ": a complex task needs at least one primitive");
  for (const auto& w : workers_) {
    SB_CHECK(w->parts.env->spec().task == spec_.task &&
                 static_cast<int>(w->parts.primitives.size()) == K,
             "worker " << w->index << " has another task or primitive count");
  }
  for (const auto& p : workers_[0]->parts.primitives) primitive_specs_.push_back(p->spec());

  // networks, in primitive order: transition p, then predictor p
  Rng init_rng(MixSeed(config_.seed, kInitStream));
  const std::vector<std::string> exclude = rl::SplitList(config_.transition_exclude_groups);
  for (int p = 0; p < K; ++p) {
    transitions_.emplace_back(spec_, TransitionInputGroups(spec_, primitive_specs_[p], exclude), p,
                              K, config_.transition, &init_rng);
    if (config_.transition.init_from_skill) {  // after the draws: the same stream either way
      const rl::ActorCritic* skill = workers_[0]->parts.primitives[p]->trained_policy();
      if (skill == nullptr)
        throw InputError("transition.init_from_skill: primitive '" + primitive_specs_[p].task +
                         "' is a scripted controller, not a trained policy");
      transitions_.back().StartFromSkill(*skill, primitive_specs_[p].task);
    }
    transition_adam_.push_back(MakeTransitionAdam(transitions_.back(), config_.ppo));
  }
  if (UsesPredictors(method_)) {
    SB_CHECK(initiation_sets.empty() || static_cast<int>(initiation_sets.size()) == K,
             initiation_sets.size() << " initiation sets for " << K << " primitives");
    for (int p = 0; p < K; ++p) {
      const int n = primitive_specs_[p].obs_dim;
      if (n > spec_.obs_dim)
        throw InputError(primitive_specs_[p].task + ": observation of " + std::to_string(n) +
                         " values is longer than the task's (" + std::to_string(spec_.obs_dim) +
                         ")");
      predictors_.emplace_back(n, config_.proximity, &init_rng);
      // per rank, as the buffers it samples; rank 0's is the single process's
      const uint64_t stream = MixSeed(MixSeed(config_.seed, kPredictorStream), p);
      predictor_rngs_.emplace_back(
          comm().rank() == 0 ? stream : MixSeed(stream, static_cast<uint64_t>(comm().rank())));
      predictor_adam_.push_back(MakeProximityAdam(predictors_.back(), config_.proximity));
      buffers_.emplace_back(n, config_.buffer_capacity);
      const Eigen::MatrixXd none(n, 0);
      const Eigen::MatrixXd& set = initiation_sets.empty() ? none : initiation_sets[p];
      if (set.cols() > 0) {
        SB_CHECK(set.rows() >= n, "initiation set " << p << " has " << set.rows() << " rows");
        buffers_.back().SetInitiationSet(set);
        // why: the reference's normaliser never sees these states; docs/method.md
        predictors_.back().mutable_normalizer().Update(set.topRows(n));
      }
      initiation_rows_.push_back(set.cols());
      initiation_crc_.push_back(FloatCrc(set, n));
    }
  }
  // in one process only: over ranks the predictors' steps are collectives (hrl_rank_predictors.cc)
  if (local > 1 && UsesPredictors(method_) && comm().size() == 1)
    update_pool_ = std::make_unique<rl::WorkerPool>(K + 1);

  const CompositeModels m = models();
  CompositeOptions options;
  options.method = method_;
  options.max_decisions = config_.max_decisions;
  options.transition_at_start = config_.transition_at_start;
  options.transition_between_same = config_.transition_between_same;
  for (auto& w : workers_) {
    std::vector<Primitive*> prims;
    for (auto& p : w->parts.primitives) prims.push_back(p.get());
    w->controller =
        std::make_unique<CompositeController>(w->parts.env.get(), prims, m, options, &w->rng);
    w->controller->set_recorder(&w->segment);
  }
}

HrlTrainer::~HrlTrainer() = default;

CompositeModels HrlTrainer::models() const {
  CompositeModels m;
  for (const TransitionPolicy& t : transitions_) m.transitions.push_back(&t);
  for (const ProximityPredictor& p : predictors_) m.predictors.push_back(&p);
  return m;
}

double HrlTrainer::LrMult() const {
  if (!config_.ppo.lr_decay || config_.max_iters <= 0) return 1.0;
  return std::max(1.0 - static_cast<double>(iteration_) / config_.max_iters, 0.0);
}

bool HrlTrainer::Finished() const {
  // no-tp has nothing to train: its run holds only the configuration, for `eval`
  return !UsesTransitions(method_) || iteration_ >= config_.max_iters ||
         (config_.max_env_steps > 0 && env_steps_ >= config_.max_env_steps);
}

void HrlTrainer::Collect() {
  const int steps = config_.steps_per_worker;
  // one pool task per worker: each owns its env, primitives, stream and segment, so the thread
  // that runs it changes no bit; the exception of the lowest worker is rethrown after all finish
  rl::ParallelFor(pool_.get(), static_cast<int>(workers_.size()), [&](int index) {
    Worker* w = workers_[index].get();
    w->segment.Clear();
    while (w->segment.env_steps < steps) {
      const uint64_t seed = w->rng.NextU64();
      RunCompositeEpisode(w->controller.get(), seed);
    }
  });
}

double HrlTrainer::AllSegments(std::vector<CompositeSegment>* remote,
                               std::vector<const CompositeSegment*>* segments) const {
  segments->clear();
  if (comm().size() == 1) {
    for (const auto& w : workers_) segments->push_back(&w->segment);
    return 0.0;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::string mine;
  for (const auto& w : workers_) AppendSegmentBytes(w->segment, &mine);
  const std::vector<std::string> all = comm().AllGather(mine);
  const int local = static_cast<int>(workers_.size());
  remote->clear();
  remote->reserve(static_cast<size_t>(local) * (all.size() - 1));
  for (int r = 0; r < static_cast<int>(all.size()); ++r) {
    if (r == comm().rank()) {
      for (const auto& w : workers_) segments->push_back(&w->segment);
      continue;
    }
    for (CompositeSegment& s :
         SegmentsFromBytes(all[r], local, "rank " + std::to_string(r) + "'s segments")) {
      remote->push_back(std::move(s));
      segments->push_back(&remote->back());  // reserved: no reallocation moves it
    }
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int64_t HrlTrainer::SummariseEpisodes(const std::vector<const CompositeSegment*>& segments,
                                      HrlIterationStats* stats) const {
  double succ_sum = 0.0, succ_sq = 0.0, ret_sum = 0.0, len_sum = 0.0;
  int64_t steps = 0;
  for (const CompositeSegment* seg : segments) {
    steps += seg->env_steps;
    stats->physics_diverged += seg->physics_diverged;
    for (const rl::EpisodeRecord& e : seg->episodes) {
      ++stats->episodes;
      succ_sum += e.successes;
      succ_sq += static_cast<double>(e.successes) * e.successes;
      ret_sum += e.episode_return;
      len_sum += e.length;
    }
  }
  if (stats->episodes == 0) {
    stats->mean_successes = stats->std_successes = stats->mean_return = stats->mean_length = kNaN;
    return steps;
  }
  const double ne = stats->episodes;
  const double mean = succ_sum / ne;
  stats->mean_successes = mean;
  stats->std_successes = std::sqrt(std::max(succ_sq / ne - mean * mean, 0.0));
  stats->mean_return = ret_sum / ne;
  stats->mean_length = len_sum / ne;
  return steps;
}

void HrlTrainer::GatherRows(const CompositeSegment& seg,
                            std::vector<PrimitiveBatch>* batches) const {
  const int K = num_primitives();
  const TransitionReturns tr = ComputeTransitionReturns(seg.timeline, method_ == HrlMethod::kTpTask,
                                                        config_.ppo.gamma, config_.ppo.lambda);
  // advantages per (worker, primitive), normalised within that group
  std::vector<std::vector<double>> worker_adv(K);
  for (size_t r = 0; r < seg.timeline.size(); ++r) {
    const auto [t, i] = seg.timeline_entry[r];
    if (t < 0) continue;
    const TransitionRecord& rec = seg.transitions[t];
    PrimitiveBatch& b = (*batches)[rec.primitive];
    b.rows.push_back(&rec.entries[i]);
    b.previous.push_back(rec.previous);
    worker_adv[rec.primitive].push_back(tr.advantages[static_cast<Eigen::Index>(r)]);
    b.returns.push_back(tr.returns[static_cast<Eigen::Index>(r)]);
  }
  for (int p = 0; p < K; ++p) {
    Eigen::VectorXd a = Eigen::Map<Eigen::VectorXd>(worker_adv[p].data(), worker_adv[p].size());
    rl::NormalizeAdvantages(config_.ppo.adv_min_std, &a);
    std::vector<double>& adv = (*batches)[p].advantages;
    for (Eigen::Index j = 0; j < a.size(); ++j) adv.push_back(a[j]);
  }
}

void HrlTrainer::LabelTransitions(const CompositeSegment& seg, bool local, HrlIterationStats* stats,
                                  std::vector<PrimitiveBatch>* batches) {
  for (const TransitionRecord& rec : seg.transitions) {
    SB_CHECK(rec.resolved, "transition left without a label");
    const int p = rec.primitive;
    PrimitiveBatch& b = (*batches)[p];
    ++stats->primitives[p].transitions;
    if (rec.success) ++b.successes;
    b.length_sum += rec.env_steps();
    b.reward_sum += rec.RewardSum();
    if (!UsesPredictors(method_)) continue;
    for (const LabelledState& ls : LabelTransition(rec, config_.label)) {
      b.new_states.push_back(ls.state->head(predictors_[p].input_dim()));
      if (!local) continue;  // another rank's: its buffers are that rank's
      if (ls.success)
        buffers_[p].AddSuccess(*ls.state, ls.label);
      else
        buffers_[p].AddFailure(*ls.state);
    }
  }
}

void HrlTrainer::SummarisePrimitives(const std::vector<PrimitiveBatch>& batches,
                                     HrlIterationStats* stats) const {
  for (int p = 0; p < num_primitives(); ++p) {
    PrimitiveIterationStats& ps = stats->primitives[p];
    const PrimitiveBatch& b = batches[p];
    ps.name = primitive_specs_[p].task;
    const double n = ps.transitions;
    ps.success_rate = n > 0 ? b.successes / n : kNaN;
    ps.mean_length = n > 0 ? b.length_sum / n : kNaN;
    ps.mean_reward = n > 0 ? b.reward_sum / n : kNaN;
    ps.predictor_loss = ps.mean_p_success = ps.mean_p_failure = kNaN;
  }
}

void HrlTrainer::TrainPredictor(int p, const PrimitiveBatch& batch, PrimitiveIterationStats* ps) {
  ProximityPredictor& pred = predictors_[p];
  if (!batch.new_states.empty()) {
    Eigen::MatrixXd X(pred.input_dim(), static_cast<Eigen::Index>(batch.new_states.size()));
    for (size_t j = 0; j < batch.new_states.size(); ++j) X.col(j) = batch.new_states[j];
    pred.mutable_normalizer().Update(X);
  }
  ps->success_buffer = buffers_[p].success().size();
  ps->failure_buffer = buffers_[p].failure().size();
  ps->initiation_set = buffers_[p].initiation().size();
  if (!buffers_[p].CanSample() || config_.proximity.steps == 0) return;
  const int n = config_.proximity.batch_size * static_cast<int>(workers_.size());
  const std::vector<rl::ParamSegment> tensors = pred.net().Tensors();
  ProximityPredictor::Workspace ws;
  Eigen::MatrixXd Xs, Xf;
  Eigen::VectorXd v, grad;
  Eigen::VectorXd theta = pred.net().params();
  double loss = 0.0, fs = 0.0, ff = 0.0;
  for (int s = 0; s < config_.proximity.steps; ++s) {
    buffers_[p].SampleFailure(n, &predictor_rngs_[p], &Xf);
    buffers_[p].SampleSuccess(n, &predictor_rngs_[p], &Xs, &v);
    const ProximityLossTerms t = ProximityLoss(pred, Xs, v, Xf, &ws, &grad);
    predictor_adam_[p].Step(grad, config_.proximity.learning_rate, tensors, theta);
    pred.mutable_net().SetParams(theta);
    loss += t.total;
    fs += t.mean_f_success;
    ff += t.mean_f_failure;
  }
  const double steps_done = config_.proximity.steps;
  ps->predictor_loss = loss / steps_done;
  ps->mean_p_success = fs / steps_done;
  ps->mean_p_failure = ff / steps_done;
}

void HrlTrainer::TrainTransitions(const std::vector<PrimitiveBatch>& batches,
                                  HrlIterationStats* stats) {
  const int W = config_.num_workers;  // over ranks too: the batch is the whole run's
  for (int p = 0; p < num_primitives(); ++p) {
    const PrimitiveBatch& b = batches[p];
    const int n = static_cast<int>(b.rows.size());
    if (n == 0) continue;
    TransitionPolicy& pi = transitions_[p];
    Eigen::MatrixXd obs(spec_.obs_dim, n);
    TransitionBatch batch;
    batch.actions.resize(spec_.act_dim, n);
    batch.terms.resize(n);
    batch.action_mask.resize(n);
    batch.term_mask.resize(n);
    batch.advantages.resize(n);
    batch.returns.resize(n);
    for (int j = 0; j < n; ++j) {
      const TransitionEntry& e = *b.rows[j];
      obs.col(j) = e.obs;
      batch.actions.col(j) = e.action;
      batch.terms[j] = e.terminate;
      batch.action_mask[j] = e.action_taken ? 1.0 : 0.0;
      batch.term_mask[j] = e.decided ? 1.0 : 0.0;
      batch.advantages[j] = b.advantages[j];
      batch.returns[j] = b.returns[j];
    }
    pi.mutable_normalizer().Update(obs);
    FillTransitionBatch(pi, obs, b.previous, &batch);
    stats->primitives[p].update = TransitionPpoUpdate(config_.ppo, stats->lrmult, W, batch, &pi,
                                                      &transition_adam_[p], &update_rng_);
  }
}

HrlIterationStats HrlTrainer::RunIteration() {
  SB_CHECK(UsesTransitions(method_), "no-tp has nothing to train");
  const auto t0 = std::chrono::steady_clock::now();
  const int K = num_primitives();
  HrlIterationStats stats;
  stats.lrmult = LrMult();
  stats.primitives.resize(K);

  Collect();
  const auto collected = std::chrono::steady_clock::now();
  stats.collect_s = std::chrono::duration<double>(collected - t0).count();
  std::vector<CompositeSegment> remote;  // the other ranks' workers' segments
  std::vector<const CompositeSegment*> segments;
  stats.comm_s = AllSegments(&remote, &segments);
  const int64_t steps = SummariseEpisodes(segments, &stats);
  // per primitive, over the workers in order: PPO rows, labels, buffers, statistics
  std::vector<PrimitiveBatch> batches(K);
  for (size_t w = 0; w < segments.size(); ++w) {
    const int worker = static_cast<int>(w);
    const bool local = worker >= first_worker_ && worker < first_worker_ + local_workers();
    GatherRows(*segments[w], &batches);
    LabelTransitions(*segments[w], local, &stats, &batches);
  }
  SummarisePrimitives(batches, &stats);

  if (comm().size() > 1) {
    if (UsesPredictors(method_))
      stats.comm_s += TrainOnRanks(batches, &stats);
    else
      TrainTransitions(batches, &stats);  // every rank holds the whole batch: the same step
    return FinishIteration(t0, collected, steps, &stats);
  }

  // Each predictor and the transition policies train on disjoint state with their own RNG
  // streams (this iteration's rewards were computed at collection), so they run as independent
  // tasks, a thread each when W > 1, and give the same bits in any order.
  const int num_tasks = 1 + (UsesPredictors(method_) ? K : 0);
  rl::ParallelFor(update_pool_ != nullptr ? update_pool_.get() : pool_.get(), num_tasks,
                  [&](int task) {
                    if (task == 0)
                      TrainTransitions(batches, &stats);
                    else
                      TrainPredictor(task - 1, batches[task - 1], &stats.primitives[task - 1]);
                  });
  return FinishIteration(t0, collected, steps, &stats);
}

HrlIterationStats HrlTrainer::FinishIteration(std::chrono::steady_clock::time_point t0,
                                              std::chrono::steady_clock::time_point collected,
                                              int64_t steps, HrlIterationStats* stats) {
  ++iteration_;
  env_steps_ += steps;
  const auto now = std::chrono::steady_clock::now();
  const double dt = std::chrono::duration<double>(now - t0).count();
  stats->update_s = std::chrono::duration<double>(now - collected).count();
  wall_s_ += dt;
  stats->iteration = iteration_;
  stats->env_steps = env_steps_;
  stats->wall_s = wall_s_;
  stats->steps_per_s = dt > 0.0 ? steps / dt : 0.0;
  return *stats;
}

int HrlTrainer::Run(const RunOptions& options) {
  // over ranks rank 0 writes the log; every rank takes part in each checkpoint
  std::ofstream csv;
  if (!options.out_dir.empty() && comm().rank() == 0) {
    std::vector<std::string> names;
    for (const env::EnvSpec& s : primitive_specs_) names.push_back(s.task);
    csv = rl::OpenProgressCsv(options.out_dir, HrlCsvHeader(names));
  }
  const auto save = [&]() {
    if (options.out_dir.empty()) return;
    SaveCheckpoint(rl::NumberedCheckpointPath(options.out_dir, iteration_), /*with_buffers=*/false);
    SaveCheckpoint(options.out_dir + "/latest.sbck");
  };
  int ran = 0;
  bool saved_last = false;
  // the stop flag is combined over ranks, so that they all stop after the same iteration
  while (!Finished() && (options.max_iterations < 0 || ran < options.max_iterations) &&
         !rl::AnyRank(comm(), options.stop != nullptr && options.stop->load())) {
    const HrlIterationStats s = RunIteration();
    ++ran;
    saved_last = false;
    if (csv.is_open()) csv << HrlCsvLine(s) << "\n" << std::flush;
    if (options.on_iteration) options.on_iteration(s);
    if (config_.save_every > 0 && iteration_ % config_.save_every == 0) {
      save();
      saved_last = true;
    }
  }
  if (ran > 0 && !saved_last) save();
  if (ran == 0 && iteration_ == 0) save();  // a fresh run that did nothing still has a checkpoint
  return ran;
}

}  // namespace sb::hrl
