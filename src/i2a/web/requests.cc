#include "i2a/web/requests.h"

#include <cstdio>
#include <optional>
#include <set>

namespace i2a::web {
namespace {

HttpError BadField(const std::string& name, const std::string& what) {
  return HttpError(400, "\"" + name + "\" " + what);
}

HttpError BadBody(const std::string& what) { return HttpError(400, "the request body " + what); }

// a value as the errors quote it: ASCII JSON, cut short
std::string Shown(const Json& v) {
  constexpr size_t kMax = 80;
  std::string text = v.dump(-1, ' ', true);
  return text.size() > kMax ? text.substr(0, kMax) + "..." : text;
}

// nlohmann's message without its prefix and without the "last read" bytes, which may be
// anything the client sent (not UTF-8, so not fit for a JSON answer)
std::string ParseProblem(const std::string& what) {
  std::string out = what;
  size_t read = out.find("; last read");
  if (read != std::string::npos) out.resize(read);
  size_t bracket = out.find("] ");
  if (out.rfind("[json.exception", 0) == 0 && bracket != std::string::npos)
    out.erase(0, bracket + 2);
  // the position is given as a byte offset instead
  size_t colon = out.find(": ");
  if (out.rfind("parse error", 0) == 0 && colon != std::string::npos) out.erase(0, colon + 2);
  return out;
}

std::string HexByte(unsigned char c) {
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02x", c);
  return hex;
}

// refuses, while the body is parsed, what the DOM parser would take silently: nesting deep
// enough to exhaust a thread's stack when the value is printed, and a key given twice (of
// which nlohmann would keep one)
class BodyChecks {
 public:
  bool operator()(int depth, Json::parse_event_t event, Json& parsed) {
    using E = Json::parse_event_t;
    if (event == E::object_start || event == E::array_start) {
      if (depth >= kMaxBodyDepth) {
        throw BadBody("is nested deeper than " + std::to_string(kMaxBodyDepth) + " levels");
      }
      keys_.emplace_back(event == E::object_start
                             ? std::optional<std::set<std::string>>(std::in_place)
                             : std::nullopt);
    } else if (event == E::object_end || event == E::array_end) {
      keys_.pop_back();
    } else if (event == E::key && !keys_.back()->insert(parsed.get<std::string>()).second) {
      throw BadBody("has the key \"" + parsed.get<std::string>() + "\" twice in one object");
    }
    return true;
  }

 private:
  // the keys seen in each open object (none for an array)
  std::vector<std::optional<std::set<std::string>>> keys_;
};

// an integer from `min` to `max`, whether JSON holds it signed or unsigned
std::optional<int64_t> IntegerIn(const Json& v, int64_t min, int64_t max) {
  if (v.is_number_unsigned()) {
    uint64_t u = v.get<uint64_t>();
    if (u > static_cast<uint64_t>(max)) return std::nullopt;
    return static_cast<int64_t>(u);
  }
  if (!v.is_number_integer()) return std::nullopt;
  int64_t i = v.get<int64_t>();
  if (i < min || i > max) return std::nullopt;
  return i;
}

// text from a person or a page: no control characters but tab and line ends
std::string TextField(const std::string& name, std::string text) {
  for (size_t i = 0; i < text.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
      char code[16];
      std::snprintf(code, sizeof code, "U+%04X", c);
      throw BadField(name, "holds the control character " + std::string(code) + " at byte " +
                               std::to_string(i + 1) + "; it must be plain text");
    }
  }
  return text;
}

// an optional string field; `fallback` when absent
std::string OptionalString(const Json& body, const std::string& name, std::string fallback) {
  if (!body.contains(name)) return fallback;
  if (!body[name].is_string()) throw BadField(name, "must be a string, got " + Shown(body[name]));
  return TextField(name, body[name].get<std::string>());
}

uint64_t Seed(const Json& body) {
  if (!body.contains("seed")) return 0;
  std::optional<int64_t> seed = IntegerIn(body["seed"], 0, static_cast<int64_t>(kMaxSeed));
  if (!seed) {
    throw BadField("seed", "must be an integer from 0 to " + std::to_string(kMaxSeed) + ", got " +
                               Shown(body["seed"]));
  }
  return static_cast<uint64_t>(*seed);
}

int Coordinate(const Json& click, const char* axis, size_t index) {
  std::optional<int64_t> v;
  if (click.is_object() && click.contains(axis)) v = IntegerIn(click[axis], INT32_MIN, INT32_MAX);
  if (!v) {
    throw BadField("clicks", "item " + std::to_string(index + 1) +
                                 " must be {\"row\": integer, \"col\": integer}, got " +
                                 Shown(click));
  }
  return static_cast<int>(*v);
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
    j = Json::parse(body, BodyChecks());
  } catch (const Json::parse_error& e) {
    std::string at = "at byte " + std::to_string(e.byte);
    size_t i = e.byte > 0 ? e.byte - 1 : 0;
    if (i < body.size() && static_cast<unsigned char>(body[i]) >= 0x80) {
      // which may be any byte: named, not quoted
      at += " (" + HexByte(static_cast<unsigned char>(body[i])) + "; a body is UTF-8 text)";
    }
    throw HttpError(400, "the request body: invalid JSON " + at + ": " + ParseProblem(e.what()));
  } catch (const Json::out_of_range& e) {
    throw BadBody("holds a number too large: " + ParseProblem(e.what()));
  }
  if (!j.is_object()) throw BadBody("must be a JSON object");
  return j;
}

std::string StringField(const Json& body, const std::string& name) {
  if (!body.contains(name)) throw BadField(name, "is missing");
  if (!body[name].is_string()) throw BadField(name, "must be a string, got " + Shown(body[name]));
  return TextField(name, body[name].get<std::string>());
}

EpisodeFields ReadEpisode(const Json& body, const Limits& limits) {
  EpisodeFields e;
  e.task = StringField(body, "task");
  e.level = OptionalString(body, "level", e.level);
  e.seed = Seed(body);
  e.modality = OptionalString(body, "modality", e.modality);
  e.instruction = OptionalString(body, "instruction", "");
  e.clicks = Clicks(body);
  if (!e.clicks.empty() && e.modality != "pointing") {
    throw BadField("clicks", "are for modality pointing, not " + e.modality);
  }
  e.program = OptionalString(body, "program", "");
  if (e.program.size() > limits.max_program_bytes) {
    throw HttpError(413, "the program is " + std::to_string(e.program.size()) +
                             " bytes; the limit is " + std::to_string(limits.max_program_bytes));
  }
  return e;
}

}  // namespace i2a::web
