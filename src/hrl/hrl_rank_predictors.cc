// HrlTrainer::TrainPredictorsOnRanks: the proximity predictors' update when the run spans ranks
// (docs/distributed.md). Each rank keeps its own replay buffers, so it draws its own batches and
// computes its own gradient; per Adam step the ranks exchange their gradients (one all-gather
// for all K predictors), sum them in rank order and divide by the number of ranks that could
// sample, and every rank takes the same Adam step. This is the reference's MpiAdam (sum / W),
// except that a rank whose buffers cannot sample yet contributes nothing instead of a zero
// gradient that would dilute the others' (in one process the pooled buffers never dilute).
#include <chrono>
#include <cstdint>
#include <cstring>

#include "common/error.h"
#include "hrl/hrl_trainer.h"

namespace sb::hrl {

namespace {

void AppendDoubles(const double* v, size_t n, std::string* out) {
  out->append(reinterpret_cast<const char*>(v), n * sizeof(double));
}

// Adds the n doubles at bytes[at] to *sum (in place, in index order).
void AddDoubles(const std::string& bytes, size_t at, Eigen::Ref<Eigen::VectorXd> sum) {
  const size_t n = static_cast<size_t>(sum.size());
  SB_CHECK(at + n * sizeof(double) <= bytes.size(), "a rank's predictor gradients end early");
  Eigen::VectorXd v(sum.size());
  std::memcpy(v.data(), bytes.data() + at, n * sizeof(double));
  sum += v;
}

}  // namespace

double HrlTrainer::TrainPredictorsOnRanks(const std::vector<PrimitiveBatch>& batches,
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

  // which ranks can sample each predictor's buffers, and the run's buffer rows (summed)
  std::string mine;
  for (int p = 0; p < K; ++p) {
    const int64_t row[3] = {buffers_[p].CanSample() ? 1 : 0, buffers_[p].success().size(),
                            buffers_[p].failure().size()};
    mine.append(reinterpret_cast<const char*>(row), sizeof(row));
  }
  const std::vector<std::string> status = gather(mine);
  const int ranks = static_cast<int>(status.size());
  std::vector<std::vector<bool>> can(ranks, std::vector<bool>(K));
  std::vector<int> contributors(K, 0);
  for (int p = 0; p < K; ++p) {
    PrimitiveIterationStats& ps = stats->primitives[p];
    ps.success_buffer = ps.failure_buffer = 0;
    ps.initiation_set = buffers_[p].initiation().size();  // the same set on every rank
    for (int r = 0; r < ranks; ++r) {
      SB_CHECK(status[r].size() == K * 3 * sizeof(int64_t), "rank " << r << "'s buffer status");
      int64_t row[3];
      std::memcpy(row, status[r].data() + p * sizeof(row), sizeof(row));
      can[r][p] = row[0] != 0;
      contributors[p] += can[r][p] ? 1 : 0;
      ps.success_buffer += row[1];
      ps.failure_buffer += row[2];
    }
  }
  if (config_.proximity.steps == 0) return comm_s;

  // per predictor: its parameters, tensors, this rank's gradient and the step's loss terms
  const int me = comm().rank();
  const int n = config_.proximity.batch_size * local_workers();
  std::vector<Eigen::VectorXd> theta(K), grad(K);
  std::vector<std::vector<rl::ParamSegment>> tensors(K);
  std::vector<ProximityLossTerms> terms(K);
  std::vector<ProximityPredictor::Workspace> ws(K);
  std::vector<double> loss(K, 0.0), f_success(K, 0.0), f_failure(K, 0.0);
  std::vector<size_t> size(K);  // one predictor's bytes in a rank's message
  for (int p = 0; p < K; ++p) {
    theta[p] = predictors_[p].net().params();
    tensors[p] = predictors_[p].net().Tensors();
    size[p] = (static_cast<size_t>(theta[p].size()) + 3) * sizeof(double);
  }
  Eigen::VectorXd g;
  for (int s = 0; s < config_.proximity.steps; ++s) {
    rl::ParallelFor(pool_.get(), K, [&](int p) {
      if (!can[me][p]) return;
      Eigen::MatrixXd Xs, Xf;
      Eigen::VectorXd v;
      buffers_[p].SampleFailure(n, &predictor_rngs_[p], &Xf);
      buffers_[p].SampleSuccess(n, &predictor_rngs_[p], &Xs, &v);
      terms[p] = ProximityLoss(predictors_[p], Xs, v, Xf, &ws[p], &grad[p]);
    });
    mine.clear();
    for (int p = 0; p < K; ++p) {
      if (!can[me][p]) continue;
      AppendDoubles(grad[p].data(), static_cast<size_t>(grad[p].size()), &mine);
      const double t[3] = {terms[p].total, terms[p].mean_f_success, terms[p].mean_f_failure};
      AppendDoubles(t, 3, &mine);
    }
    const std::vector<std::string> all = gather(mine);
    for (int p = 0; p < K; ++p) {
      if (contributors[p] == 0) continue;
      g.setZero(theta[p].size());
      Eigen::Vector3d t = Eigen::Vector3d::Zero();
      for (int r = 0; r < ranks; ++r) {  // rank order: the same sum on every rank
        if (!can[r][p]) continue;
        size_t at = 0;
        for (int q = 0; q < p; ++q) at += can[r][q] ? size[q] : 0;
        AddDoubles(all[r], at, g);
        AddDoubles(all[r], at + theta[p].size() * sizeof(double), t);
      }
      g /= contributors[p];
      t /= contributors[p];
      predictor_adam_[p].Step(g, config_.proximity.learning_rate, tensors[p], theta[p]);
      predictors_[p].mutable_net().SetParams(theta[p]);
      loss[p] += t[0];
      f_success[p] += t[1];
      f_failure[p] += t[2];
    }
  }
  const double steps_done = config_.proximity.steps;
  for (int p = 0; p < K; ++p) {
    if (contributors[p] == 0) continue;
    PrimitiveIterationStats& ps = stats->primitives[p];
    ps.predictor_loss = loss[p] / steps_done;
    ps.mean_p_success = f_success[p] / steps_done;
    ps.mean_p_failure = f_failure[p] / steps_done;
  }
  return comm_s;
}

}  // namespace sb::hrl
