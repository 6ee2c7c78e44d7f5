// skillbridge._core.Run: a trained run played out by the C++ episode drivers of `skillbridge
// render --run` (app/trained_run_driver.h): a skill run's policy on its task, or an HRL run's
// composite controller (meta-policy, primitives, transition policies), choosing every action.
#include <memory>
#include <optional>

#include <pybind11/stl.h>

#include "app/camera_arg.h"
#include "app/trained_run_driver.h"
#include "bindings.h"
#include "common/error.h"
#include "render/camera.h"
#include "render/scene_renderer.h"

namespace sb::py {
namespace {

class PyRun {
 public:
  explicit PyRun(const app::TrainedRunArgs& args)
      : resolved_(app::ResolveTrainedRun(args)), driver_(app::MakeTrainedRunDriver(args)) {}

  pyb::dict spec() const { return SpecToDict(driver_->spec(), {}); }
  std::string kind() const { return resolved_.kind; }
  std::string method() const { return resolved_.method; }
  std::string description() const { return driver_->description(); }

  void Reset(uint64_t seed) {
    {
      pyb::gil_scoped_release release;
      driver_->Reset(seed);
    }
    started_ = true;
    over_ = false;
  }

  // (obs, reward, terminated, truncated, info); info adds who acts next (controller,
  // in_transition, proximity) to the env's.
  pyb::tuple Step() {
    if (!started_) throw InputError("step: call reset(seed) before the first step");
    if (over_) throw InputError("step: the episode has ended; call reset(seed)");
    env::StepResult r;
    {
      pyb::gil_scoped_release release;
      r = driver_->Step();
    }
    over_ = r.terminated || r.truncated;
    pyb::dict terms;
    for (const auto& [name, value] : r.info.reward_terms) terms[pyb::str(name)] = value;
    pyb::dict info;
    info["reward_terms"] = terms;
    info["success"] = r.info.success;
    info["physics_diverged"] = r.info.physics_diverged;
    const app::StepAnnotation& a = driver_->annotation();
    info["controller"] = a.controller;
    info["in_transition"] = a.in_transition;
    info["proximity"] = a.proximity ? pyb::cast(*a.proximity) : pyb::none();
    return pyb::make_tuple(ToNumpy(r.obs), r.reward, r.terminated, r.truncated, info);
  }

  std::string controller() const { return driver_->annotation().controller; }
  int elapsed_steps() const { return driver_->elapsed_steps(); }
  pyb::array_t<double> qpos() const { return ToNumpy(driver_->simulation().qpos()); }

  pyb::array_t<uint8_t> Render(int width, int height, const std::string& camera) {
    if (width < 1 || width > 8192 || height < 1 || height > 8192)
      throw InputError("render: size " + std::to_string(width) + "x" + std::to_string(height) +
                       ": width and height must be in [1, 8192]");
    const render::OrbitCamera orbit = app::ParseCameraArg(camera, driver_->spec().robot);
    {
      pyb::gil_scoped_release release;
      if (!renderer_) renderer_ = std::make_unique<render::Renderer>(render::RenderOptions{});
      if (renderer_->options().width != width || renderer_->options().height != height)
        renderer_->SetResolution(width, height);
      driver_->simulation().CollectVisuals(&scene_);
      renderer_->RenderInto(scene_, render::ResolveCamera(orbit, scene_), nullptr, &frame_);
    }
    pyb::array_t<uint8_t> out({frame_.height, frame_.width, 3});
    std::copy(frame_.rgb.begin(), frame_.rgb.end(), out.mutable_data());
    return out;
  }

 private:
  app::ResolvedRun resolved_;
  std::unique_ptr<app::EpisodeDriver> driver_;
  bool started_ = false, over_ = false;
  std::unique_ptr<render::Renderer> renderer_;
  std::vector<physics::VisualInstance> scene_;
  render::Image frame_;
};

}  // namespace

void BindRun(pyb::module_& m) {
  pyb::class_<PyRun>(m, "Run")
      .def(pyb::init([](const std::string& run, const std::string& method, const std::string& task,
                        const std::string& skills, const std::string& checkpoint, bool sampled,
                        bool randomize) {
             return std::make_unique<PyRun>(app::TrainedRunArgs{.run = run,
                                                                .method = method,
                                                                .task = task,
                                                                .skills = skills,
                                                                .checkpoint = checkpoint,
                                                                .sampled = sampled,
                                                                .no_noise = !randomize});
           }),
           pyb::arg("run"), pyb::arg("method") = "", pyb::arg("task") = "", pyb::arg("skills") = "",
           pyb::arg("checkpoint") = "", pyb::arg("sampled") = false, pyb::arg("randomize") = true)
      .def_property_readonly("spec", &PyRun::spec)
      .def_property_readonly("kind", &PyRun::kind)
      .def_property_readonly("method", &PyRun::method)
      .def_property_readonly("description", &PyRun::description)
      .def_property_readonly("controller", &PyRun::controller)
      .def_property_readonly("elapsed_steps", &PyRun::elapsed_steps)
      .def("qpos", &PyRun::qpos)
      .def("reset", &PyRun::Reset, pyb::arg("seed"))
      .def("step", &PyRun::Step)
      .def("render", &PyRun::Render, pyb::arg("width") = 640, pyb::arg("height") = 480,
           pyb::arg("camera") = "auto");
}

}  // namespace sb::py
