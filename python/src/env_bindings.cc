#include "env_bindings.h"

#include <pybind11/stl.h>

#include <array>
#include <atomic>
#include <chrono>
#include <ctime>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "arrays.h"
#include "i2a/core/error.h"
#include "i2a/tasks/episode.h"
#include "i2a/tasks/prompt_assets.h"
#include "i2a/tasks/task.h"

namespace i2a::python {
namespace {

using Position = std::array<double, 2>;
using Rotation = std::array<double, 4>;

// the objects of a scene as VIMA's obj_info lists them: {"obj_id", "obj_name", "obj_color"},
// ids as its segmentation draws them
py::list ObjectInfo(const world::SceneSpec& scene) {
  py::list out;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const world::ObjectSpec& o = scene.objects[i];
    out.append(py::dict(py::arg("obj_id") = world::ObjectId(i), py::arg("obj_name") = o.kind,
                        py::arg("obj_color") = o.texture));
  }
  return out;
}

py::dict ActionDict(const world::Action& a) {
  auto array = [](const auto& values) {
    py::array_t<float> out(static_cast<py::ssize_t>(values.size()));
    for (size_t i = 0; i < values.size(); ++i) out.mutable_at(i) = static_cast<float>(values[i]);
    return out;
  };
  py::dict out;
  out["pose0_position"] = array(a.pose0_position);
  out["pose0_rotation"] = array(a.pose0_rotation);
  out["pose1_position"] = array(a.pose1_position);
  out["pose1_rotation"] = array(a.pose1_rotation);
  return out;
}

// An environment is used from one thread at a time (its world is); a second thread that calls
// it meanwhile gets an error rather than a race.
class InUse {
 public:
  explicit InUse(std::atomic<bool>& busy) : busy_(busy) {
    if (busy_.exchange(true)) {
      throw InputError(
          "the environment is in use by another thread: use one environment per thread");
    }
  }
  ~InUse() { busy_ = false; }
  InUse(const InUse&) = delete;
  InUse& operator=(const InUse&) = delete;

 private:
  std::atomic<bool>& busy_;
};

class EnvCore {
 public:
  EnvCore(const std::string& task, const std::string& level, int scale)
      : task_(tasks::FindTask(task)), level_(assets::ParseLevel(level)) {
    tasks::CheckLevel(task_.info(), level_);
    if (scale < 1 || scale > 8) {
      throw InputError("scale: " + std::to_string(scale) + " is not in [1, 8]");
    }
    world_.scale = scale;
  }

  void Reset(uint64_t seed) {
    InUse use(busy_);
    py::gil_scoped_release free;
    episode_.reset();
    assets_.clear();
    tasks::EpisodeSpec spec = task_.Sample(level_, seed);
    // VIMA renders the prompt's images at reset
    assets_ = tasks::RenderPlaceholders(spec, world_);
    episode_ = std::make_unique<tasks::Episode>(std::move(spec), world_);
  }

  // {"rgb": {view: (3, H, W)}, "segm": {view: (H, W)}, "depth": {view: (1, H, W)}} for the
  // modalities asked for
  py::dict Observe(bool rgb, bool segm, bool depth) {
    InUse use(busy_);
    tasks::Episode& e = Running();
    world::Observation views;
    std::array<cv::Mat, 2> depths;
    {
      py::gil_scoped_release free;
      if (rgb || segm) views = e.world().Observe();
      if (depth) {
        depths = {e.world().RenderDepth(world::ViewName::kTop),
                  e.world().RenderDepth(world::ViewName::kFront)};
      }
    }
    py::dict out;
    if (rgb) out["rgb"] = Views(ChannelsFirst(views.top.rgb), ChannelsFirst(views.front.rgb));
    if (segm) {
      out["segm"] = Views(Plain(views.top.segmentation), Plain(views.front.segmentation));
    }
    if (depth) out["depth"] = Views(Plain(depths[0], true), Plain(depths[1], true));
    return out;
  }

  // VIMA's prompt_assets: per placeholder {"rgb": {view}, "segm": {view, "obj_info"},
  // "placeholder_type"}
  py::dict PromptAssets() {
    InUse use(busy_);
    const tasks::EpisodeSpec& spec = Running().spec();
    py::dict out;
    for (const tasks::PromptImage& image : assets_) {
      const tasks::Placeholder* p = spec.FindPlaceholder(image.name);
      bool scene = image.type == tasks::Placeholder::Type::kScene;
      py::dict segm = Views(Plain(image.top.segmentation), Plain(image.front.segmentation));
      py::list info = ObjectInfo(p->scene);
      segm["obj_info"] = scene ? py::object(info) : py::object(info[0]);
      py::dict asset;
      asset["rgb"] = Views(ChannelsFirst(image.top.rgb), ChannelsFirst(image.front.rgb));
      asset["segm"] = segm;
      asset["placeholder_type"] = scene ? "scene" : "object";
      out[py::str(image.name)] = asset;
    }
    return out;
  }

  // the oracle's next action, None when it sees nothing left to do
  py::object OracleAction() {
    InUse use(busy_);
    tasks::Episode& e = Running();
    std::optional<world::Action> a;
    {
      py::gil_scoped_release free;
      a = e.OracleAction();
    }
    return a ? py::object(ActionDict(*a)) : py::none();
  }

  void Step(const Position& p0, const Rotation& q0, const Position& p1, const Rotation& q1) {
    InUse use(busy_);
    tasks::Episode& e = Running();
    world::Action a{
        .pose0_position = p0, .pose0_rotation = q0, .pose1_position = p1, .pose1_rotation = q1};
    py::gil_scoped_release free;
    e.Act(a);
  }

  py::dict Status() {
    InUse use(busy_);
    tasks::Episode& e = Running();
    const tasks::Status& s = e.status();
    py::dict out;
    out["done"] = s.done;
    out["success"] = s.success;
    out["failure"] = s.failure.empty() ? py::object(py::none()) : py::object(py::str(s.failure));
    out["steps"] = e.steps();
    return out;
  }

  // the episode's ground truth that VIMA's meta_info carries
  py::dict Meta() {
    InUse use(busy_);
    tasks::Episode& e = Running();
    const tasks::EpisodeSpec& spec = e.spec();
    py::dict out;
    out["prompt"] = spec.prompt;
    out["language"] = spec.language;
    out["seed"] = spec.seed;
    out["level"] = assets::LevelName(spec.level);
    out["spatula"] = spec.scene.end_effector == world::EndEffector::kSpatula;
    out["objects"] = ObjectInfo(spec.scene);
    out["max_steps"] = spec.max_steps;
    out["action_budget"] = e.action_budget();
    out["height"] = e.world().camera(world::ViewName::kTop).height;
    out["width"] = e.world().camera(world::ViewName::kTop).width;
    return out;
  }

  void Close() {
    InUse use(busy_);
    episode_.reset();
    assets_.clear();
  }

  bool running() const { return episode_ != nullptr; }

 private:
  tasks::Episode& Running() {
    if (!episode_) throw InputError("the environment has no episode: call reset() first");
    return *episode_;
  }

  static py::dict Views(py::object top, py::object front) {
    py::dict d;
    d["top"] = top;
    d["front"] = front;
    return d;
  }

  const tasks::Task& task_;
  assets::Level level_;
  world::WorldOptions world_;
  std::vector<tasks::PromptImage> assets_;
  std::unique_ptr<tasks::Episode> episode_;
  std::atomic<bool> busy_ = false;
};

// the CPU time of the calling thread (which also draws: the renderer rasterizes on it)
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// the action as VIMA's float32 arrays carry it (what a step through instruct2act.vima gets)
world::Action AsFloat32(world::Action a) {
  for (auto* values : {a.pose0_position.data(), a.pose1_position.data()}) {
    for (int i = 0; i < 2; ++i) values[i] = static_cast<float>(values[i]);
  }
  for (auto* values : {a.pose0_rotation.data(), a.pose1_rotation.data()}) {
    for (int i = 0; i < 4; ++i) values[i] = static_cast<float>(values[i]);
  }
  return a;
}

// The C++ side of the step benchmark (python/benchmarks/bench_python.py): the oracle's episodes
// as instruct2act.vima runs them (an episode with its prompt images per seed; per step the
// oracle's action, the step, and both views observed), all in C++; {"episodes", "steps",
// "seconds", "cpu_seconds"} (wall and this thread's CPU time)
py::dict CppOracleLoop(const std::string& task, const std::string& level,
                       const std::vector<uint64_t>& seeds) {
  const tasks::Task& t = tasks::FindTask(task);
  assets::Level l = assets::ParseLevel(level);
  tasks::CheckLevel(t.info(), l);
  int steps = 0;
  double seconds = 0, cpu_seconds = 0;
  {
    py::gil_scoped_release free;
    auto start = std::chrono::steady_clock::now();
    double cpu_start = ThreadCpuSeconds();
    for (uint64_t seed : seeds) {
      tasks::EpisodeSpec spec = t.Sample(l, seed);
      std::vector<tasks::PromptImage> assets = tasks::RenderPlaceholders(spec, {});
      tasks::Episode e(std::move(spec));
      e.world().Observe();
      for (int i = 0; i < e.action_budget() && !e.status().done; ++i) {
        std::optional<world::Action> a = e.OracleAction();
        if (!a) break;
        e.Act(AsFloat32(a->Clamped()));
        e.world().Observe();
        ++steps;
      }
    }
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    cpu_seconds = ThreadCpuSeconds() - cpu_start;
  }
  return py::dict(py::arg("episodes") = seeds.size(), py::arg("steps") = steps,
                  py::arg("seconds") = seconds, py::arg("cpu_seconds") = cpu_seconds);
}

}  // namespace

void BindEnv(py::module_& m) {
  m.def("cpp_oracle_loop", &CppOracleLoop, py::arg("task"), py::arg("level"), py::arg("seeds"));
  py::class_<EnvCore>(m, "EnvCore")
      .def(py::init<const std::string&, const std::string&, int>(), py::arg("task"),
           py::arg("level"), py::arg("scale") = 1)
      .def("reset", &EnvCore::Reset, py::arg("seed"))
      .def("observe", &EnvCore::Observe, py::arg("rgb"), py::arg("segm"), py::arg("depth"))
      .def("prompt_assets", &EnvCore::PromptAssets)
      .def("oracle_action", &EnvCore::OracleAction)
      .def("step", &EnvCore::Step, py::arg("pose0_position"), py::arg("pose0_rotation"),
           py::arg("pose1_position"), py::arg("pose1_rotation"))
      .def("status", &EnvCore::Status)
      .def("meta", &EnvCore::Meta)
      .def("close", &EnvCore::Close)
      .def_property_readonly("running", &EnvCore::running);
  m.attr("DEPTH_NEAR") = world::kDepthNear;
  m.attr("DEPTH_FAR") = world::kDepthFar;
}

}  // namespace i2a::python
