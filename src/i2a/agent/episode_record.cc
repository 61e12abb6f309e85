#include "i2a/agent/episode_record.h"

namespace i2a::agent {
namespace {

Json TranscriptJson(const speech::Transcript& t) {
  return {{"text", t.text},
          {"confidence", t.confidence ? Json(*t.confidence) : Json(nullptr)},
          {"asr", t.asr},
          {"ms", t.ms}};
}

Json VerificationJson(const Verification& v) {
  Json checks = Json::array();
  for (const api::CheckNote& c : v.checks) {
    checks.push_back({{"function", c.function}, {"looked", c.looked}, {"decided", c.decided}});
  }
  return {{"attempt", v.attempt}, {"done", v.done ? Json(*v.done) : Json(nullptr)},
          {"why", v.why},         {"error", v.error ? Json(*v.error) : Json(nullptr)},
          {"checks", checks},     {"seen", v.seen}};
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
  j["verifications"] = Json::array();
  for (const Verification& v : verifications) j["verifications"].push_back(VerificationJson(v));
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
