#include "episode_options.h"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>

#include "i2a/core/error.h"
#include "i2a/trace/recorder.h"

namespace i2a::python {
namespace {

using Setter = std::function<void(agent::EpisodeOptions&, const py::handle&)>;

template <typename T>
T As(const py::handle& value, const std::string& name) {
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    throw InputError(name + ": cannot take " + py::repr(value).cast<std::string>());
  }
}

// the command line's range checks, with its option's name
template <typename T>
T InRange(const py::handle& value, const std::string& name, T low, T high) {
  T v = As<T>(value, name);
  if (v < low || v > high) {
    throw InputError(name + ": " + py::repr(value).cast<std::string>() + " is not in [" +
                     std::to_string(low) + ", " + std::to_string(high) + "]");
  }
  return v;
}

std::vector<perception::Point> Clicks(const py::handle& value) {
  std::vector<perception::Point> out;
  for (const py::handle& click : value) {
    auto [row, col] = As<std::pair<int, int>>(click, "clicks");
    out.push_back({row, col});
  }
  return out;
}

const std::map<std::string, Setter>& Setters() {
  static const auto* setters = new std::map<std::string, Setter>{
      {"task", [](auto& o, auto v) { o.task = As<std::string>(v, "task"); }},
      {"level", [](auto& o, auto v) { o.level = As<std::string>(v, "level"); }},
      {"seed", [](auto& o, auto v) { o.seed = As<uint64_t>(v, "seed"); }},
      {"modality", [](auto& o, auto v) { o.modality = As<std::string>(v, "modality"); }},
      {"planner", [](auto& o, auto v) { o.planner = As<std::string>(v, "planner"); }},
      {"instruction", [](auto& o, auto v) { o.instruction = As<std::string>(v, "instruction"); }},
      {"program", [](auto& o, auto v) { o.program = As<std::string>(v, "program"); }},
      {"program_file",
       [](auto& o, auto v) { o.program_file = As<std::string>(v, "program_file"); }},
      {"clicks", [](auto& o, auto v) { o.clicks = Clicks(v); }},
      {"segmenter", [](auto& o, auto v) { o.segmenter = As<std::string>(v, "segmenter"); }},
      {"retriever", [](auto& o, auto v) { o.retriever = As<std::string>(v, "retriever"); }},
      {"preprocess", [](auto& o, auto v) { o.processing.preprocess = As<bool>(v, "preprocess"); }},
      {"postprocess",
       [](auto& o, auto v) { o.processing.postprocess = As<bool>(v, "postprocess"); }},
      {"sam_encoder",
       [](auto& o, auto v) { o.models.sam_encoder = As<std::string>(v, "sam_encoder"); }},
      {"sam_decoder",
       [](auto& o, auto v) { o.models.sam_decoder = As<std::string>(v, "sam_decoder"); }},
      {"clip_model",
       [](auto& o, auto v) { o.models.clip_model = As<std::string>(v, "clip_model"); }},
      {"clip_vocab",
       [](auto& o, auto v) { o.models.clip_vocab = As<std::string>(v, "clip_vocab"); }},
      {"device", [](auto& o, auto v) { o.models.device = As<std::string>(v, "device"); }},
      {"prompt_style",
       [](auto& o, auto v) { o.prompt_style = As<std::string>(v, "prompt_style"); }},
      {"attempts", [](auto& o, auto v) { o.attempts = As<int>(v, "attempts"); }},
      {"verify", [](auto& o, auto v) { o.verify = As<bool>(v, "verify"); }},
      {"llm_url", [](auto& o, auto v) { o.writer.url = As<std::string>(v, "llm_url"); }},
      {"api_key", [](auto& o, auto v) { o.writer.api_key = As<std::string>(v, "api_key"); }},
      {"model", [](auto& o, auto v) { o.writer.model = As<std::string>(v, "model"); }},
      {"temperature", [](auto& o, auto v) { o.writer.temperature = As<double>(v, "temperature"); }},
      {"max_tokens",
       [](auto& o, auto v) { o.writer.max_tokens = InRange<int>(v, "max_tokens", 16, 32768); }},
      {"llm_timeout",
       [](auto& o, auto v) {
         o.writer.timeout_seconds = InRange<double>(v, "llm_timeout", 0.1, 3600.0);
       }},
      {"llm_concurrency",
       [](auto& o, auto v) { o.writer.concurrency = InRange<int>(v, "llm_concurrency", 1, 64); }},
      {"replay", [](auto& o, auto v) { o.writer.replay_file = As<std::string>(v, "replay"); }},
      {"llm_cache", [](auto& o, auto v) { o.writer.cache_file = As<std::string>(v, "llm_cache"); }},
      {"audio", [](auto& o, auto v) { o.audio_file = As<std::string>(v, "audio"); }},
      {"asr", [](auto& o, auto v) { o.asr.name = As<std::string>(v, "asr"); }},
      {"scale", [](auto& o, auto v) { o.world.scale = InRange<int>(v, "scale", 1, 8); }},
      {"trace",
       [](auto& o, auto v) {
         std::string dir = As<std::string>(v, "trace");
         std::filesystem::create_directories(dir);
         o.observer = std::make_shared<trace::Recorder>(dir, trace::Keep::kAlways);
       }},
  };
  return *setters;
}

}  // namespace

std::vector<std::string> EpisodeOptionNames() {
  std::vector<std::string> names;
  for (const auto& [name, set] : Setters()) names.push_back(name);
  return names;
}

agent::EpisodeOptions EpisodeOptionsFrom(const py::dict& kwargs,
                                         const std::vector<std::string>& others) {
  agent::EpisodeOptions o;
  for (const auto& [key, value] : kwargs) {
    std::string name = As<std::string>(key, "option name");
    if (std::find(others.begin(), others.end(), name) != others.end()) continue;
    auto it = Setters().find(name);
    if (it == Setters().end()) {
      std::string accepted;
      for (const std::string& n : EpisodeOptionNames())
        accepted += (accepted.empty() ? "" : ", ") + n;
      throw InputError("unknown option '" + name + "'; accepted: " + accepted);
    }
    // None leaves the option at its default
    if (!value.is_none()) it->second(o, value);
  }
  return o;
}

}  // namespace i2a::python
