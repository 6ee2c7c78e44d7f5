// The composite rollout (paper Algorithm 2) on the two-skill point task.
#include <doctest/doctest.h>

#include <cmath>

#include "hrl/composite_rollout.h"
#include "hrl/hrl_evaluate.h"
#include "two_skill_env.h"

namespace sb::hrl {
namespace {

using testing::MakeTwoSkillParts;
using testing::ScriptedPrimitive;

struct Rig {
  CompositeWorkerParts parts = MakeTwoSkillParts();
  std::vector<TransitionPolicy> tps;
  std::vector<ProximityPredictor> pps;
  Rng rng{17};

  explicit Rig(double term_bias, Eigen::Vector2d mean_bias = {0, 0}) {
    Rng init(1);
    for (int p = 0; p < 2; ++p) {
      tps.emplace_back(parts.env->spec(), std::vector<std::string>{"acc", "pos"}, p, 2,
                       TransitionNetworkConfig{}, &init);
      // steer the heads through their biases: term logits (0, term_bias), a tiny sigma
      Eigen::VectorXd theta = tps[p].GetParams();
      const int mean_b = tps[p].trunk().num_params() + 32 * 2;
      const int term_b = tps[p].trunk().num_params() + tps[p].mean_head().num_params() + 32 * 2;
      theta.segment(mean_b, 2) = mean_bias;
      theta[term_b + 1] = term_bias;
      theta.segment(term_b + 2, 2).setConstant(-20.0);  // logstd
      tps[p].SetParams(theta);
      pps.emplace_back(4, ProximityConfig{}, &init);
    }
  }
  std::vector<Primitive*> prims() { return {parts.primitives[0].get(), parts.primitives[1].get()}; }
  CompositeModels models() const { return {{&tps[0], &tps[1]}, {&pps[0], &pps[1]}}; }
};

TEST_CASE("no-tp: the primitives run back to back and the second one fails") {
  Rig rig(0.0);
  CompositeOptions opt;
  opt.method = HrlMethod::kNoTp;
  CompositeController c(rig.parts.env.get(), rig.prims(), CompositeModels{}, opt, &rig.rng);
  CompositeSegment seg;
  c.set_recorder(&seg);
  std::vector<std::string> who;
  const rl::EpisodeRecord r =
      RunCompositeEpisode(&c, 5, [&](const CompositeAnnotation& a, const env::StepResult&) {
        CHECK_FALSE(a.in_transition);
        CHECK(std::isnan(a.proximity));
        who.push_back(a.controller);
      });
  // reach: 4 steps to x = 1; pass: 4 steps to x = 2, where |y| = 0.5 collides
  REQUIRE(who.size() == 8);
  for (int i = 0; i < 4; ++i) CHECK(who[i] == "reach");
  for (int i = 4; i < 8; ++i) CHECK(who[i] == "pass");
  CHECK(r.successes == 0);
  CHECK(r.length == 8);
  CHECK(seg.transitions.empty());
  CHECK(seg.timeline.size() == 8);
  CHECK(seg.env_steps == 8);
  CHECK(static_cast<ScriptedPrimitive*>(rig.parts.primitives[0].get())->resets == 1);
  CHECK(static_cast<ScriptedPrimitive*>(rig.parts.primitives[1].get())->resets == 1);
}

TEST_CASE("a transition that stops at once: one termination entry, no env step, a failure") {
  Rig rig(+30.0);  // P(terminate) ~ 1
  CompositeOptions opt;
  CompositeController c(rig.parts.env.get(), rig.prims(), rig.models(), opt, &rig.rng);
  CompositeSegment seg;
  c.set_recorder(&seg);
  const rl::EpisodeRecord r = RunCompositeEpisode(&c, 5);
  CHECK(r.length == 8);  // the same env steps as no-tp
  // no transition before the first primitive; one before "pass"
  REQUIRE(seg.transitions.size() == 1);
  const TransitionRecord& t = seg.transitions[0];
  CHECK(t.primitive == 1);
  CHECK(t.previous == 0);
  REQUIRE(t.entries.size() == 1);
  CHECK(t.env_steps() == 0);
  CHECK(t.entries[0].terminate == 1);
  CHECK(t.entries[0].decided);
  CHECK_FALSE(t.entries[0].action_taken);
  CHECK(t.resolved);
  CHECK_FALSE(t.success);  // pass collided
  // tp-dense: the single entry is paid P(s_0) with the predictor at collection time
  ProximityPredictor::Workspace ws;
  CHECK(t.entries[0].reward == doctest::Approx(rig.pps[1].Proximity(t.entries[0].obs, &ws)));
  // the timeline: 4 reach steps, the termination entry, 4 pass steps
  REQUIRE(seg.timeline.size() == 9);
  CHECK(seg.timeline[4].transition == 0);
  CHECK(seg.timeline_entry[4] == std::make_pair(0, 0));
  CHECK(seg.timeline[3].transition == -1);
  CHECK(seg.timeline[8].done);
}

TEST_CASE("a transition cut by the episode end: entries are env steps, s_T the final obs") {
  // never stop, walk right: from (1, ~0.5) into the corridor, which collides at x = 2
  Rig rig(-30.0, {1.2, 0.0});  // clipped to 1 by the env
  CompositeOptions opt;
  CompositeController c(rig.parts.env.get(), rig.prims(), rig.models(), opt, &rig.rng);
  CompositeSegment seg;
  c.set_recorder(&seg);
  std::vector<CompositeAnnotation> ann;
  RunCompositeEpisode(
      &c, 5, [&](const CompositeAnnotation& a, const env::StepResult&) { ann.push_back(a); });
  REQUIRE(seg.transitions.size() == 1);
  const TransitionRecord& t = seg.transitions[0];
  CHECK(t.ended_by_episode);
  CHECK(t.entries.size() == 4);  // x 1 -> 2 in 4 steps of 0.25
  CHECK(t.env_steps() == 4);
  CHECK(t.final_obs[0] == doctest::Approx(2.0));
  CHECK_FALSE(t.success);
  for (const TransitionEntry& e : t.entries) {
    CHECK(e.action_taken);
    CHECK(e.terminate == 0);
  }
  CHECK(t.entries.back().done);
  // dense rewards telescope to 2 P(final) - P(s_0)
  double sum = 0.0;
  for (const TransitionEntry& e : t.entries) sum += e.reward;
  CHECK(sum == doctest::Approx(2.0 * t.final_proximity - t.entries[0].proximity));
  // annotations: reach x 4, then the transition towards "pass" with its proximity
  REQUIRE(ann.size() == 8);
  CHECK(ann[3].controller == "reach");
  CHECK(ann[4].controller == "transition -> pass");
  CHECK(ann[4].in_transition);
  CHECK(ann[4].primitive == 1);
  CHECK(ann[4].proximity == doctest::Approx(t.entries[0].proximity));
}

TEST_CASE("a transition forced to stop at its decision limit is not a decision") {
  Rig rig(-30.0, {0.0, 0.0});  // never stops, does not move (sigma ~ 0)
  CompositeOptions opt;
  opt.max_decisions = 5;
  CompositeController c(rig.parts.env.get(), rig.prims(), rig.models(), opt, &rig.rng);
  CompositeSegment seg;
  c.set_recorder(&seg);
  RunCompositeEpisode(&c, 5);
  REQUIRE(seg.transitions.size() == 1);
  const TransitionRecord& t = seg.transitions[0];
  REQUIRE(t.entries.size() == 5);  // 4 env steps and the forced stop
  CHECK(t.env_steps() == 4);
  CHECK(t.entries.back().terminate == 1);
  CHECK_FALSE(t.entries.back().decided);
}

TEST_CASE("evaluation: the success count's mean and std over episodes, transition statistics") {
  Rig rig(+30.0);
  CompositeOptions opt;
  const HrlEvalResult r =
      EvaluateComposite(rig.parts.env.get(), rig.prims(), rig.models(), opt, 7, /*seed=*/3);
  CHECK(r.episodes == 7);
  CHECK(r.successes.size() == 7);
  CHECK(r.mean_successes == 0.0);
  CHECK(r.std_successes == 0.0);
  REQUIRE(r.transitions.size() == 2);
  CHECK(r.transitions[0].transitions == 0);
  CHECK(std::isnan(r.transitions[0].success_rate));
  CHECK(r.transitions[1].transitions == 7);
  CHECK(r.transitions[1].mean_length == 0.0);
  CHECK(r.transitions[1].success_rate == 0.0);
  // the same seed gives the same evaluation
  const HrlEvalResult again =
      EvaluateComposite(rig.parts.env.get(), rig.prims(), rig.models(), opt, 7, 3);
  CHECK(again.successes == r.successes);
  CHECK(again.mean_return == r.mean_return);
}

}  // namespace
}  // namespace sb::hrl
