#include "rl/training_batch.h"

#include <cmath>

#include "common/error.h"
#include "rl/gaussian.h"

namespace sb::rl {

void NormalizeAdvantages(double min_std, Eigen::VectorXd* advantages) {
  if (advantages->size() == 0) return;
  const double mean = advantages->mean();
  advantages->array() -= mean;
  const double std = std::sqrt(advantages->squaredNorm() / static_cast<double>(advantages->size()));
  const double divisor = std::max(std, min_std);
  if (divisor > 0.0) *advantages /= divisor;
}

TrainingBatch MakeTrainingBatch(const ActorCritic& ac, const Eigen::Ref<const Eigen::MatrixXd>& obs,
                                const Eigen::Ref<const Eigen::MatrixXd>& actions,
                                const Eigen::Ref<const Eigen::VectorXd>& advantages,
                                const Eigen::Ref<const Eigen::VectorXd>& returns) {
  SB_CHECK(obs.cols() == actions.cols() && obs.cols() == advantages.size() &&
               obs.cols() == returns.size(),
           "training batch: column counts differ");
  TrainingBatch b;
  b.inputs = ac.normalizer().NormalizeBatch(obs);
  b.actions = actions;
  b.advantages = advantages;
  b.returns = returns;
  Mlp::Workspace ws;
  b.old_mean = ac.pi().Forward(b.inputs, &ws);
  b.old_logstd = ac.logstd();
  b.old_logp = GaussianLogProb(b.old_mean, b.old_logstd, b.actions);
  return b;
}

TrainingBatch MakeTrainingBatch(const ActorCritic& ac, const Eigen::Ref<const Eigen::MatrixXd>& obs,
                                const Eigen::Ref<const Eigen::MatrixXd>& actions,
                                const Eigen::Ref<const Eigen::VectorXd>& advantages,
                                const Eigen::Ref<const Eigen::VectorXd>& returns,
                                int rows_per_worker, WorkerPool* pool,
                                std::vector<Mlp::Workspace>* ws) {
  SB_CHECK(obs.cols() == actions.cols() && obs.cols() == advantages.size() &&
               obs.cols() == returns.size(),
           "training batch: column counts differ");
  const int n = static_cast<int>(obs.cols());
  SB_CHECK(rows_per_worker > 0 && n % rows_per_worker == 0,
           "training batch: " << n << " rows are not segments of " << rows_per_worker);
  TrainingBatch b;
  b.rows_per_worker = rows_per_worker;
  b.inputs.resize(ac.input_dim(), n);
  b.old_mean.resize(ac.act_dim(), n);
  b.old_logp.resize(n);
  b.actions = actions;
  b.advantages = advantages;
  b.returns = returns;
  b.old_logstd = ac.logstd();
  const int R = rows_per_worker;
  std::vector<Mlp::Workspace> local;
  if (ws == nullptr) ws = &local;
  ws->resize(n / R);
  ParallelFor(pool, n / R, [&](int c) {
    const int at = c * R;
    auto inputs = b.inputs.middleCols(at, R);
    for (int j = 0; j < R; ++j) ac.normalizer().Normalize(obs.col(at + j), inputs.col(j));
    b.old_mean.middleCols(at, R) = ac.pi().Forward(inputs, &(*ws)[c]);
    b.old_logp.segment(at, R) =
        GaussianLogProb(b.old_mean.middleCols(at, R), b.old_logstd, b.actions.middleCols(at, R));
  });
  return b;
}

std::vector<int> RandomPermutation(int n, Rng* rng) {
  std::vector<int> p(n);
  for (int i = 0; i < n; ++i) p[i] = i;
  for (int i = n - 1; i > 0; --i) {
    const int j = static_cast<int>(rng->UniformInt(static_cast<uint64_t>(i) + 1));
    std::swap(p[i], p[j]);
  }
  return p;
}

EpochOrder ShuffleEpoch(const TrainingBatch& batch, int minibatch_size, Rng* rng) {
  const int workers = batch.num_workers();
  const int rows = batch.worker_rows();
  SB_CHECK(workers * rows == batch.size(), "batch is not " << workers << " segments of " << rows);
  EpochOrder out;
  if (rows == 0) return out;
  const int b = std::min(minibatch_size, rows);
  out.num_minibatches = rows / b;
  out.rows_per_minibatch = workers * b;
  std::vector<std::vector<int>> perms;
  for (int w = 0; w < workers; ++w) perms.push_back(RandomPermutation(rows, rng));
  out.order.reserve(static_cast<size_t>(out.num_minibatches) * out.rows_per_minibatch);
  for (int k = 0; k < out.num_minibatches; ++k)
    for (int w = 0; w < workers; ++w)
      for (int i = 0; i < b; ++i) out.order.push_back(w * rows + perms[w][k * b + i]);
  return out;
}

void GatherMinibatch(const TrainingBatch& batch, const std::vector<int>& order, int begin,
                     int count, TrainingBatch* out) {
  SB_CHECK(begin >= 0 && begin + count <= static_cast<int>(order.size()), "minibatch out of range");
  out->inputs.resize(batch.inputs.rows(), count);
  out->actions.resize(batch.actions.rows(), count);
  out->old_mean.resize(batch.old_mean.rows(), count);
  out->advantages.resize(count);
  out->returns.resize(count);
  out->old_logp.resize(count);
  for (int k = 0; k < count; ++k) {
    const int j = order[begin + k];
    out->inputs.col(k) = batch.inputs.col(j);
    out->actions.col(k) = batch.actions.col(j);
    out->old_mean.col(k) = batch.old_mean.col(j);
    out->advantages[k] = batch.advantages[j];
    out->returns[k] = batch.returns[j];
    out->old_logp[k] = batch.old_logp[j];
  }
  out->old_logstd = batch.old_logstd;
}

void GatherValueTargets(const TrainingBatch& batch, const int* rows, int count,
                        Eigen::MatrixXd* inputs, Eigen::VectorXd* returns) {
  inputs->resize(batch.inputs.rows(), count);
  returns->resize(count);
  for (int k = 0; k < count; ++k) {
    inputs->col(k) = batch.inputs.col(rows[k]);
    (*returns)[k] = batch.returns[rows[k]];
  }
}

TrainingBatch Subsample(const TrainingBatch& batch, int stride) {
  SB_CHECK(stride >= 1, "subsample stride must be >= 1");
  std::vector<int> order;
  const int rows = batch.worker_rows();
  for (int w = 0; w < batch.num_workers(); ++w)
    for (int j = 0; j < rows; j += stride) order.push_back(w * rows + j);
  TrainingBatch out;
  GatherMinibatch(batch, order, 0, static_cast<int>(order.size()), &out);
  if (batch.rows_per_worker > 0) out.rows_per_worker = (rows + stride - 1) / stride;
  return out;
}

}  // namespace sb::rl

namespace sb::rl {

void ComputeDiagnostics(const ActorCritic& ac, const TrainingBatch& batch, UpdateStats* stats) {
  Mlp::Workspace ws;
  const Eigen::MatrixXd mean = ac.pi().Forward(batch.inputs, &ws);
  stats->kl =
      batch.size() ? GaussianKl(batch.old_mean, batch.old_logstd, mean, ac.logstd()).mean() : 0.0;
  stats->entropy = GaussianEntropy(ac.logstd());
  const Eigen::VectorXd v = ac.vf().Forward(batch.inputs, &ws).row(0).transpose();
  const Eigen::VectorXd err = v - batch.returns;
  stats->value_loss = batch.size() ? err.squaredNorm() / batch.size() : 0.0;
  const double var_r =
      batch.size() ? (batch.returns.array() - batch.returns.mean()).square().mean() : 0.0;
  const double var_e = batch.size() ? (err.array() - err.mean()).square().mean() : 0.0;
  stats->explained_variance = var_r > 0.0 ? 1.0 - var_e / var_r : 0.0;
}

}  // namespace sb::rl

namespace sb::rl {

void ComputeDiagnostics(const ActorCritic& ac, const TrainingBatch& batch, const double* known_kl,
                        DiagnosticsWorkspace* ws, WorkerPool* pool, UpdateStats* stats) {
  const int n = batch.size();
  stats->entropy = GaussianEntropy(ac.logstd());
  if (n == 0) {
    stats->kl = stats->value_loss = stats->explained_variance = 0.0;
    return;
  }
  const int chunks = batch.num_workers();
  const int R = batch.worker_rows();
  ws->pi.resize(chunks);
  ws->vf.resize(chunks);
  ws->kl_sum.assign(chunks, 0.0);
  ws->err.resize(n);
  ParallelFor(pool, chunks, [&](int c) {
    const int at = c * R;
    const auto inputs = batch.inputs.middleCols(at, R);
    if (known_kl == nullptr) {
      const Eigen::MatrixXd& mean = ac.pi().Forward(inputs, &ws->pi[c]);
      ws->kl_sum[c] =
          GaussianKl(batch.old_mean.middleCols(at, R), batch.old_logstd, mean, ac.logstd()).sum();
    }
    ws->err.segment(at, R) =
        ac.vf().Forward(inputs, &ws->vf[c]).row(0).transpose() - batch.returns.segment(at, R);
  });
  if (known_kl != nullptr) {
    stats->kl = *known_kl;
  } else {
    double kl = 0.0;
    for (int c = 0; c < chunks; ++c) kl += ws->kl_sum[c];
    stats->kl = kl / n;
  }
  const Eigen::VectorXd& err = ws->err;
  stats->value_loss = err.squaredNorm() / n;
  const double var_r = (batch.returns.array() - batch.returns.mean()).square().mean();
  const double var_e = (err.array() - err.mean()).square().mean();
  stats->explained_variance = var_r > 0.0 ? 1.0 - var_e / var_r : 0.0;
}

}  // namespace sb::rl
