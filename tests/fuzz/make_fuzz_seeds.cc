// Writes the binary seeds of the fuzz harnesses, in the real file formats and small enough for a
// fuzzer to mutate quickly: a tiny skill checkpoint (rl-trainer, walker-forward), a tiny HRL
// checkpoint (hrl-trainer, walker-hurdle, tp-dense), a skill's config.toml, and an initiation
// set of two short episodes. Usage: make_fuzz_seeds CORPUS_DIR (writes CORPUS_DIR/<harness>/).
#include <filesystem>
#include <iostream>

#include "hrl/initiation_set.h"
#include "integration/tiny_runs.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_fuzz_seeds CORPUS_DIR\n";
    return 2;
  }
  namespace fs = std::filesystem;
  const fs::path out = argv[1];
  const fs::path work = fs::temp_directory_path() / "sb_fuzz_seeds";
  fs::remove_all(work);
  const std::string skills = (work / "skills").string();
  sb::testing::WriteTinySkillsFor(skills, "walker-hurdle");
  {
    // as sb::testing::WriteTinyHrlRun, with small predictors too (96 hidden units make 600 KB)
    const fs::path run = work / "hrl";
    fs::create_directories(run);
    sb::app::HrlRunConfig config{.task = "walker-hurdle",
                                 .skills_dir = skills,
                                 .hrl = sb::testing::TinyHrlConfig("tp-dense")};
    config.hrl.proximity.hidden_size = 8;
    config.hrl.buffer_capacity = 16;
    const sb::env::EnvSpec spec = sb::tasks::FindTask(config.task).spec({});
    const sb::app::LoadedSkills loaded = sb::app::LoadSkillsFor(spec, skills, false);
    sb::hrl::HrlTrainer trainer(
        config.hrl, [&](int) { return sb::app::MakeHrlWorkerParts(config.task, loaded); },
        std::vector<Eigen::MatrixXd>{});
    // why: the seed is a parser input shipped with the repository, so it names no path of this
    // machine (the trainer above already loaded the temporary skills)
    sb::app::HrlRunConfig seed_config = config;
    seed_config.skills_dir = "robots/walker2d/skills";
    sb::WriteFileAtomic((run / sb::hrl::kRunConfigFile).string(),
                        sb::app::FormatHrlRunConfig(seed_config));
    trainer.SaveCheckpoint((run / sb::hrl::kLatestCheckpointFile).string());
  }
  const auto copy = [&](const fs::path& from, const std::string& harness, const std::string& to) {
    fs::create_directories(out / harness);
    fs::copy_file(from, out / harness / to, fs::copy_options::overwrite_existing);
  };
  const fs::path forward = sb::hrl::SkillDir(skills, "walker-forward");
  copy(forward / sb::hrl::kLatestCheckpointFile, "checkpoint", "skill_walker_forward.sbck");
  copy(work / "hrl" / sb::hrl::kLatestCheckpointFile, "checkpoint", "hrl_walker_hurdle.sbck");
  copy(forward / sb::hrl::kRunConfigFile, "config", "skill_config.toml");
  copy(work / "hrl" / sb::hrl::kRunConfigFile, "config", "hrl_config.toml");

  const sb::env::EnvSpec spec = sb::tasks::FindTask("walker-forward").spec({});
  sb::hrl::InitiationSet set = sb::hrl::MakeInitiationSet(spec, 0.0, 0.5);
  for (int episode = 0; episode < 2; ++episode) {
    Eigen::MatrixXd obs(spec.obs_dim, 4 + episode);
    for (int k = 0; k < obs.size(); ++k) obs.data()[k] = 0.25 * k - episode;
    sb::hrl::AddEpisode(obs, &set);
  }
  set.episodes_run = 3;
  fs::create_directories(out / "initiation_set");
  sb::hrl::WriteInitiationSet((out / "initiation_set" / "walker_forward.sbis").string(), set);
  fs::remove_all(work);
  return 0;
}
