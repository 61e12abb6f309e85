// instruct2act's loop from Python: run_episode, prompt, read, perceive, bench and the task
// tables, each a thin layer over the C++ function the command line calls.
#include "episode_bindings.h"

#include <pybind11/stl.h>

#include <memory>

#include "arrays.h"
#include "episode_options.h"
#include "i2a/assets/partitions.h"
#include "i2a/bench/bench_runner.h"
#include "i2a/llm/instruction.h"
#include "i2a/perception/frame.h"
#include "i2a/perception/retriever.h"
#include "i2a/perception/segmenter.h"
#include "i2a/tasks/task.h"
#include "python_writer.h"

namespace i2a::python {
namespace {

// the record of one episode as the command line's --json writes it, as JSON text
std::string RunEpisodeJson(const py::dict& kwargs, const py::object& writer) {
  agent::EpisodeOptions o = EpisodeOptionsFrom(kwargs);
  std::shared_ptr<PythonWriter> python_writer;
  if (!writer.is_none()) {
    if (!o.program.empty() || !o.program_file.empty()) {
      throw InputError("a writer writes the programs: give writer= or a program, not both");
    }
    if (o.planner != "offline") {
      throw InputError("a writer replaces the planner: give writer= or planner='" + o.planner +
                       "', not both");
    }
    python_writer = std::make_shared<PythonWriter>(writer);
    o.shared_writer = python_writer;
  }
  std::string json;
  {
    py::gil_scoped_release free;
    agent::EpisodeRecord r = agent::RunEpisode(o);
    if (python_writer && r.planner == "offline") r.planner = python_writer->name();
    json = r.ToJson().dump();
  }
  return json;
}

std::string Prompt(const py::dict& kwargs) {
  agent::EpisodeOptions o = EpisodeOptionsFrom(kwargs);
  py::gil_scoped_release free;
  return agent::EpisodePrompt(o);
}

// the offline writer's reading of an instruction (llm::ReadingJson), as JSON text
std::string ReadJson(const std::string& text, int clicks) {
  try {
    return llm::ReadingJson(llm::ReadInstruction(text, clicks)).dump();
  } catch (const llm::WriteFailure& e) {
    throw InputError(e.what());
  }
}

// an image's objects: masks, crops, and each query's score per crop
py::dict Perceive(const py::array& image, const py::list& queries, const std::string& segmenter,
                  const std::string& retriever, bool preprocess, bool postprocess) {
  perception::Frame frame{.rgb = ImageFromArray(image, "image")};
  std::vector<perception::Frame> query_frames;
  std::vector<std::string> texts;
  std::vector<py::array> kept;  // the image queries' arrays, alive while their images are read
  for (const py::handle& q : queries) {
    if (py::isinstance<py::str>(q)) {
      texts.push_back(q.cast<std::string>());
      query_frames.emplace_back();
    } else {
      texts.emplace_back();
      kept.push_back(py::array::ensure(q));
      if (!kept.back()) {
        PyErr_Clear();
        throw InputError("a query must be a str or an image array");
      }
      query_frames.push_back({.rgb = ImageFromArray(kept.back(), "an image query")});
    }
  }
  auto seg = perception::MakeSegmenter(segmenter);
  auto ret = perception::MakeRetriever(retriever);
  perception::SegmentOptions options{.preprocess = preprocess, .postprocess = postprocess};
  std::vector<Mask> masks;
  std::vector<perception::Crop> crops;
  std::vector<std::vector<double>> scores;
  {
    py::gil_scoped_release free;
    masks = seg->Segment(frame, options);
    crops = perception::MakeCrops(frame, masks);
    for (size_t i = 0; i < texts.size(); ++i) {
      if (query_frames[i].rgb.empty()) {
        scores.push_back(ret->Scores(crops, perception::Query::Text(texts[i])));
        continue;
      }
      // an image query is its largest object, as a prompt image is to a program
      std::vector<perception::Crop> query =
          perception::MakeCrops(query_frames[i], seg->Segment(query_frames[i], options));
      if (query.empty()) throw InputError("image query " + std::to_string(i) + " shows no object");
      scores.push_back(ret->Scores(crops, perception::Query::Image(query.front())));
    }
  }
  py::list mask_arrays, crop_arrays, boxes;
  for (size_t i = 0; i < masks.size(); ++i) {
    mask_arrays.append(Plain(masks[i]));
    crop_arrays.append(ChannelsLast(crops[i].image));
    const cv::Rect& b = crops[i].box;
    boxes.append(py::make_tuple(b.y, b.x, b.height, b.width));
  }
  py::dict out;
  out["masks"] = mask_arrays;
  out["crops"] = crop_arrays;
  out["boxes"] = boxes;
  out["scores"] = scores;
  return out;
}

std::string Bench(const py::dict& kwargs, const std::vector<std::string>& tasks, bool named,
                  const std::vector<std::string>& levels, const std::vector<uint64_t>& seeds,
                  int jobs, const std::string& out) {
  bench::BenchOptions b;
  b.episode = EpisodeOptionsFrom(kwargs);
  b.tasks = tasks;
  b.tasks_named = named;
  b.levels = levels;
  for (const std::string& level : levels) assets::ParseLevel(level);
  b.seeds = seeds;
  if (jobs < 1 || jobs > 256)
    throw InputError("jobs: " + std::to_string(jobs) + " is not in [1, 256]");
  b.jobs = jobs;
  b.out = out;
  py::gil_scoped_release free;
  return bench::RunBench(b).summary.dump();
}

py::list TaskTable() {
  py::list out;
  for (const std::string& name : tasks::TaskNames()) {
    const tasks::TaskInfo& info = tasks::FindTask(name).info();
    py::list levels;
    for (assets::Level l : info.levels) levels.append(assets::LevelName(l));
    out.append(py::dict(py::arg("name") = info.name, py::arg("number") = info.number,
                        py::arg("template") = info.templ, py::arg("max_steps") = info.max_steps,
                        py::arg("levels") = levels));
  }
  return out;
}

py::dict LevelSets(const std::string& level) {
  const assets::LevelSets& s = assets::LevelPartition(assets::ParseLevel(level));
  py::dict bases;
  for (const auto& [task, names] : s.base_objects_by_task) bases[py::str(task)] = names;
  py::dict out;
  out["dragged_objects"] = s.dragged_objects;
  out["asymmetric_dragged_objects"] = s.asymmetric_dragged_objects;
  out["base_objects"] = s.base_objects;
  out["base_objects_by_task"] = bases;
  out["dragged_textures"] = s.dragged_textures;
  out["base_textures"] = s.base_textures;
  out["dragged_textures_without_base"] = s.dragged_textures_without_base;
  out["tasks"] = s.tasks;
  return out;
}

}  // namespace

void BindEpisodes(py::module_& m) {
  m.def("run_episode_json", &RunEpisodeJson, py::arg("options"), py::arg("writer"));
  m.def("prompt", &Prompt, py::arg("options"));
  m.def("read_json", &ReadJson, py::arg("text"), py::arg("clicks") = 0);
  m.def("perceive", &Perceive, py::arg("image"), py::arg("queries"), py::arg("segmenter"),
        py::arg("retriever"), py::arg("preprocess"), py::arg("postprocess"));
  m.def("bench_json", &Bench, py::arg("options"), py::arg("tasks"), py::arg("named"),
        py::arg("levels"), py::arg("seeds"), py::arg("jobs"), py::arg("out"));
  m.def("parse_task_list", [](const std::string& text) {
    return py::make_tuple(tasks::ParseTaskList(text), !tasks::IsTaskKeyword(text));
  });
  m.def("parse_seeds", &bench::ParseSeeds);
  m.def("tasks", &TaskTable);
  m.def("level_sets", &LevelSets, py::arg("level"));
  m.def("episode_option_names", &EpisodeOptionNames);
}

}  // namespace i2a::python
