// skillbridge bench render: frames per second of the renderer on a task's scene (after a reset),
// one rendering thread, with and without MP4 encoding (render/render_bench.h does the timing).
#include <cstdlib>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/camera_arg.h"
#include "cli/commands.h"
#include "common/error.h"
#include "common/paths.h"
#include "physics/simulation.h"
#include "physics/urdf_loader.h"
#include "render/render_bench.h"
#include "tasks/registry.h"

namespace sb::cli {
namespace {

struct BenchRenderArgs {
  std::vector<std::string> tasks;  // empty: walker-forward and jaco-pick
  render::RenderBenchOptions options;
  bool no_encode = false;
  bool json = false;
};

struct BenchScene {
  std::string name;  // what the table shows
  std::string note;  // empty, or why the scene is a stand-in
  std::vector<physics::VisualInstance> visuals;
  render::OrbitCamera camera;
};

bool Registered(const std::string& task) {
  for (const auto& entry : tasks::TaskTable())
    if (entry.name == task) return true;
  return false;
}

// The scene of a task right after Reset(0) with no noise.
BenchScene TaskScene(const std::string& name) {
  tasks::TaskOptions options;
  options.randomize = false;
  auto env = tasks::MakeTask(name, options);
  env->Reset(0);
  const auto* task = dynamic_cast<const tasks::SimulatedTask*>(env.get());
  if (task == nullptr)
    throw InputError("--task: value '" + name + "': has no simulation to render");
  BenchScene scene{name, "", {}, app::ParseCameraArg("auto", env->spec().robot)};
  task->simulation().CollectVisuals(&scene.visuals);
  return scene;
}

// Until the Jaco tasks land: the arm at qpos = 0, a floor and jaco_pick.xml's 0.06 m red box.
BenchScene JacoStandIn() {
  physics::Simulation sim;
  sim.AddRobot(physics::LoadUrdfFile(RepoPath("robots/jaco/jaco.urdf")));
  sim.AddPlane("floor", physics::Surface{});
  physics::FreeBodySpec box;
  box.shape.type = physics::ShapeType::kBox;
  box.shape.size = {0.03, 0.03, 0.03};
  box.mass = 0.1;
  box.rgba = {0.8, 0.2, 0.2, 1.0};
  physics::Pose X_WBox;
  X_WBox.p = {0.5, 0.2, 0.03};
  sim.AddFreeBody("box", box, X_WBox);
  BenchScene scene{"jaco-pick",
                   "stand-in: jaco-pick is not registered yet; robot, floor, box",
                   {},
                   render::JacoCamera()};
  sim.CollectVisuals(&scene.visuals);
  return scene;
}

void RunBenchRender(const BenchRenderArgs& args) {
  std::vector<std::string> names = args.tasks;
  if (names.empty()) names = {"walker-forward", "jaco-pick"};
  std::vector<BenchScene> scenes;  // all built before any timing, so a bad name fails first
  for (const auto& name : names)
    scenes.push_back(name == "jaco-pick" && !Registered(name) ? JacoStandIn() : TaskScene(name));
  if (!args.no_encode) {
    render::VideoOptions video;
    video.path = "bench.mp4";  // stands for the temporary files render_bench.cc writes
    video.width = args.options.width;
    video.height = args.options.height;
    video.fps = args.options.fps;
    video.preset = args.options.preset;
    render::CheckVideoOptions(video);  // odd sizes etc. fail before any timing
    if (render::FindProgram(args.options.ffmpeg).empty())
      throw InputError(
          "ffmpeg not found on PATH: install the Debian package ffmpeg, or pass "
          "--no-encode");
  }
  const char* lp_threads = std::getenv("LP_NUM_THREADS");
  const std::string gl_threads = lp_threads ? lp_threads : "default";
  if (!args.json)
    std::cout << "bench render: " << args.options.width << "x" << args.options.height
              << ", supersample " << args.options.supersample << ", " << args.options.frames
              << " timed frames (+" << args.options.warmup
              << " warm-up), overlay on, camera sweeping 90 deg; one rendering thread (llvmpipe "
                 "LP_NUM_THREADS "
              << gl_threads << "); encode = x264 " << args.options.preset << " via ffmpeg\n"
              << std::left << std::setw(16) << "scene" << std::right << std::setw(8) << "shapes"
              << std::setw(12) << "render fps" << std::setw(10) << "ms min" << std::setw(10)
              << "ms med" << std::setw(10) << "ms max" << std::setw(14) << "+ sync enc"
              << std::setw(14) << "+ bg enc"
              << "\n";
  for (const BenchScene& scene : scenes) {
    render::RenderBenchOptions options = args.options;
    options.camera = scene.camera;
    options.encode = !args.no_encode;
    const render::RenderBenchResult r = render::BenchmarkRender(scene.visuals, options);
    if (args.json) {
      nlohmann::json j{{"scene", scene.name},
                       {"shapes", scene.visuals.size()},
                       {"width", r.width},
                       {"height", r.height},
                       {"supersample", r.supersample},
                       {"frames", r.frames},
                       {"render_fps", r.render_fps},
                       {"render_ms_min", r.render_ms_min},
                       {"render_ms_median", r.render_ms_median},
                       {"render_ms_max", r.render_ms_max},
                       {"threads", 1},
                       {"lp_num_threads", gl_threads}};
      if (options.encode) {
        j["encode_sync_fps"] = r.encode_sync_fps;
        j["encode_background_fps"] = r.encode_background_fps;
        j["background_max_queued"] = r.background_max_queued;
        j["preset"] = options.preset;
      }
      if (!scene.note.empty()) j["note"] = scene.note;
      std::cout << j.dump() << "\n";
      continue;
    }
    std::cout << std::left << std::setw(16) << scene.name << std::right << std::setw(8)
              << scene.visuals.size() << std::fixed << std::setprecision(1) << std::setw(12)
              << r.render_fps << std::setw(10) << r.render_ms_min << std::setw(10)
              << r.render_ms_median << std::setw(10) << r.render_ms_max;
    if (options.encode)
      std::cout << std::setw(14) << r.encode_sync_fps << std::setw(14) << r.encode_background_fps;
    else
      std::cout << std::setw(14) << "-" << std::setw(14) << "-";
    std::cout << "\n";
    if (!scene.note.empty()) std::cout << "  (" << scene.name << ": " << scene.note << ")\n";
  }
}

}  // namespace

void AddBenchRenderCommand(CLI::App& bench) {
  auto args = std::make_shared<BenchRenderArgs>();
  auto* cmd = bench.add_subcommand(
      "render",
      "Renderer frames per second on the walker and Jaco scenes, with and without MP4 "
      "encoding");
  cmd->add_option("--task", args->tasks,
                  "Scene of this task after a reset (repeatable; default walker-forward and "
                  "jaco-pick)");
  cmd->add_option("--frames", args->options.frames, "Timed frames per mode")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--width", args->options.width, "Frame width (px, even)")->capture_default_str();
  cmd->add_option("--height", args->options.height, "Frame height (px, even)")
      ->capture_default_str();
  cmd->add_option("--supersample", args->options.supersample, "Anti-aliasing factor, 1..4")
      ->capture_default_str();
  cmd->add_flag("--no-encode", args->no_encode, "Time rendering only (no ffmpeg needed)");
  cmd->add_flag("--json", args->json, "One JSON object per scene");
  cmd->callback([args] { RunBenchRender(*args); });
}

}  // namespace sb::cli
