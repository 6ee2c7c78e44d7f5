#include "cli/eval_hrl.h"

#include <cmath>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "common/paths.h"
#include "hrl/hrl_evaluate.h"
#include "hrl/skill_library.h"

namespace sb::cli {
namespace {

nlohmann::json NumberOrNull(double x) { return std::isfinite(x) ? nlohmann::json(x) : nullptr; }

}  // namespace

void EvaluateHrlRun(const HrlEvalArgs& args) {
  auto rig = LoadHrlEpisodeRig(args.run_dir, args.checkpoint, args.seed, {}, args.skills_dir);
  rig->options.deterministic_transitions = args.deterministic;
  std::vector<hrl::Primitive*> prims;
  for (auto& p : rig->parts.primitives) prims.push_back(p.get());
  const hrl::HrlEvalResult r = hrl::EvaluateComposite(
      rig->parts.env.get(), prims, rig->models.models(), rig->options, args.episodes, args.seed);
  const std::string checkpoint =
      args.checkpoint.empty() ? args.run_dir + "/" + hrl::kLatestCheckpointFile : args.checkpoint;
  const std::string& task = rig->parts.env->spec().task;
  const std::string method = rig->models.config.method;
  if (args.json) {
    nlohmann::json prims_json = nlohmann::json::array();
    for (const hrl::TransitionEvalStats& t : r.transitions)
      prims_json.push_back({{"primitive", t.primitive},
                            {"transitions", t.transitions},
                            {"success_rate", NumberOrNull(t.success_rate)},
                            {"mean_length", NumberOrNull(t.mean_length)},
                            {"std_length", NumberOrNull(t.std_length)},
                            {"forced_share", NumberOrNull(t.forced_share)},
                            {"mean_final_proximity", NumberOrNull(t.mean_final_proximity)}});
    std::cout << nlohmann::json{{"task", task},
                                {"method", method},
                                {"checkpoint", checkpoint},
                                {"episodes", r.episodes},
                                {"seed", args.seed},
                                {"deterministic_transitions", args.deterministic},
                                {"skills", ToStoredPath(rig->skills_dir)},
                                {"mean_successes", r.mean_successes},
                                {"std_successes", r.std_successes},
                                {"successes", r.successes},
                                {"mean_return", r.mean_return},
                                {"mean_length", r.mean_length},
                                {"physics_diverged_steps", r.physics_diverged},
                                {"transitions", prims_json}}
                     .dump()
              << "\n";
    return;
  }
  std::cout << "eval: task " << task << ", method " << method << ", " << checkpoint << ", "
            << r.episodes << " episodes, seed " << args.seed << ", transitions "
            << (args.deterministic ? "deterministic" : "sampled") << ", primitives deterministic"
            << (args.skills_dir.empty() ? "" : " from " + ToStoredPath(rig->skills_dir)) << "\n"
            << std::fixed << std::setprecision(2) << "  success count     " << r.mean_successes
            << " +- " << r.std_successes << "\n"
            << "  episode length    " << std::setprecision(1) << r.mean_length << "\n";
  for (const hrl::TransitionEvalStats& t : r.transitions) {
    std::cout << "  transition -> " << std::left << std::setw(18) << t.primitive << std::right
              << t.transitions << " runs";
    if (t.transitions > 0)
      std::cout << std::setprecision(2) << ", success " << t.success_rate << ", length "
                << std::setprecision(1) << t.mean_length << " +- " << t.std_length
                << ", forced stops " << std::setprecision(2) << t.forced_share
                << (std::isfinite(t.mean_final_proximity)
                        ? ", final P " + std::to_string(t.mean_final_proximity).substr(0, 5)
                        : std::string());
    std::cout << "\n";
  }
  if (r.physics_diverged > 0)
    std::cout << "  physics diverged  " << r.physics_diverged << " steps\n";
}

}  // namespace sb::cli
