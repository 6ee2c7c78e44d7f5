#pragma once
// N environments of one task stepped together on a fixed pool of threads, with batches laid out
// row-major in caller-owned buffers (the Python side hands numpy arrays' memory). Autoreset
// follows Gymnasium's vector API default (AutoresetMode.NEXT_STEP): the step after a sub-env's
// episode ended ignores its action, resets it (unseeded: the next seed of its own stream, see
// env_handle.h) and returns the new episode's first observation with reward 0, terminated and
// truncated false.
//
// Determinism: sub-env i owns its env and seed stream, and writes only row i of each output, so
// the batches are the same bits for every thread count, whichever thread takes which sub-env.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "env_handle.h"
#include "rl/parallel_for.h"

namespace sb::py {

// When a sub-env whose episode ended is reset (Gymnasium's gymnasium.vector.AutoresetMode).
enum class AutoresetMode {
  kNextStep,  // on the next step, which ignores its action (Gymnasium's default)
  kSameStep,  // within the step that ended it; the ended episode's last obs goes to final_obs
};

// Row-major output buffers of one Step (n = num_envs rows each); all required but final_obs,
// which only kSameStep writes (and then requires).
struct VecStepOut {
  double* obs = nullptr;       // n x obs_dim
  double* reward = nullptr;    // n
  bool* terminated = nullptr;  // n
  bool* truncated = nullptr;   // n
  bool* success = nullptr;     // n
  bool* diverged = nullptr;    // n: info.physics_diverged
  // n: kNextStep: this step was an autoreset (the action was ignored, the other outputs are the
  // reset's: reward 0, flags false); kSameStep: the episode ended and the sub-env was reset (obs
  // is the new episode's first; reward, flags and terms are the ended step's)
  bool* reset = nullptr;
  double* terms = nullptr;      // n x num_terms, reward_term_names() order
  double* final_obs = nullptr;  // n x obs_dim, kSameStep: rows of the reset sub-envs only
};

class VecEnv {
 public:
  VecEnv(const std::string& task, int num_envs, int num_threads, const MakeOptions& options,
         AutoresetMode mode = AutoresetMode::kNextStep);

  int num_envs() const { return static_cast<int>(envs_.size()); }
  int num_threads() const { return pool_ ? pool_->num_threads() : 1; }
  AutoresetMode autoreset_mode() const { return mode_; }
  const env::EnvSpec& spec() const { return envs_.front()->spec(); }
  const std::vector<std::string>& reward_term_names() const { return term_names_; }

  // Resets every sub-env; seeds has one entry per sub-env (nullopt: its own stream's next seed).
  // Writes the n x obs_dim first observations.
  void Reset(const std::vector<std::optional<uint64_t>>& seeds, double* obs);
  // One step of every sub-env with actions (n x act_dim, row-major). Throws InputError before
  // any sub-env moves when an action is not finite, or when closed or never reset.
  void Step(const double* actions, const VecStepOut& out);
  void Close();
  bool closed() const { return closed_; }
  uint64_t episode_seed(int i) const { return envs_[i]->episode_seed(); }

 private:
  void CheckOpen(const char* what) const;
  // step_env(i) for every sub-env, on the pool's threads (the caller's included).
  template <class F>
  void ForEachEnv(F&& step_env);

  std::vector<std::unique_ptr<EnvHandle>> envs_;
  std::vector<std::string> term_names_;
  AutoresetMode mode_;
  std::unique_ptr<rl::WorkerPool> pool_;  // null for one thread
  std::vector<Eigen::VectorXd> action_;   // per sub-env, reused
  bool started_ = false, closed_ = false;
};

}  // namespace sb::py
