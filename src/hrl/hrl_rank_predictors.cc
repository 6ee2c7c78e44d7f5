// HrlTrainer::TrainOnRanks: the update when the run spans ranks and trains proximity predictors
// (docs/distributed.md). Each rank keeps its own replay buffers and draws its own batches, and
// each Adam step uses the mean of the ranks' gradients on their batches, summed in rank order
// over the ranks that could sample: the reference's MpiAdam (sum / W), except that a rank whose
// buffers cannot sample yet contributes nothing instead of a zero gradient that would dilute the
// others' (in one process the pooled buffers never dilute).
// why the batches travel, not the gradients: one exchange per Adam step (785 per iteration) is
// latency-bound, and on an oversubscribed host each costs a scheduler slice; the draws do not
// depend on the parameters, so each rank draws all its steps' batches first and one all-gather
// carries them.
// why each update has one owner: with every batch on every rank, any rank can compute any
// predictor's steps, the same numbers in the same order. So the K predictors and the transition
// policies' PPO (K + 1 independent tasks, as on the threads of one process) are dealt out to
// the ranks, task t to rank t mod N, and a second all-gather carries each task's result
// (parameters, optimiser state, statistics, the PPO's stream) to the others. The ranks then
// hold the same bits as if each had computed everything, at 1/N of the arithmetic each.
#include <chrono>
#include <cstdint>
#include <cstring>

#include "common/error.h"
#include "hrl/hrl_trainer.h"
#include "hrl/model_fields.h"
#include "rl/checkpoint.h"
#include "rl/checkpoint_fields.h"

namespace sb::hrl {

namespace {

void AppendDoubles(const double* v, size_t n, std::string* out) {
  out->append(reinterpret_cast<const char*>(v), n * sizeof(double));
}

}  // namespace

double HrlTrainer::TrainOnRanks(const std::vector<PrimitiveBatch>& batches,
                                HrlIterationStats* stats) {
  const int K = num_primitives();
  double comm_s = 0.0;
  const auto gather = [&](const std::string& mine) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::string> all = comm().AllGather(mine);
    comm_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return all;
  };

  // the normalisers see the whole run's new states, in worker order, as in one process
  for (int p = 0; p < K; ++p) {
    const PrimitiveBatch& batch = batches[p];
    if (batch.new_states.empty()) continue;
    ProximityPredictor& pred = predictors_[p];
    Eigen::MatrixXd X(pred.input_dim(), static_cast<Eigen::Index>(batch.new_states.size()));
    for (size_t j = 0; j < batch.new_states.size(); ++j) X.col(j) = batch.new_states[j];
    pred.mutable_normalizer().Update(X);
  }

  // One message per rank: for each predictor whether its buffers can sample and their rows,
  // then the batches of every step (the draws do not depend on the parameters, so a rank draws
  // them all before the update, and one all-gather replaces one exchange per Adam step).
  const int n = config_.proximity.batch_size * local_workers();
  const int steps = config_.proximity.steps;
  std::vector<std::string> draws(K);
  rl::ParallelFor(pool_.get(), K, [&](int p) {
    if (!buffers_[p].CanSample() || steps == 0) return;
    Eigen::MatrixXd Xs, Xf;
    Eigen::VectorXd v;
    for (int s = 0; s < steps; ++s) {
      buffers_[p].SampleFailure(n, &predictor_rngs_[p], &Xf);
      buffers_[p].SampleSuccess(n, &predictor_rngs_[p], &Xs, &v);
      AppendDoubles(Xf.data(), static_cast<size_t>(Xf.size()), &draws[p]);
      AppendDoubles(Xs.data(), static_cast<size_t>(Xs.size()), &draws[p]);
      AppendDoubles(v.data(), static_cast<size_t>(v.size()), &draws[p]);
    }
  });
  std::string mine;
  for (int p = 0; p < K; ++p) {
    const int64_t row[3] = {buffers_[p].CanSample() ? 1 : 0, buffers_[p].success().size(),
                            buffers_[p].failure().size()};
    mine.append(reinterpret_cast<const char*>(row), sizeof(row));
  }
  for (const std::string& d : draws) mine += d;
  const std::vector<std::string> all = gather(mine);
  const int ranks = static_cast<int>(all.size());
  const size_t header = static_cast<size_t>(K) * 3 * sizeof(int64_t);
  std::vector<std::vector<bool>> can(ranks, std::vector<bool>(K));
  std::vector<int> contributors(K, 0);
  for (int p = 0; p < K; ++p) {
    PrimitiveIterationStats& ps = stats->primitives[p];
    ps.success_buffer = ps.failure_buffer = 0;
    ps.initiation_set = buffers_[p].initiation().size();  // the same set on every rank
    for (int r = 0; r < ranks; ++r) {
      SB_CHECK(all[r].size() >= header, "rank " << r << "'s predictor batches");
      int64_t row[3];
      std::memcpy(row, all[r].data() + p * sizeof(row), sizeof(row));
      can[r][p] = row[0] != 0;
      contributors[p] += can[r][p] ? 1 : 0;
      ps.success_buffer += row[1];
      ps.failure_buffer += row[2];
    }
  }
  if (steps == 0) {
    TrainTransitions(batches, stats);  // every rank holds the whole batch: the same step
    return comm_s;
  }
  // where predictor p's batches start in rank r's message
  std::vector<size_t> draw_bytes(K);
  for (int p = 0; p < K; ++p)
    draw_bytes[p] =
        static_cast<size_t>(steps) * (2 * predictors_[p].input_dim() + 1) * n * sizeof(double);
  std::vector<std::vector<size_t>> start(ranks, std::vector<size_t>(K));
  for (int r = 0; r < ranks; ++r) {
    size_t at = header;
    for (int p = 0; p < K; ++p) {
      start[r][p] = at;
      at += can[r][p] ? draw_bytes[p] : 0;
    }
    SB_CHECK(at == all[r].size(), "rank " << r << "'s predictor batches: " << all[r].size()
                                          << " bytes, expected " << at);
  }

  // this rank's tasks, on its threads: predictor p's steps each sum every rank's gradient on its
  // batch in rank order; task K is the transition policies' PPO
  const int me = comm().rank();
  const auto owner = [ranks](int task) { return task % ranks; };
  rl::ParallelFor(pool_.get(), K + 1, [&](int p) {
    if (owner(p) != me) return;
    if (p == K) {
      TrainTransitions(batches, stats);
      return;
    }
    if (contributors[p] == 0) return;
    ProximityPredictor& pred = predictors_[p];
    const int d = pred.input_dim();
    const std::vector<rl::ParamSegment> tensors = pred.net().Tensors();
    ProximityPredictor::Workspace ws;
    Eigen::VectorXd theta = pred.net().params(), g(theta.size()), grad;
    Eigen::MatrixXd Xs(d, n), Xf(d, n);
    Eigen::VectorXd v(n);
    double loss = 0.0, f_success = 0.0, f_failure = 0.0;
    const size_t step_bytes = draw_bytes[p] / steps;
    for (int s = 0; s < steps; ++s) {
      g.setZero();
      double t[3] = {0.0, 0.0, 0.0};
      for (int r = 0; r < ranks; ++r) {  // rank order: the same sum on every rank
        if (!can[r][p]) continue;
        const char* at = all[r].data() + start[r][p] + s * step_bytes;
        std::memcpy(Xf.data(), at, Xf.size() * sizeof(double));
        at += Xf.size() * sizeof(double);
        std::memcpy(Xs.data(), at, Xs.size() * sizeof(double));
        at += Xs.size() * sizeof(double);
        std::memcpy(v.data(), at, v.size() * sizeof(double));
        const ProximityLossTerms terms = ProximityLoss(pred, Xs, v, Xf, &ws, &grad);
        g += grad;
        t[0] += terms.total;
        t[1] += terms.mean_f_success;
        t[2] += terms.mean_f_failure;
      }
      g /= contributors[p];
      predictor_adam_[p].Step(g, config_.proximity.learning_rate, tensors, theta);
      pred.mutable_net().SetParams(theta);
      loss += t[0] / contributors[p];
      f_success += t[1] / contributors[p];
      f_failure += t[2] / contributors[p];
    }
    PrimitiveIterationStats& ps = stats->primitives[p];
    ps.predictor_loss = loss / steps;
    ps.mean_p_success = f_success / steps;
    ps.mean_p_failure = f_failure / steps;
  });

  // every task's result from its owner, in rank order
  rl::CheckpointWriter mine_done;
  for (int task = 0; task <= K; ++task)
    if (owner(task) == me) PutUpdate(task, *stats, &mine_done);
  const std::vector<std::string> done = gather(mine_done.Serialize());
  for (int r = 0; r < ranks; ++r) {
    if (r == me) continue;
    const rl::CheckpointReader in("rank " + std::to_string(r) + "'s updates", done[r]);
    for (int task = 0; task <= K; ++task)
      if (owner(task) == r) GetUpdate(in, task, stats);
  }
  return comm_s;
}

void HrlTrainer::PutUpdate(int task, const HrlIterationStats& stats,
                           rl::CheckpointWriter* out) const {
  const int K = num_primitives();
  if (task < K) {
    const PrimitiveIterationStats& ps = stats.primitives[task];
    out->PutDoubles(ModelField("pp", task, "params"), predictors_[task].net().params());
    rl::PutAdam(ModelField("pp", task, "adam"), predictor_adam_[task], out);
    out->PutDoubles(ModelField("pp", task, "stats"),
                    Eigen::Vector3d(ps.predictor_loss, ps.mean_p_success, ps.mean_p_failure));
    return;
  }
  for (int p = 0; p < K; ++p) {
    const TransitionPolicy& t = transitions_[p];
    out->PutDoubles(ModelField("tp", p, "params"), t.GetParams());
    rl::PutObsNormalizer(ModelField("tp", p, "norm."), t.normalizer(), out);
    rl::PutAdam(ModelField("tp", p, "adam"), transition_adam_[p], out);
    const TransitionUpdateStats& u = stats.primitives[p].update;
    out->PutInts(ModelField("tp", p, "update.counts"), {u.rows, u.adam_steps});
    out->PutDoubles(ModelField("tp", p, "update.losses"),
                    Eigen::Vector4d(u.policy_loss, u.value_loss, u.entropy, u.clipfrac));
  }
  rl::PutRngState("rng.update", update_rng_.GetState(), out);
}

void HrlTrainer::GetUpdate(const rl::CheckpointReader& in, int task, HrlIterationStats* stats) {
  const int K = num_primitives();
  if (task < K) {
    ProximityPredictor& pred = predictors_[task];
    pred.mutable_net().SetParams(
        in.GetDoubles(ModelField("pp", task, "params"), pred.net().num_params()));
    rl::GetAdam(in, ModelField("pp", task, "adam"), &predictor_adam_[task]);
    const Eigen::VectorXd s = in.GetDoubles(ModelField("pp", task, "stats"), 3);
    PrimitiveIterationStats& ps = stats->primitives[task];
    ps.predictor_loss = s[0];
    ps.mean_p_success = s[1];
    ps.mean_p_failure = s[2];
    return;
  }
  for (int p = 0; p < K; ++p) {
    TransitionPolicy& t = transitions_[p];
    t.SetParams(in.GetDoubles(ModelField("tp", p, "params"), t.num_params()));
    rl::GetObsNormalizer(in, ModelField("tp", p, "norm."), &t.mutable_normalizer());
    rl::GetAdam(in, ModelField("tp", p, "adam"), &transition_adam_[p]);
    const std::vector<int64_t> counts = in.GetInts(ModelField("tp", p, "update.counts"), 2);
    const Eigen::VectorXd l = in.GetDoubles(ModelField("tp", p, "update.losses"), 4);
    TransitionUpdateStats& u = stats->primitives[p].update;
    u.rows = static_cast<int>(counts[0]);
    u.adam_steps = static_cast<int>(counts[1]);
    u.policy_loss = l[0];
    u.value_loss = l[1];
    u.entropy = l[2];
    u.clipfrac = l[3];
  }
  update_rng_.SetState(rl::GetRngState(in, "rng.update"));
}

}  // namespace sb::hrl
