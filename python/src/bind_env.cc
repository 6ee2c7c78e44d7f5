// skillbridge._core.Env: one env (EnvHandle) with numpy in and out, the GIL released while C++
// steps, physics access, the meta-policy of complex tasks, and rendering.
#include <atomic>
#include <cmath>
#include <memory>
#include <optional>

#include <pybind11/stl.h>

#include "app/camera_arg.h"
#include "bindings.h"
#include "common/error.h"
#include "render/camera.h"
#include "render/scene_renderer.h"

namespace sb::py {
namespace {

class PyEnv {
 public:
  PyEnv(const std::string& task, const MakeOptions& options)
      : handle_(task, options), action_(handle_.spec().act_dim) {
    for (const auto& name : handle_.reward_term_names()) term_keys_.emplace_back(name);
  }

  pyb::dict spec() const { return SpecToDict(handle_.spec(), handle_.reward_term_names()); }

  pyb::array_t<double> Reset(std::optional<uint64_t> seed) {
    BusyGuard busy(&busy_, "env");
    {
      pyb::gil_scoped_release release;
      handle_.Reset(seed);
    }
    return ToNumpy(handle_.obs());
  }

  pyb::tuple Step(pyb::handle action) {
    BusyGuard busy(&busy_, "env");
    CopyFloatArray(action, {handle_.spec().act_dim}, "action", action_.data());
    const env::StepResult* r = nullptr;
    {
      pyb::gil_scoped_release release;
      r = &handle_.Step(action_);
    }
    return pyb::make_tuple(ToNumpy(r->obs), r->reward, r->terminated, r->truncated, Info(*r));
  }

  void Close() {
    BusyGuard busy(&busy_, "env");
    renderer_.reset();
    handle_.Close();
  }
  bool closed() const { return handle_.closed(); }
  int elapsed_steps() {
    return handle_.closed() || !handle_.started() ? 0 : handle_.env().elapsed_steps();
  }
  std::optional<uint64_t> episode_seed() const {
    if (!handle_.started()) return std::nullopt;
    return handle_.episode_seed();
  }

  // --- physics access ---
  // Reads take the busy flag too: a step on another thread rewrites these (contacts reallocate).
  pyb::array_t<double> qpos() {
    BusyGuard busy(&busy_, "env");
    return ToNumpy(Sim().qpos());
  }
  pyb::array_t<double> qvel() {
    BusyGuard busy(&busy_, "env");
    return ToNumpy(Sim().qvel());
  }
  double time() {
    BusyGuard busy(&busy_, "env");
    return Sim().time();
  }

  void SetState(pyb::handle qpos, pyb::handle qvel) {
    BusyGuard busy(&busy_, "env");
    const physics::Simulation& sim = Sim();
    Eigen::VectorXd q(sim.nq()), v(sim.nv());
    CopyFloatArray(qpos, {sim.nq()}, "qpos", q.data());
    CopyFloatArray(qvel, {sim.nv()}, "qvel", v.data());
    if (!q.allFinite() || !v.allFinite())
      throw InputError("set_state: qpos and qvel must be finite");
    handle_.simulated().SetRobotState(q, v);
  }

  // (links x 7): x y z qw qx qy qz of each robot link frame in the world, link order.
  pyb::array_t<double> LinkPoses() {
    BusyGuard busy(&busy_, "env");
    const physics::Simulation& sim = Sim();
    const int n = static_cast<int>(sim.robot().links.size());
    pyb::array_t<double> out({n, 7});
    auto w = out.mutable_unchecked<2>();
    for (int i = 0; i < n; ++i) {
      const physics::Pose X = sim.LinkPose(i);
      const double row[7] = {X.p.x(), X.p.y(), X.p.z(), X.q.w(), X.q.x(), X.q.y(), X.q.z()};
      for (int k = 0; k < 7; ++k) w(i, k) = row[k];
    }
    return out;
  }

  pyb::list Contacts() {
    BusyGuard busy(&busy_, "env");
    const physics::Simulation& sim = Sim();
    const auto& bodies = sim.bodies();
    pyb::list out;
    for (const physics::Contact& c : sim.contacts()) {
      pyb::dict d;
      d["body_a"] = bodies.at(c.body_a).name;
      d["body_b"] = bodies.at(c.body_b).name;
      d["position"] = ToNumpy(c.p_W);
      d["normal"] = ToNumpy(c.n_W);
      d["depth"] = c.depth;
      d["normal_impulse"] = c.normal_impulse;
      out.append(d);
    }
    return out;
  }

  // The robot model: links with masses, and the moving joints in qpos order.
  pyb::dict Robot() {
    BusyGuard busy(&busy_, "env");
    const physics::Simulation& sim = Sim();
    const physics::RobotModel& model = sim.robot();
    pyb::list links;
    for (const auto& link : model.links) {
      pyb::dict d;
      d["name"] = link.name;
      d["mass"] = link.mass;
      links.append(d);
    }
    pyb::list joints;
    for (const int j : model.dof_joints) {
      const physics::JointSpec& js = model.joints[j];
      pyb::dict d;
      d["name"] = js.name;
      d["type"] = physics::JointTypeName(js.type);
      d["limited"] = js.limited;
      d["lower"] = js.lower;
      d["upper"] = js.upper;
      d["damping"] = js.damping;
      d["armature"] = js.armature;
      d["ref"] = js.ref;
      d["actuated"] = js.actuator.has_value();
      if (js.actuator) {
        d["gear"] = js.actuator->gear;
        d["ctrl_range"] = pyb::make_tuple(js.actuator->ctrl_min, js.actuator->ctrl_max);
      }
      joints.append(d);
    }
    pyb::list actuators;
    for (const int j : model.actuator_joints) actuators.append(model.joints[j].name);
    pyb::dict d;
    d["name"] = model.name;
    d["fixed_base"] = model.fixed_base;
    d["links"] = links;
    d["joints"] = joints;
    d["actuators"] = actuators;
    d["nq"] = sim.nq();
    d["nv"] = sim.nv();
    d["nu"] = sim.nu();
    d["mass"] = sim.RobotMass();
    return d;
  }

  // --- complex tasks ---
  int NextPrimitive(pyb::handle obs, int prev) {
    BusyGuard busy(&busy_, "env");
    env::ComplexEnv& env = handle_.complex();
    const int n = static_cast<int>(handle_.spec().primitives.size());
    if (prev < -1 || prev >= n)
      throw InputError("next_primitive: prev " + std::to_string(prev) + ": expected -1.." +
                       std::to_string(n - 1));
    return env.NextPrimitive(Obs(obs), prev);
  }
  bool PrimitiveDone(int p, pyb::handle obs, bool init) {
    BusyGuard busy(&busy_, "env");
    env::ComplexEnv& env = handle_.complex();
    const int n = static_cast<int>(handle_.spec().primitives.size());
    if (p < 0 || p >= n)
      throw InputError("primitive_done: primitive " + std::to_string(p) + ": expected 0.." +
                       std::to_string(n - 1));
    return env.PrimitiveDone(p, Obs(obs), init);
  }

  // --- rendering: H x W x 3 uint8 through the OSMesa renderer ---
  pyb::array_t<uint8_t> Render(int width, int height, const std::string& camera) {
    BusyGuard busy(&busy_, "env");
    const physics::Simulation& sim = Sim();
    if (width < 1 || width > 8192 || height < 1 || height > 8192)
      throw InputError("render: size " + std::to_string(width) + "x" + std::to_string(height) +
                       ": width and height must be in [1, 8192]");
    const render::OrbitCamera orbit = app::ParseCameraArg(camera, handle_.spec().robot);
    {
      pyb::gil_scoped_release release;
      if (!renderer_) renderer_ = std::make_unique<render::Renderer>(render::RenderOptions{});
      if (renderer_->options().width != width || renderer_->options().height != height)
        renderer_->SetResolution(width, height);
      sim.CollectVisuals(&scene_);
      renderer_->RenderInto(scene_, render::ResolveCamera(orbit, scene_), nullptr, &frame_);
    }
    pyb::array_t<uint8_t> out({frame_.height, frame_.width, 3});
    std::copy(frame_.rgb.begin(), frame_.rgb.end(), out.mutable_data());
    return out;
  }

 private:
  const physics::Simulation& Sim() { return handle_.simulated().simulation(); }

  Eigen::VectorXd Obs(pyb::handle obs) {
    Eigen::VectorXd o(handle_.spec().obs_dim);
    CopyFloatArray(obs, {handle_.spec().obs_dim}, "obs", o.data());
    return o;
  }

  pyb::dict Info(const env::StepResult& r) {
    pyb::dict terms;
    const auto& values = r.info.reward_terms;
    for (size_t k = 0; k < values.size(); ++k) {
      if (k < term_keys_.size())
        terms[term_keys_[k]] = values[k].second;
      else
        terms[pyb::str(values[k].first)] = values[k].second;
    }
    pyb::dict info;
    info["reward_terms"] = terms;
    info["success"] = r.info.success;
    info["physics_diverged"] = r.info.physics_diverged;
    return info;
  }

  EnvHandle handle_;
  Eigen::VectorXd action_;
  std::vector<pyb::str> term_keys_;  // interned once: the info dict is built every step
  std::atomic<bool> busy_{false};
  std::unique_ptr<render::Renderer> renderer_;  // made on the first render()
  std::vector<physics::VisualInstance> scene_;
  render::Image frame_;
};

}  // namespace

void BindEnv(pyb::module_& m) {
  pyb::class_<PyEnv>(m, "Env")
      .def(pyb::init([](const std::string& task, const std::string& reward,
                        const std::vector<std::pair<std::string, std::string>>& config,
                        bool randomize) {
             return std::make_unique<PyEnv>(task, MakeOptions{reward, config, randomize});
           }),
           pyb::arg("task"), pyb::arg("reward") = "sparse",
           pyb::arg("config") = std::vector<std::pair<std::string, std::string>>{},
           pyb::arg("randomize") = true)
      .def_property_readonly("spec", &PyEnv::spec)
      .def("reset", &PyEnv::Reset, pyb::arg("seed") = std::nullopt)
      .def("step", &PyEnv::Step, pyb::arg("action"))
      .def("close", &PyEnv::Close)
      .def_property_readonly("closed", &PyEnv::closed)
      .def_property_readonly("elapsed_steps", &PyEnv::elapsed_steps)
      .def_property_readonly("episode_seed", &PyEnv::episode_seed)
      .def("qpos", &PyEnv::qpos)
      .def("qvel", &PyEnv::qvel)
      .def("time", &PyEnv::time)
      .def("set_state", &PyEnv::SetState, pyb::arg("qpos"), pyb::arg("qvel"))
      .def("link_poses", &PyEnv::LinkPoses)
      .def("contacts", &PyEnv::Contacts)
      .def("robot", &PyEnv::Robot)
      .def("next_primitive", &PyEnv::NextPrimitive, pyb::arg("obs"), pyb::arg("prev"))
      .def("primitive_done", &PyEnv::PrimitiveDone, pyb::arg("primitive"), pyb::arg("obs"),
           pyb::arg("init"))
      .def("render", &PyEnv::Render, pyb::arg("width"), pyb::arg("height"),
           pyb::arg("camera") = "auto");
}

}  // namespace sb::py
