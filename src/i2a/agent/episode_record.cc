#include "i2a/agent/episode_record.h"

namespace i2a::agent {
namespace {

Json TranscriptJson(const speech::Transcript& t) {
  return {{"text", t.text},
          {"confidence", t.confidence ? Json(*t.confidence) : Json(nullptr)},
          {"asr", t.asr},
          {"ms", t.ms}};
}

}  // namespace

Json EpisodeRecord::ToJson() const {
  Json j = Json::object();
  j["task"] = task;
  j["level"] = level;
  j["seed"] = seed;
  j["modality"] = modality;
  j["planner"] = planner;
  j["instruction"] = instruction;
  if (!audio.empty()) {
    j["audio"] = audio;
    j["transcript"] = transcript ? TranscriptJson(*transcript) : Json(nullptr);
    j["task_instruction"] = task_instruction;
  }
  j["program"] = program ? Json(*program) : Json(nullptr);
  j["attempts"] = attempts;
  j["success"] = success;
  j["failure"] = failure ? Json(*failure) : Json(nullptr);
  j["steps"] = steps;
  j["timings_ms"] = {{"world", timings.world},
                     {"render", timings.render},
                     {"perception", timings.perception},
                     {"planning", timings.planning},
                     {"interpreter", timings.interpreter},
                     {"total", timings.total}};
  j["tries"] = Json::array();
  for (const Try& t : tries) {
    j["tries"].push_back(
        {{"program", t.program ? Json(*t.program) : Json(nullptr)},
         {"error", t.error ? Json(*t.error) : Json(nullptr)},
         {"usage",
          {{"prompt_tokens", t.prompt_tokens}, {"completion_tokens", t.completion_tokens}}},
         {"ms", t.ms}});
  }
  j["actions"] = actions;
  j["printed"] = printed;
  return j;
}

std::string EpisodeRecord::Key(const Json& r) {
  auto text = [&](const char* field) {
    const Json& v = r.at(field);
    return v.is_string() ? v.get<std::string>() : v.dump();
  };
  return text("task") + "|" + text("level") + "|" + text("seed") + "|" + text("modality") + "|" +
         text("planner");
}

}  // namespace i2a::agent
