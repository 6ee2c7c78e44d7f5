// Writes the checkpoint harness's seeds: a tiny skill checkpoint (rl-trainer, walker-forward) and
// a tiny HRL checkpoint (hrl-trainer, walker-hurdle, tp-dense), in the real file format, small
// enough for a fuzzer to mutate quickly. Usage: make_checkpoint_seeds OUT_DIR
#include <filesystem>
#include <iostream>

#include "integration/tiny_runs.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_checkpoint_seeds OUT_DIR\n";
    return 2;
  }
  namespace fs = std::filesystem;
  const fs::path out = argv[1];
  const fs::path work = fs::temp_directory_path() / "sb_checkpoint_seeds";
  fs::remove_all(work);
  const std::string skills = (work / "skills").string();
  sb::testing::WriteTinySkillsFor(skills, "walker-hurdle");
  sb::testing::WriteTinyHrlRun((work / "hrl").string(), "walker-hurdle", skills, "tp-dense");
  fs::create_directories(out);
  fs::copy_file(fs::path(sb::rl::SkillDir(skills, "walker-forward")) / "latest.sbck",
                out / "skill_walker_forward.sbck", fs::copy_options::overwrite_existing);
  fs::copy_file(work / "hrl" / "latest.sbck", out / "hrl_walker_hurdle.sbck",
                fs::copy_options::overwrite_existing);
  fs::remove_all(work);
  return 0;
}
