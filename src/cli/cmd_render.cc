// skillbridge render: whole episodes of a task as an H.264 MP4 with the controller overlay,
// optionally PNG stills and a contact sheet (src/app/render_episode.h does the work). Untrained
// (--policy zero|random), a trained run (--run DIR: a train-skill run, or an HRL run through its
// composite controller, app/trained_run_driver.h), or --method no-tp from a skills directory.
#include <iostream>

#include "app/render_episode.h"
#include "cli/commands.h"

namespace sb::cli {

void AddRenderCommand(CLI::App& app) {
  auto c = std::make_shared<app::RenderEpisodeConfig>();
  auto* cmd = app.add_subcommand(
      "render", "Render episodes of a task to MP4 (controller, step and success overlay)");
  cmd->add_option("--task", c->task,
                  "Task name (see `skillbridge tasks`); with --run: optional, must be the run's");
  cmd->add_option("--policy", c->policy,
                  "Untrained: zero | random (uniform in the action bounds); default zero");
  cmd->add_option("--reward", c->reward,
                  "Complex tasks, untrained: sparse | dense (default sparse)");
  cmd->add_option("--set", c->sets, "Config override key=value[,key=value] (repeatable)");
  cmd->add_flag("--no-noise", c->no_noise,
                "Start from the model's default pose: no noise, no random pre-steps or forces");
  cmd->add_option("--episodes", c->episodes, "Episodes, one after another in the video")
      ->capture_default_str();
  cmd->add_option("--seed", c->seed, "First episode seed; episode i uses seed + i")
      ->capture_default_str();
  cmd->add_option("--out", c->out, "MP4 file to write (H.264, yuv420p)")->required();
  cmd->add_option("--width", c->width, "Frame width (px, even)")->capture_default_str();
  cmd->add_option("--height", c->height, "Frame height (px, even)")->capture_default_str();
  cmd->add_option("--fps", c->fps,
                  "Video frame rate; one frame every round(1 / (fps * dt)) env steps (at least 1)")
      ->capture_default_str();
  cmd->add_option("--camera", c->camera,
                  "auto | walker | jaco | orbit:dist,azim,elev,lx,ly,lz (m, deg, deg, m, m, m)")
      ->capture_default_str();
  cmd->add_option("--max-steps", c->max_steps, "Steps per episode at most (0: the task's limit)")
      ->capture_default_str();
  cmd->add_option("--png-every", c->png_every,
                  "Also write <out>-ep<E>-step<S>.png every K env steps (0: none)")
      ->capture_default_str();
  cmd->add_option("--contact-sheet", c->contact_sheet,
                  "PNG contact sheet; controller switches are framed in blue");
  cmd->add_option("--sheet-frames", c->sheet_frames, "Thumbnails on the contact sheet")
      ->capture_default_str();
  cmd->add_option("--supersample", c->supersample, "Anti-aliasing factor, 1..4")
      ->capture_default_str();
  cmd->add_option("--crf", c->crf, "x264 quality, 0 (lossless) .. 51")->capture_default_str();
  cmd->add_option("--run", c->run,
                  "Trained run directory: a train-skill run (kind skill) or a `train` run (kind "
                  "hrl, rendered through its composite controller)");
  cmd->add_option("--method", c->method,
                  "The run's method (checked against it): trpo | ppo | tp-dense | tp-sparse | "
                  "tp-task | no-tp; no-tp without --run: the primitives of --skills back to back");
  cmd->add_option("--skills", c->skills,
                  "--method no-tp without --run: skills directory (default robots/<robot>/skills); "
                  "with an hrl run: primitives from this library instead of the run's");
  cmd->add_option("--checkpoint", c->checkpoint,
                  "With --run: checkpoint (default DIR/latest.sbck)");
  cmd->add_flag("--sampled", c->sampled,
                "Trained runs: sample actions (skill) or transitions (hrl) instead of the mean "
                "and the argmax termination");
  cmd->callback([c] { app::RenderEpisodes(*c, &std::cout); });
}

}  // namespace sb::cli
