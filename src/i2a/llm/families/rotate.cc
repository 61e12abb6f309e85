// rotate (03): an object by an angle, clockwise seen from above; <<imports>> brings `math` in
// when the angle is written in radians.
#include "i2a/llm/angles.h"
#include "i2a/llm/families/family_specs.h"
#include "i2a/llm/families/frame_parts.h"
#include "i2a/llm/families/readings.h"
#include "i2a/llm/object_phrases.h"

namespace i2a::llm::internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality == "text") {
    return {
        {Family::kRotate,
         Naming::kQuery,
         "Rotate the green letter G 120 degrees.",
         0,
         {{"imports", ""}, {"dragged_obj", "'the green letter G'"}, {"angle", "120"}}},
        {Family::kRotate,
         Naming::kQuery,
         "Spin the tiger letter M 0.5 radians anticlockwise.",
         0,
         {{"imports", "import math\n"},
          {"dragged_obj", "'the tiger letter M'"},
          {"angle", "-math.degrees(0.5)"}}},
    };
  }
  if (modality == "pointing") {
    return {{Family::kRotate,
             Naming::kPointing,
             "Rotate this object 150 degrees.",
             1,
             {{"imports", ""}, {"dragged_obj", "0"}, {"angle", "150"}}}};
  }
  return {{Family::kRotate,
           Naming::kQuery,
           "Rotate the {dragged_obj} 90 degrees.",
           0,
           {{"imports", ""}, {"dragged_obj", TemplateRef("dragged_obj")}, {"angle", "90"}}}};
}

Reading ReadRotate(const Tokens& t, size_t verb, int clicks) {
  size_t end = SentenceEnd(t, verb);
  size_t angle_at = end;
  std::optional<Angle> angle = FindAngle(t, verb + 1, end, &angle_at);
  if (!angle) CannotRead("it does not say by how much to rotate (an angle in degrees or radians)");
  size_t object_end = angle_at;
  for (size_t i = verb + 1; i < angle_at; ++i) {
    if (t[i].Is("by") || t[i].Is("clockwise") || t[i].Is("anticlockwise") ||
        t[i].Is("counterclockwise") || t[i].Is("counter") || t[i].Is("anti")) {
      object_end = i;
      break;
    }
  }
  Reading r;
  r.family = Family::kRotate;
  r.angle = *angle;
  ObjectReader objects(t, clicks);
  r.objects["dragged_obj"] = objects.Read(verb + 1, object_end, "dragged_obj");
  objects.CheckEveryClickUsed();
  return r;
}

bool Claims(const Cues& c) { return c.rotates; }

Reading Read(const Cues& c) { return ReadRotate(c.t, *c.rotate, c.clicks); }

}  // namespace

// ---- the rotate frame: its verbs and nouns, and a rotation said again as rotate's sentence ----

namespace {

constexpr const char* kRotateVerbs[] = {"rotate",  "spin",   "turn",  "twist",
                                        "revolve", "swivel", "pivot", "twirl"};
// an angle said as a noun phrase: "give X a 30 degree turn"
constexpr const char* kRotateNouns[] = {"turn", "rotation", "spin", "twist", "revolution"};
constexpr const char* kRotateAnchors[] = {"rotate", "revolve", "turn", "spin", "swivel"};
constexpr frames::Lexicon kRotateLexicons[] = {
    {frames::Frame::kRotate, "rotate", kRotateVerbs, {}, kRotateAnchors, /*opens_clause=*/true}};

bool IsNumberWord(const Token& t) {
  static const char* const kNumbers[] = {
      "zero",  "one",     "two",    "three",   "four",    "five",    "six",     "seven",
      "eight", "nine",    "ten",    "fifteen", "twenty",  "thirty",  "forty",   "fifty",
      "sixty", "seventy", "eighty", "ninety",  "hundred", "pi",      "quarter", "half",
      "third", "thirds",  "fifth",  "sixth",   "eighth",  "twelfth", "quarters"};
  return t.kind == Token::Kind::kNumber || IsWordOf(t, kNumbers);
}

// where the sentence that holds clause `c` starts
size_t SentenceStart(const Tokens& t, const frames::Clause& c) {
  size_t from = c.span.from;
  while (from > 0 && !t[from - 1].EndsSentence()) --from;
  return from;
}

// a rotate verb or noun ("a 30 degree turn") with an angle in its sentence
const frames::Clause* RotateClause(const frames::Reader& r) {
  const Tokens& t = r.tokens();
  for (const frames::Clause& c : r.clauses()) {
    size_t end = SentenceEnd(t, c.span.from);
    bool angle = false, rotation = false;
    for (size_t i = SentenceStart(t, c); i < end; ++i) {
      angle |= IsNumberWord(t[i]);
      rotation |= IsWordOf(t[i], kRotateVerbs) || IsWordOf(t[i], kRotateNouns);
    }
    if (angle && rotation) return &c;
  }
  return nullptr;
}

bool FrameAsks(const frames::Reader& r) { return RotateClause(r) || r.Has(frames::Frame::kRotate); }

// the object (a pronoun only when the user clicked), then the angle and its sense from the
// rest of the sentence
std::string FrameSays(const frames::Reader& r, Rephrasing& out) {
  const frames::Clause* c = RotateClause(r);
  if (!c) {
    out.reading = "rotate";
    out.question = "by how much should it be rotated (an angle in degrees or radians)?";
    return "";
  }
  const Tokens& t = r.tokens();
  size_t from = SentenceStart(t, *c), end = SentenceEnd(t, c->span.from);
  frames::Phrase object;
  for (size_t k = from; k < end && object.empty();) {
    frames::Phrase p = frames::FindPhrase(t, k, end);
    if (p.empty()) break;
    bool pronoun =
        p.kind == frames::Phrase::Kind::kPronoun || p.kind == frames::Phrase::Kind::kPointing;
    if (!pronoun || r.clicks() > 0) object = p;
    k = p.span.to;
  }
  if (object.empty()) {
    out.question = "which object should be rotated?";
    return "";
  }
  std::string rest;
  for (size_t i = from; i < end; ++i) {
    if (i >= object.span.from && i < object.span.to) continue;
    if (IsNumberWord(t[i]) || t[i].IsPunct('-') || t[i].IsPunct('/') || t[i].IsPunct('*') ||
        t[i].kind == Token::Kind::kWord) {
      rest += " " + Join(t, i, i + 1);
    }
  }
  // "this one" is said as "this": "one" would read as a number of degrees
  std::string said = object.kind == frames::Phrase::Kind::kPointing
                         ? Join(t, object.span.from, object.span.from + 1)
                         : frames::Text(t, object);
  out.reading = "rotate: object " + said + ", angle from '" + rest.substr(1) + "'";
  return "rotate " + said + " by" + rest + ".";
}

constexpr frames::Words kRotateKnown[] = {kRotateNouns};
constexpr frames::Part kFramePart = {kRotateLexicons, kRotateKnown, 60, &FrameAsks, &FrameSays};

}  // namespace

const FamilySpec& RotateFamily() {
  static const FamilySpec spec = {
      Family::kRotate, "rotate", "rotate", "rotate.py", "rotate_pointing.py", &Examples,
      "rotate",        8,        &Claims,  &Read,       &kFramePart};
  return spec;
}

}  // namespace i2a::llm::internal
