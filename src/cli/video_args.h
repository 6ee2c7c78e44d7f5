#pragma once
// The training-video options that `train` and `train-skill` share (app/training_video.h).
#include <string>

#include <CLI/CLI.hpp>

#include "app/training_video.h"

namespace sb::cli {

struct VideoArgs {
  int every = 0;                                          // iterations between videos; 0 = none
  int max_steps = app::TrainingVideoOptions{}.max_steps;  // per video; 0 = the whole episode
};

// `acting`: what acts in the recorded episode, for the help text ("mean actions", ...).
inline void AddVideoOptions(CLI::App* cmd, VideoArgs* args, const std::string& acting) {
  cmd->add_option("--video-every", args->every,
                  "Every K iterations record one evaluation episode (" + acting +
                      ", 320x240) into DIR/videos/iter_NNNNN.mp4 in the background; bare "
                      "--video-every: K = " +
                      std::to_string(app::kDefaultVideoEvery) + "; absent or 0: no videos")
      ->expected(0, 1)
      ->default_str(std::to_string(app::kDefaultVideoEvery));
  cmd->add_option("--video-max-steps", args->max_steps,
                  "Env steps per training video at most (0: the whole episode)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
}

}  // namespace sb::cli
