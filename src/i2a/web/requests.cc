#include "i2a/web/requests.h"

namespace i2a::web {
namespace {

HttpError BadField(const std::string& name, const std::string& what) {
  return HttpError(400, "\"" + name + "\" " + what);
}

// an optional string field; `fallback` when absent
std::string OptionalString(const Json& body, const std::string& name, std::string fallback) {
  if (!body.contains(name)) return fallback;
  if (!body[name].is_string()) throw BadField(name, "must be a string");
  return body[name].get<std::string>();
}

uint64_t Seed(const Json& body) {
  if (!body.contains("seed")) return 0;
  const Json& v = body["seed"];
  bool in_range = (v.is_number_unsigned() && v.get<uint64_t>() <= kMaxSeed) ||
                  (v.is_number_integer() && v.get<int64_t>() >= 0 &&
                   static_cast<uint64_t>(v.get<int64_t>()) <= kMaxSeed);
  if (!in_range) {
    throw BadField(
        "seed", "must be an integer from 0 to " + std::to_string(kMaxSeed) + ", got " + v.dump());
  }
  return v.get<uint64_t>();
}

int Coordinate(const Json& click, const char* axis, size_t index) {
  const Json* v = click.is_object() && click.contains(axis) ? &click[axis] : nullptr;
  if (!v || !v->is_number_integer() || v->get<int64_t>() < INT32_MIN ||
      v->get<int64_t>() > INT32_MAX) {
    throw BadField("clicks", "item " + std::to_string(index + 1) +
                                 " must be {\"row\": integer, \"col\": integer}, got " +
                                 click.dump());
  }
  return static_cast<int>(v->get<int64_t>());
}

std::vector<perception::Point> Clicks(const Json& body) {
  if (!body.contains("clicks")) return {};
  const Json& list = body["clicks"];
  if (!list.is_array()) throw BadField("clicks", "must be a list of {\"row\", \"col\"}");
  std::vector<perception::Point> out;
  for (size_t i = 0; i < list.size(); ++i) {
    out.push_back({Coordinate(list[i], "row", i), Coordinate(list[i], "col", i)});
  }
  return out;
}

}  // namespace

Json ParseBody(const std::string& body) {
  Json j;
  try {
    j = ParseJson(body, "the request body");
  } catch (const InputError& e) {
    throw HttpError(400, e.what());
  }
  if (!j.is_object()) throw HttpError(400, "the request body must be a JSON object");
  return j;
}

std::string StringField(const Json& body, const std::string& name) {
  if (!body.contains(name)) throw BadField(name, "is missing");
  if (!body[name].is_string()) throw BadField(name, "must be a string");
  return body[name].get<std::string>();
}

agent::EpisodeOptions EpisodeRequest(const Json& body, const agent::EpisodeOptions& defaults,
                                     const Limits& limits) {
  agent::EpisodeOptions o = defaults;
  o.task = StringField(body, "task");
  o.level = OptionalString(body, "level", "L1");
  o.seed = Seed(body);
  o.modality = OptionalString(body, "modality", "multi");
  o.instruction = OptionalString(body, "instruction", "");
  o.clicks = Clicks(body);
  if (!o.clicks.empty() && o.modality != "pointing") {
    throw BadField("clicks", "are for modality pointing, not " + o.modality);
  }
  o.program = OptionalString(body, "program", "");
  if (o.program.size() > limits.max_program_bytes) {
    throw HttpError(413, "the program is " + std::to_string(o.program.size()) +
                             " bytes; the limit is " + std::to_string(limits.max_program_bytes));
  }
  return o;
}

}  // namespace i2a::web
