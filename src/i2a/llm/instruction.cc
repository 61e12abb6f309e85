#include "i2a/llm/instruction.h"

#include <map>
#include <optional>
#include <vector>

#include "i2a/llm/angles.h"
#include "i2a/llm/families/families.h"
#include "i2a/llm/families/readings.h"
#include "i2a/llm/frames.h"
#include "i2a/llm/lexicon.h"
#include "i2a/llm/limits.h"
#include "i2a/llm/spelling.h"
#include "i2a/llm/tokens.h"
#include "i2a/llm/writer.h"

namespace i2a::llm {
namespace {

// ---- corrections and cancellations ----

// what names a request: "ignore that request", "disregard the last instruction"
const char* const kAskedWords[] = {"request", "instruction", "instructions", "order", "command",
                                   "task",    "previous",    "last",         "above"};

// the tokens after the last correction ("use this one:", "instead:", "I meant"), or all
Tokens FollowCorrection(const Tokens& t) {
  static const std::vector<std::vector<std::string>> kMarkers = {{"use", "this", "one"},
                                                                 {"use", "this", "instead"},
                                                                 {"use", "this"},
                                                                 {"instead"},
                                                                 {"i", "meant"},
                                                                 {"correction"},
                                                                 {"no", "wait"},
                                                                 {"scratch", "that"},
                                                                 {"on", "second", "thought"},
                                                                 {"actually"},
                                                                 {"oops"},
                                                                 {"or", "rather"},
                                                                 {"ignore", "that"},
                                                                 {"disregard", "that"},
                                                                 {"forget", "that"},
                                                                 {"make", "that"}};
  size_t from = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    for (const auto& m : kMarkers) {
      if (!MatchesAt(t, i, m)) continue;
      size_t after = i + m.size();
      if (after < t.size() && t[after].Is("of")) continue;  // "instead of that"
      // "ignore that request.": what is taken back, named, is no new instruction
      while (after < t.size() &&
             (t[after].kind == Token::Kind::kPunct || IsWordOf(t[after], kAskedWords))) {
        ++after;
      }
      // "put it there instead." ends on the marker: nothing follows to replace the rest
      bool words_follow = false;
      for (size_t k = after; k < t.size(); ++k) words_follow |= t[k].kind != Token::Kind::kPunct;
      if (words_follow) from = after;
      break;
    }
  }
  return Tokens(t.begin() + static_cast<long>(from), t.end());
}

// "ignore that request", "disregard all of it", "forget about it": what was asked is taken back
bool TakenBack(const Tokens& t, size_t i) {
  static const char* const kWhat[] = {"that", "this", "it", "everything", "all", "my", "the"};
  bool ignore = t[i].Is("ignore") || t[i].Is("disregard") ||
                (t[i].Is("forget") && i + 1 < t.size() && t[i + 1].Is("about"));
  size_t k = t[i].Is("forget") ? i + 2 : i + 1;
  if (!ignore || k >= t.size() || !IsWordOf(t[k], kWhat)) return false;
  // "ignore the red one and put ...": an object to leave, not the request
  return !t[k].Is("the") || (k + 1 < t.size() && IsWordOf(t[k + 1], kAskedWords));
}

// "stop before the line", "halt at {constraint}": where to stop, not a cancellation
bool SaysWhereToStop(const Tokens& t, size_t i) {
  static const char* const kWhere[] = {"before", "at",   "short", "just", "right",
                                       "once",   "when", "as",    "after"};
  return (t[i].Is("stop") || t[i].Is("halt")) && i + 1 < t.size() && IsWordOf(t[i + 1], kWhere);
}

bool Cancels(const Tokens& t) {
  for (size_t i = 0; i < t.size(); ++i) {
    if (SaysWhereToStop(t, i)) continue;
    if (IsWordOf(t[i], lexicon::kCancelWords) || MatchesAt(t, i, {"never", "mind"}) ||
        MatchesAt(t, i, {"forget", "it"}) || MatchesAt(t, i, {"do", "nothing"}) ||
        MatchesAt(t, i, {"dont", "do"}) || MatchesAt(t, i, {"do", "not", "do"}) ||
        MatchesAt(t, i, {"scratch", "that"}) || MatchesAt(t, i, {"dont", "bother"}) ||
        TakenBack(t, i)) {
      return true;
    }
  }
  return false;
}

template <size_t N>
std::vector<std::string> ListOf(const char* const (&list)[N]) {
  return {std::begin(list), std::end(list)};
}

}  // namespace

const ReaderWords& InstructionWords() {
  static const ReaderWords words{ListOf(lexicon::kPutVerbs), ListOf(lexicon::kRotateVerbs),
                                 ListOf(lexicon::kPrepositions)};
  return words;
}

// ---- the choice of family ----

Cues FindCues(const Tokens& t, int clicks) {
  Cues c{t, clicks};
  c.rotate = FindWord(t, lexicon::kRotateVerbs);
  c.put = FindWord(t, lexicon::kPutVerbs);
  size_t angle_at = 0;
  // "turn" with no angle beside a put verb is not a rotation ("put it in, then turn back")
  c.rotates = c.rotate && (!c.put || FindAngle(t, *c.rotate + 1, t.size(), &angle_at));
  c.motion = FindWord(t, lexicon::kMotionWords);
  c.order = FindWord(t, lexicon::kOrderWords);
  c.direction = FindWord(t, lexicon::kDirectionWords);
  c.same = internal::SameAttribute(t);
  // a rotation shown by pairs of images and said by no angle; put beside it is task 17's "then
  // turn back" (checked first: twist's examples say "from ... to")
  c.twists = c.rotate && !c.put && Placeholders(t, 0, t.size()).size() >= 2 &&
             !FindAngle(t, 0, t.size(), &angle_at);
  c.sweep = FindWord(t, lexicon::kSweepVerbs);
  c.rearrange = FindWord(t, lexicon::kRearrangeVerbs);
  return c;
}

namespace {

// the family `t` reads like, read by that family's reading: the first family in the table
// whose claim takes the instruction's cues (the families that name more than a put claim
// before a put does); throws WriteFailure
Reading ReadFamily(const Tokens& t, int clicks, const std::string& text) {
  Cues cues = FindCues(t, clicks);
  const FamilySpec* reader = nullptr;
  for (const FamilySpec* spec : FamilyReaders()) {
    if (spec->claims(cues)) {
      reader = spec;
      break;
    }
  }
  if (!reader) CannotRead("no action it knows (put, rotate, rearrange, ...) in '" + text + "'");
  Reading r = reader->read(cues);
  r.pointing = clicks > 0;
  for (const auto& [role, ref] : r.objects) {
    if ((ref.kind == ObjectRef::Kind::kClick) != r.pointing) {
      if (!r.pointing) CannotRead("'this' or 'that' needs the user's clicks (pointing mode)");
      Refuse("the user clicked, but the " + role + " is named otherwise");
    }
  }
  return r;
}

// why neither reading took the instruction: the family reading's reason, then what the frames
// made of it, the words they could not place and what they would need
[[noreturn]] void CannotReadEither(const WriteFailure& family, const Rephrasing& frames) {
  std::string why = family.what();
  if (!frames.reading.empty()) why += "; read as " + frames.reading;
  if (!frames.unplaced.empty()) {
    why += "; words it could not place:";
    for (const std::string& w : frames.unplaced) why += " '" + w + "'";
  }
  if (!frames.question.empty()) why += "; " + frames.question;
  throw WriteFailure(why);
}

// a person's phrasing, read by its frames and said again as its family's sentence
Reading ReadByFrames(const Tokens& t, int clicks, const std::string& text,
                     const WriteFailure& family) {
  Rephrasing frames = Rephrase(t, clicks);
  if (!frames.tokens) {
    RefuseUnknownThings(t, 0, t.size(), /*phrase=*/false);
    CannotReadEither(family, frames);
  }
  try {
    Reading r = ReadFamily(*frames.tokens, clicks, text);
    r.rephrased = Join(*frames.tokens, 0, frames.tokens->size());
    return r;
  } catch (const Refusal&) {
    throw;
  } catch (const WriteFailure& again) {
    CannotReadEither(again, frames);
  }
}

}  // namespace

Reading ReadInstruction(const std::string& text, int clicks) {
  // defined words are read before spelling is corrected: they are nobody's misspelling
  // and so are the made-up adjectives its examples compare by. The comparisons are taken
  // first: "compared with {b}, {a} is kobar" defines no noun "kobar"
  internal::Comparisons compared;
  bool less = false;
  Tokens all =
      internal::ApplyDefinitions(internal::TakeComparisons(Tokenize(text), &compared, &less));
  PlaceWords(all);
  CorrectSpelling(all);
  Tokens t = FollowCorrection(all);
  if (t.empty()) CannotRead("it is empty");
  internal::RefuseUnknownComparisons(t);
  Reading r;
  if (Cancels(t)) {
    r.cancelled = Join(t, 0, t.size());
    return r;
  }
  // VIMA's sentences and those near them are read by their family's reading; the rest by
  // their frames
  try {
    r = ReadFamily(t, clicks, text);
  } catch (const Refusal&) {
    throw;
  } catch (const WriteFailure& family) {
    r = ReadByFrames(t, clicks, text, family);
  }
  RefuseWhatItCannotDo(t, r);
  if (!compared.word.empty()) internal::ComparedPut(compared, less, r);
  return r;
}

namespace {

std::string RefText(const ObjectRef& ref) {
  switch (ref.kind) {
    case ObjectRef::Kind::kPlaceholder:
      return "{" + ref.text + "}";
    case ObjectRef::Kind::kClick:
      return "click " + std::to_string(ref.click + 1);
    case ObjectRef::Kind::kText:
      return ref.text;
  }
  return "";
}

// the slot names of the object roles
const char* SlotName(const std::string& role) {
  static const std::map<std::string, const char*> names = {
      {"dragged_obj", "object"},     {"base_obj", "target"},   {"base_obj_1", "target"},
      {"base_obj_2", "then target"}, {"swept_obj", "objects"}, {"bounds", "zone"},
      {"constraint", "line"}};
  auto it = names.find(role);
  return it == names.end() ? "object" : it->second;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> ReadingSlots(const Reading& r) {
  if (!r.cancelled.empty()) return {{"frame", "cancel"}, {"cancelled", r.cancelled}};
  std::vector<std::pair<std::string, std::string>> out = {{"frame", FamilyOf(r.family).frame}};
  for (const char* role : {"dragged_obj", "swept_obj", "base_obj", "base_obj_1", "base_obj_2",
                           "bounds", "constraint"}) {
    if (auto it = r.objects.find(role); it != r.objects.end()) {
      out.push_back({SlotName(role), RefText(it->second)});
    }
  }
  if (r.family == Family::kSweep)
    out.push_back({"count", r.count ? std::to_string(r.count) : "all"});
  if (!r.dragged_texture.empty()) out.push_back({"texture", r.dragged_texture});
  if (!r.base_texture.empty()) out.push_back({"target texture", r.base_texture});
  if (!r.scene.empty()) out.push_back({"scene", "{" + r.scene + "}"});
  if (r.family == Family::kRotate) {
    out.push_back({"angle", r.angle.written + (r.angle.radians ? " radians" : " degrees")});
  }
  if (r.restore || r.family == Family::kRearrangeRestore) out.push_back({"restore", "yes"});
  if (!r.direction.empty()) out.push_back({"direction", r.direction});
  std::string frames;
  for (const std::string& f : r.frames) frames += (frames.empty() ? "{" : " {") + f + "}";
  if (!frames.empty()) out.push_back({"frames", frames});
  std::string demos;
  for (const auto& [a, b] : r.demos)
    demos += (demos.empty() ? "" : ", ") + ("{" + a + "} {" + b + "}");
  if (!demos.empty()) out.push_back({"examples", demos});
  if (r.less) out.push_back({"less", "yes"});
  if (!r.rephrased.empty()) out.push_back({"rephrased", r.rephrased});
  return out;
}

std::string DescribeReading(const Reading& reading) {
  std::vector<std::pair<std::string, std::string>> slots = ReadingSlots(reading);
  std::string out = slots[0].second + ":";
  for (size_t i = 1; i < slots.size(); ++i) {
    out += (i > 1 ? ", " : " ") + slots[i].first + " " + slots[i].second;
  }
  return out;
}

namespace {

const char* RefKind(ObjectRef::Kind kind) {
  switch (kind) {
    case ObjectRef::Kind::kPlaceholder:
      return "placeholder";
    case ObjectRef::Kind::kText:
      return "text";
    case ObjectRef::Kind::kClick:
      return "click";
  }
  return "unknown";
}

}  // namespace

Json ReadingJson(const Reading& r) {
  std::vector<std::pair<std::string, std::string>> slots = ReadingSlots(r);
  Json out;
  out["frame"] = slots[0].second;
  out["slots"] = Json::object();
  for (size_t i = 1; i < slots.size(); ++i) out["slots"][slots[i].first] = slots[i].second;
  out["family"] = FamilyOf(r.family).name;
  out["objects"] = Json::object();
  for (const auto& [role, ref] : r.objects) {
    out["objects"][role] = {{"kind", RefKind(ref.kind)}, {"text", ref.text}, {"click", ref.click}};
  }
  out["scene"] = r.scene;
  out["dragged_texture"] = r.dragged_texture;
  out["base_texture"] = r.base_texture;
  out["angle"] = {
      {"value", r.angle.value}, {"radians", r.angle.radians}, {"written", r.angle.written}};
  out["restore"] = r.restore;
  out["frames"] = r.frames;
  out["direction"] = r.direction;
  out["demos"] = Json::array();
  for (const auto& [a, b] : r.demos) out["demos"].push_back({a, b});
  out["count"] = r.count;
  out["less"] = r.less;
  out["pointing"] = r.pointing;
  out["cancelled"] = r.cancelled;
  out["rephrased"] = r.rephrased;
  return out;
}

}  // namespace i2a::llm
