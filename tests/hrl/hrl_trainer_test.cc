// The method end to end on the two-skill point task: tp-dense learns to bridge the two scripted
// primitives, no-tp cannot; reproducibility for a given (seed, W) and exact resume.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "hrl/hrl_evaluate.h"
#include "hrl/hrl_trainer.h"
#include "support/small_run.h"
#include "two_skill_env.h"

namespace sb::hrl {
namespace {

using testing::MakeTwoSkillParts;
using testing::PassInitiationSet;

// Small iterations for a fast test; the method's settings otherwise, except a higher learning
// rate for the transition policy and fewer predictor steps.
HrlConfig SmallConfig(const std::string& method, int workers) {
  HrlConfig c = sb::testing::SmallRun<HrlConfig>(
      {.seed = 5, .num_workers = workers, .steps_per_worker = 600, .max_iters = 100});
  c.method = method;
  c.ppo.learning_rate = 1e-3;
  c.proximity.steps = 100;
  c.proximity.learning_rate = 1e-3;
  c.buffer_capacity = 20000;
  return c;
}

std::vector<Eigen::MatrixXd> InitSets() {
  return {Eigen::MatrixXd(4, 0), PassInitiationSet(500, 77)};
}

HrlEvalResult Eval(const CompositeModels& models, HrlMethod method, int episodes = 50) {
  CompositeWorkerParts parts = MakeTwoSkillParts();
  CompositeOptions opt;
  opt.method = method;
  return EvaluateComposite(parts.env.get(), {parts.primitives[0].get(), parts.primitives[1].get()},
                           models, opt, episodes, /*seed=*/99);
}

TEST_CASE("tp-dense bridges primitives whose initiation sets do not meet; no-tp does not") {
  const HrlEvalResult no_tp = Eval(CompositeModels{}, HrlMethod::kNoTp);
  CHECK(no_tp.mean_successes == 0.0);

  HrlTrainer trainer(
      SmallConfig("tp-dense", 1), [](int) { return MakeTwoSkillParts(); }, InitSets());
  const HrlEvalResult before = Eval(trainer.models(), HrlMethod::kTpDense);
  int iterations = 0;
  HrlEvalResult after;
  // a bounded number of iterations: evaluate every 5
  while (iterations < 60) {
    for (int i = 0; i < 5; ++i) trainer.RunIteration();
    iterations += 5;
    after = Eval(trainer.models(), HrlMethod::kTpDense);
    if (after.mean_successes >= 0.8) break;
  }
  MESSAGE("tp-dense: success " << before.mean_successes << " before, " << after.mean_successes
                               << " after " << iterations << " iterations; transition length "
                               << after.transitions[1].mean_length);
  CHECK(before.mean_successes < 0.3);
  CHECK(after.mean_successes >= 0.8);
  CHECK(after.transitions[1].success_rate >= 0.8);
}

TEST_CASE("hrl trainer: reproducible for a given (seed, W), and resume continues bit for bit") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("sb_hrl_resume_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto factory = [](int) { return MakeTwoSkillParts(); };
  HrlConfig cfg = SmallConfig("tp-dense", 2);
  cfg.steps_per_worker = 200;
  cfg.proximity.steps = 20;
  cfg.max_iters = 4;

  HrlTrainer a(cfg, factory, InitSets());
  HrlTrainer b(cfg, factory, InitSets());
  for (int i = 0; i < 2; ++i) {
    a.RunIteration();
    b.RunIteration();
  }
  CHECK(a.transitions()[1].GetParams() == b.transitions()[1].GetParams());
  CHECK(a.predictors()[1].net().params() == b.predictors()[1].net().params());
  fs::create_directories(dir);
  a.SaveCheckpoint((dir / "x.sbck").string());
  const HrlIterationStats sa = a.RunIteration();
  a.RunIteration();

  HrlTrainer c(cfg, factory, InitSets());
  c.LoadCheckpoint((dir / "x.sbck").string());
  CHECK(c.iteration() == 2);
  CHECK(c.buffers()[1].failure().size() == b.buffers()[1].failure().size());
  const HrlIterationStats sc = c.RunIteration();
  c.RunIteration();
  CHECK(sc.env_steps == sa.env_steps);
  CHECK(sc.mean_successes == sa.mean_successes);
  CHECK(c.transitions()[1].GetParams() == a.transitions()[1].GetParams());
  CHECK(c.predictors()[1].net().params() == a.predictors()[1].net().params());
  CHECK(c.buffers()[1].success().data() == a.buffers()[1].success().data());

  // without buffers the checkpoint is smaller and resumes with empty buffers
  HrlConfig nb = cfg;
  nb.buffers_in_checkpoint = false;
  HrlTrainer d(nb, factory, InitSets());
  d.RunIteration();
  d.SaveCheckpoint((dir / "nb.sbck").string());
  HrlTrainer e(nb, factory, InitSets());
  e.LoadCheckpoint((dir / "nb.sbck").string());
  CHECK(e.iteration() == 1);
  CHECK(e.buffers()[1].failure().size() == 0);
  CHECK(fs::file_size(dir / "nb.sbck") < fs::file_size(dir / "x.sbck"));

  // another W or method is refused, naming the field
  HrlConfig other = cfg;
  other.num_workers = 1;
  HrlTrainer f(other, factory, InitSets());
  CHECK_THROWS_WITH_AS(f.LoadCheckpoint((dir / "x.sbck").string()),
                       doctest::Contains("num_workers"), InputError);
  HrlConfig sparse = cfg;
  sparse.method = "tp-sparse";
  HrlTrainer g(sparse, factory, InitSets());
  CHECK_THROWS_WITH_AS(g.LoadCheckpoint((dir / "x.sbck").string()), doctest::Contains("method"),
                       InputError);
  // and so is another initiation set
  HrlTrainer h(cfg, factory, {Eigen::MatrixXd(4, 0), PassInitiationSet(400, 1)});
  CHECK_THROWS_WITH_AS(h.LoadCheckpoint((dir / "x.sbck").string()), doctest::Contains("initiation"),
                       InputError);
  // the models alone, for evaluation
  const HrlModelSet models =
      LoadHrlModels((dir / "x.sbck").string(), a.spec(), a.primitive_specs());
  CHECK(models.config.method == "tp-dense");
  CHECK(models.transitions.size() == 2);
  CHECK(models.predictors.size() == 2);
  CHECK(IsHrlCheckpoint((dir / "x.sbck").string()));

  // Run: progress.csv, numbered checkpoints without buffers, latest.sbck with them
  HrlConfig rc = cfg;
  rc.save_every = 1;
  HrlTrainer r(rc, factory, InitSets());
  int seen = 0;
  CHECK(r.Run({.out_dir = (dir / "run").string(),
               .on_iteration = [&](const HrlIterationStats&) { ++seen; },
               .max_iterations = 2}) == 2);
  CHECK(seen == 2);
  CHECK(fs::file_size(dir / "run" / "checkpoint_00002.sbck") <
        fs::file_size(dir / "run" / "latest.sbck"));
  HrlTrainer rr(rc, factory, InitSets());
  rr.LoadCheckpoint((dir / "run" / "latest.sbck").string());
  CHECK(rr.buffers()[1].failure().size() == r.buffers()[1].failure().size());
  std::ifstream csv(dir / "run" / "progress.csv");
  std::string header, line;
  std::getline(csv, header);
  CHECK(header.find("pass/proximity_reward") != std::string::npos);
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  CHECK(lines == 2);
  fs::remove_all(dir);
}

TEST_CASE("tp-task and tp-sparse train; tp-task has no predictors or buffers") {
  const auto factory = [](int) { return MakeTwoSkillParts(); };
  HrlConfig cfg = SmallConfig("tp-task", 1);
  cfg.steps_per_worker = 200;
  HrlTrainer t(cfg, factory, InitSets());
  CHECK(t.predictors().empty());
  const HrlIterationStats s = t.RunIteration();
  CHECK(s.primitives[1].transitions > 0);
  CHECK(std::isnan(s.primitives[1].predictor_loss));
  cfg.method = "tp-sparse";
  HrlTrainer sp(cfg, factory, InitSets());
  const HrlIterationStats ss = sp.RunIteration();
  CHECK(ss.primitives[1].failure_buffer > 0);
  CHECK(std::isfinite(ss.primitives[1].predictor_loss));
  CHECK(ss.primitives[1].initiation_set == 500);
}

}  // namespace
}  // namespace sb::hrl
