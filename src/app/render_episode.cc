#include "app/render_episode.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <ostream>

#include "app/camera_arg.h"
#include "app/sheet_collector.h"
#include "app/trained_run_driver.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "render/ffmpeg_encoder.h"
#include "render/scene_renderer.h"
#include "render/video_writer.h"
#include "tasks/registry.h"
#include "tasks/task_options.h"

namespace sb::app {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void CheckPositive(const char* option, int value) {
  if (value < 1)
    throw InputError(std::string(option) + ": value " + std::to_string(value) + ": must be >= 1");
}

// "<out without .mp4>-ep<e>-step<sssss>.png"
std::string PngPath(const std::string& out, int episode, int step) {
  char suffix[64];
  std::snprintf(suffix, sizeof(suffix), "-ep%d-step%05d.png", episode, step);
  return out.substr(0, out.size() - 4) + suffix;
}

render::VideoOptions MakeVideoOptions(const RenderEpisodeConfig& c) {
  return {.path = c.out,
          .width = c.width,
          .height = c.height,
          .fps = c.fps,
          .crf = c.crf,
          .ffmpeg = c.ffmpeg};
}

const char* EndName(const env::StepResult& r) {
  if (r.info.physics_diverged) return "diverged";
  return r.terminated ? "terminated" : "truncated";
}

}  // namespace

int StepsPerFrame(double fps, double dt) {
  SB_CHECK(fps > 0 && dt > 0, "fps " << fps << ", dt " << dt);
  return std::max(1, static_cast<int>(std::lround(1.0 / (fps * dt))));
}

namespace {

bool RendersTrainedRun(const RenderEpisodeConfig& c) { return !c.run.empty() || !c.method.empty(); }

TrainedRunArgs TrainedRunArgsOf(const RenderEpisodeConfig& c) {
  return {.run = c.run,
          .method = c.method,
          .task = c.task,
          .skills = c.skills,
          .checkpoint = c.checkpoint,
          .sampled = c.sampled,
          .no_noise = c.no_noise};
}

FixedPolicy PolicyOf(const RenderEpisodeConfig& c) {
  return ParseFixedPolicy(c.policy.empty() ? "zero" : c.policy);
}

tasks::TaskOptions FixedTaskOptions(const RenderEpisodeConfig& c) {
  return tasks::MakeTaskOptions(c.reward.empty() ? "sparse" : c.reward, c.sets, c.no_noise);
}

}  // namespace

void CheckDriverConfig(const RenderEpisodeConfig& c) {
  if (RendersTrainedRun(c)) {
    const std::string what = c.run.empty() ? "--method " + c.method : "--run " + c.run;
    if (!c.policy.empty())
      throw InputError("--policy: value '" + c.policy + "': " + what +
                       " renders trained policies; --policy is for untrained runs");
    if (!c.reward.empty())
      throw InputError("--reward: value '" + c.reward + "': " + what +
                       " uses the run's reward (its config.toml; HRL runs: sparse)");
    if (!c.sets.empty())
      throw InputError("--set: value '" + c.sets.front() + "': " + what +
                       " uses the run's task configuration (its config.toml)");
    ResolveTrainedRun(TrainedRunArgsOf(c));
    return;
  }
  if (!c.skills.empty())
    throw InputError("--skills: value '" + c.skills + "': needs --method no-tp");
  if (!c.checkpoint.empty())
    throw InputError("--checkpoint: value '" + c.checkpoint + "': needs --run DIR");
  if (c.sampled) throw InputError("--sampled: needs --run DIR (a trained policy)");
  if (c.task.empty()) throw InputError("--task: missing (or pass --run DIR, a trained run)");
  PolicyOf(c);
  const tasks::TaskEntry& entry = tasks::FindTask(c.task);  // "unknown task (closest: ...)"
  entry.spec(FixedTaskOptions(c));  // rejects unknown --set keys and bad values
}

std::string RenderedTask(const RenderEpisodeConfig& c) {
  return RendersTrainedRun(c) ? ResolveTrainedRun(TrainedRunArgsOf(c)).task : c.task;
}

void CheckOutputConfig(const RenderEpisodeConfig& c, const std::string& robot) {
  CheckPositive("--episodes", c.episodes);
  if (c.max_steps < 0)
    throw InputError("--max-steps: value " + std::to_string(c.max_steps) +
                     ": must be >= 0 (0: the task's limit)");
  if (c.png_every < 0)
    throw InputError("--png-every: value " + std::to_string(c.png_every) +
                     ": must be >= 0 (0: no PNGs)");
  CheckPositive("--sheet-frames", c.sheet_frames);
  if (c.supersample < 1 || c.supersample > 4)
    throw InputError("--supersample: value " + std::to_string(c.supersample) +
                     ": must be in [1, 4]");
  for (const auto& [name, value] : {std::pair{"--width", c.width}, {"--height", c.height}})
    if (value < 2 || value > 8192 || value % 2 != 0)
      throw InputError(std::string(name) + ": value " + std::to_string(value) +
                       ": must be even and in [2, 8192] (H.264 yuv420p)");
  const render::OrbitCamera orbit = ParseCameraArg(c.camera, robot);
  render::CheckCamera(render::ToCamera(orbit));
  if (c.out.empty()) throw InputError("--out: missing (an .mp4 file to write)");
  if (!EndsWith(c.out, ".mp4")) throw InputError("--out: value '" + c.out + "': must end in .mp4");
  render::CheckVideoOptions(MakeVideoOptions(c));  // fps, crf, sizes
  if (render::FindProgram(c.ffmpeg).empty())
    throw InputError(c.ffmpeg + " not found on PATH: install the Debian package ffmpeg");
  CheckWritable(c.out);
  if (!c.contact_sheet.empty()) {
    if (!EndsWith(c.contact_sheet, ".png"))
      throw InputError("--contact-sheet: value '" + c.contact_sheet + "': must end in .png");
    CheckWritable(c.contact_sheet);
  }
}

void CheckRenderConfig(const RenderEpisodeConfig& c) {
  CheckDriverConfig(c);
  CheckOutputConfig(c, tasks::FindTask(RenderedTask(c)).robot);
}

std::unique_ptr<EpisodeDriver> MakeEpisodeDriver(const RenderEpisodeConfig& c) {
  if (RendersTrainedRun(c)) return MakeTrainedRunDriver(TrainedRunArgsOf(c));
  return std::make_unique<FixedPolicyDriver>(tasks::MakeTask(c.task, FixedTaskOptions(c)),
                                             PolicyOf(c));
}

render::OverlayState MakeFrameOverlay(const StepAnnotation& annotation, int step, int successes,
                                      const std::string& task, int episode, uint64_t seed) {
  render::OverlayState overlay =
      render::MakeStatusOverlay(annotation.controller, annotation.in_transition, step, successes);
  overlay.lines.push_back(task + "  ep " + std::to_string(episode) + "  seed " +
                          std::to_string(seed));
  if (annotation.proximity)
    overlay.proximity = render::ProximityBar{"proximity", *annotation.proximity};
  return overlay;
}

RenderSummary RenderEpisodes(const RenderEpisodeConfig& c, std::ostream* log) {
  CheckRenderConfig(c);
  const std::unique_ptr<EpisodeDriver> driver = MakeEpisodeDriver(c);
  return RenderEpisodes(c, driver.get(), log);
}

RenderSummary RenderEpisodes(const RenderEpisodeConfig& c, EpisodeDriver* driver,
                             std::ostream* log) {
  SB_CHECK(driver != nullptr, "RenderEpisodes needs a driver");
  const env::EnvSpec& spec = driver->spec();
  CheckOutputConfig(c, spec.robot);
  const render::OrbitCamera orbit = ParseCameraArg(c.camera, spec.robot);

  RenderSummary summary;
  summary.out = c.out;
  summary.fps = c.fps;
  summary.dt = spec.dt;
  summary.steps_per_frame = StepsPerFrame(c.fps, spec.dt);
  const int stride = summary.steps_per_frame;

  render::RenderOptions render_options;
  render_options.width = c.width;
  render_options.height = c.height;
  render_options.supersample = c.supersample;
  render::Renderer renderer(render_options);

  std::optional<SheetCollector> sheet;
  if (!c.contact_sheet.empty()) sheet.emplace(SheetCollectorOptions{.slots = c.sheet_frames});

  std::vector<physics::VisualInstance> scene;
  render::Image frame;
  std::unique_ptr<render::VideoWriter> video;  // started after the first reset
  if (log)
    *log << "render: task " << spec.task << " v" << spec.version << ", " << driver->description()
         << ", " << c.episodes << " episode(s) from seed " << c.seed << ", " << c.width << "x"
         << c.height << " at " << c.fps << " fps, one frame every " << stride << " step(s) of "
         << spec.dt << " s (" << std::setprecision(3) << c.fps * stride * spec.dt
         << "x real time)\n";

  for (int ep = 0; ep < c.episodes; ++ep) {
    EpisodeRecord record;
    record.seed = c.seed + static_cast<uint64_t>(ep);
    driver->Reset(record.seed);
    StepAnnotation previous = driver->annotation();
    record.controllers.push_back(previous.in_transition
                                     ? render::ControllerCaption(previous.controller, true)
                                     : previous.controller);
    if (!video) {
      driver->simulation().CollectVisuals(&scene);
      renderer.Preload(scene);  // a bad mesh fails here, before ffmpeg starts
      video = std::make_unique<render::VideoWriter>(MakeVideoOptions(c));
    }
    const int limit = c.max_steps > 0 ? c.max_steps : spec.max_episode_steps;
    int step = 0;
    bool over = false;
    while (true) {
      // the frame of the state after `step` steps, labelled with who acts from it
      const StepAnnotation& annotation = driver->annotation();
      const bool switched = step > 0 && !(annotation.controller == previous.controller &&
                                          annotation.in_transition == previous.in_transition);
      if (switched) {
        record.switch_steps.push_back(step);
        record.controllers.push_back(annotation.in_transition
                                         ? render::ControllerCaption(annotation.controller, true)
                                         : annotation.controller);
      }
      const bool want_video = step % stride == 0 || over;
      const bool want_png = c.png_every > 0 && step % c.png_every == 0;
      const bool want_sheet = sheet && (want_video || switched);
      if (want_video || want_png || want_sheet) {
        driver->simulation().CollectVisuals(&scene);
        const render::Camera camera = render::ResolveCamera(orbit, scene);
        const render::OverlayState overlay =
            MakeFrameOverlay(annotation, step, record.successes, spec.task, ep, record.seed);
        renderer.RenderInto(scene, camera, &overlay, &frame);
        if (want_png) {
          summary.pngs.push_back(PngPath(c.out, ep, step));
          render::WritePng(summary.pngs.back(), frame);
        }
        if (want_sheet) {
          std::string label = "ep" + std::to_string(ep) + " s" + std::to_string(step) + " ";
          // a switch names both sides; "tp:x" is the transition heading for x
          const auto brief = [](const StepAnnotation& a) {
            return (a.in_transition ? "tp:" : "") + a.controller;
          };
          label += switched
                       ? brief(previous) + ">" + brief(annotation)
                       : render::ControllerCaption(annotation.controller, annotation.in_transition);
          sheet->Add(frame, std::move(label), switched);
        }
        if (want_video) {
          video->Push(frame);
          ++record.frames;
        }
      }
      previous = annotation;
      if (over) break;
      if (c.cancelled && c.cancelled()) throw RenderCancelled();  // the writers discard
      const env::StepResult r = driver->Step();
      ++step;
      record.episode_return += r.reward;
      record.successes += r.info.success ? 1 : 0;
      if (r.terminated || r.truncated) {
        record.end = EndName(r);
        over = true;
      } else if (step >= limit) {
        record.end = "max-steps";
        over = true;
      }
    }
    record.steps = step;
    summary.frames += record.frames;
    if (log) {
      *log << "episode " << ep << " seed " << record.seed << ": " << record.steps
           << " steps, return " << std::fixed << std::setprecision(3) << record.episode_return
           << std::defaultfloat << ", successes " << record.successes << ", " << record.end << ", "
           << record.frames << " frames; controllers";
      for (size_t i = 0; i < record.controllers.size(); ++i)
        *log << (i == 0 ? " " : " > ") << record.controllers[i]
             << (i == 0 ? "" : " @" + std::to_string(record.switch_steps[i - 1]));
      *log << "\n";
    }
    summary.episodes.push_back(std::move(record));
  }
  video->Close();
  if (sheet) {
    render::WritePng(c.contact_sheet, sheet->Build());
    summary.contact_sheet = c.contact_sheet;
  }
  if (log) {
    *log << "wrote " << c.out << ": " << summary.frames << " frames, " << c.width << "x" << c.height
         << ", " << c.fps << " fps";
    if (!summary.pngs.empty()) *log << "; " << summary.pngs.size() << " PNG(s)";
    if (sheet) *log << "; contact sheet " << c.contact_sheet;
    *log << "\n";
  }
  return summary;
}

}  // namespace sb::app
