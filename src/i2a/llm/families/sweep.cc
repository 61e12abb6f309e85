// sweep (12, 13): push some objects of one look into a zone without the pushed ones touching a
// line. The program reads everything from the masks: the objects of the swept object's mean
// colour (a small object's texture blurs in the top view), plain or textured as the swept object
// looks at their size (MaskTexture), the likest first, the zone's open side (from the mask's
// centroid towards its box's centre), and whether the line lies across the zone (or, drawn over
// it, is one mask with it: the places are then just inside the open side) or outside it (the
// places are then in its middle). Each object goes to a free place by PlanPush, the API's motion
// planning round the line's mask and past the other objects; after each object the robot looks
// again.
#include <algorithm>
#include <cmath>

#include "i2a/llm/angles.h"
#include "i2a/llm/families/family_specs.h"
#include "i2a/llm/families/frame_parts.h"
#include "i2a/llm/families/readings.h"
#include "i2a/llm/lexicon.h"
#include "i2a/llm/object_phrases.h"

namespace i2a::llm {

std::string CountSlot(int count) { return std::to_string(count); }

namespace internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality == "text") {
    return {{Family::kSweep,
             Naming::kQuery,
             "Sweep all red small blocks into the blue three-sided rectangle without exceeding "
             "the green line.",
             0,
             {{"swept_obj", "'the red small block'"},
              {"bounds", "'the blue three-sided rectangle'"},
              {"constraint", "'the green line'"},
              {"count", CountSlot(0)}}}};
  }
  if (modality == "pointing") return {};
  return {{Family::kSweep,
           Naming::kQuery,
           "Sweep any {swept_obj} into {bounds} without exceeding {constraint}.",
           0,
           {{"swept_obj", TemplateRef("swept_obj")},
            {"bounds", TemplateRef("bounds")},
            {"constraint", TemplateRef("constraint")},
            {"count", CountSlot(1)}}}};
}

const char* const kSweepAll[] = {"all", "every", "each"};

// a plural object description names its singular: "the red small blocks" -> "the red small
// block"
std::string Singular(const std::string& text) {
  size_t last = text.rfind(' ') + 1;
  std::string word = text.substr(last);
  bool plural = word.size() > 1 && word.back() == 's' &&
                CatalogueWords().count(word.substr(0, word.size() - 1)) > 0;
  return plural ? text.substr(0, text.size() - 1) : text;
}

// "Sweep {det} {swept_obj} into {bounds} without exceeding {constraint}.": how many (all, any,
// one of, two ...) right after the verb, the objects up to the preposition, the zone up to
// "without", and the line after the word for how it is kept clear
Reading ReadSweep(const Tokens& t, size_t verb, int clicks) {
  if (clicks > 0) CannotRead("a sweep names its objects, zone and line, not by pointing");
  size_t end = SentenceEnd(t, verb);
  Reading r;
  r.family = Family::kSweep;
  size_t from = verb + 1;
  bool all = false;
  int count = 0;
  for (; from < end; ++from) {
    size_t used = 0;
    std::optional<double> n = t[from].kind == Token::Kind::kNumber
                                  ? std::optional<double>(t[from].number)
                                  : NumberInWords(t, from, &used);
    if (IsWordOf(t[from], kSweepAll)) {
      all = true;
    } else if (n && *n >= 1 && *n == std::floor(*n)) {
      count = static_cast<int>(*n);
    } else if (IsWordOf(t[from], lexicon::kSweepOne)) {
      count = std::max(count, 1);
    } else if (!t[from].Is("of") && !t[from].Is("the")) {
      break;
    }
  }
  r.count = all ? 0 : count;
  std::optional<size_t> prep = FindWord(t, lexicon::kPrepositions, from, end);
  if (!prep) CannotRead("it does not say where to sweep the objects (into ...)");
  std::optional<size_t> without = std::nullopt;
  for (size_t i = *prep; i < end && !without; ++i) {
    bool negated = t[i].Is("not") || t[i].Is("dont") || t[i].Is("never");
    // "not to cross", "don't ever touch"
    size_t limit = i + 1 < end && (t[i + 1].Is("to") || t[i + 1].Is("ever")) ? i + 2 : i + 1;
    if (t[i].Is("without") ||
        (negated && limit < end && IsWordOf(t[limit], lexicon::kSweepLimits))) {
      without = i;
    }
  }
  if (!without)
    CannotRead("it does not say which line the objects must keep clear of (without ...)");
  std::optional<size_t> limit = FindWord(t, lexicon::kSweepLimits, *without, end);
  if (!limit) CannotRead("it does not say how the objects keep clear of the line (exceeding ...)");
  ObjectReader objects(t, 0);
  ObjectRef swept = objects.Read(from, *prep, "dragged_obj");
  if (swept.kind == ObjectRef::Kind::kText) swept.text = Singular(swept.text);
  r.objects["swept_obj"] = swept;
  // "... into {bounds} and don't touch {constraint}": the joiner is no part of the zone
  size_t bounds_end = *without;
  while (bounds_end > *prep + 1 && (t[bounds_end - 1].Is("and") || t[bounds_end - 1].Is("but") ||
                                    t[bounds_end - 1].kind == Token::Kind::kPunct)) {
    --bounds_end;
  }
  r.objects["bounds"] = objects.Read(*prep + 1, bounds_end, "base_obj");
  r.objects["constraint"] = objects.Read(*limit + 1, end, "base_obj");
  return r;
}

bool Claims(const Cues& c) { return c.sweep && !c.put; }

Reading Read(const Cues& c) { return ReadSweep(c.t, *c.sweep, c.clicks); }

}  // namespace

// ---- the sweep frame: its verbs and the cues of a line kept clear, and a sweep said again as
// sweep's sentence ----

namespace {

constexpr const char* kSweepVerbs[] = {"sweep", "push", "brush", "shove", "nudge", "scoot"};
constexpr const char* kSweepAnchors[] = {"sweep", "push", "brush", "shove"};
constexpr frames::Lexicon kSweepLexicons[] = {
    {frames::Frame::kSweep, "sweep", kSweepVerbs, {}, kSweepAnchors, /*opens_clause=*/true}};
// how a sweep keeps a line clear: "without exceeding", "but don't go past", "staying clear of"
constexpr const char* kLimitCues[] = {
    "without", "not",     "dont",    "never",     "avoid",   "avoiding", "clear", "short",
    "past",    "beyond",  "exceed",  "exceeding", "cross",   "crossing", "touch", "touching",
    "behind",  "before",  "limit",   "boundary",  "border",  "off",      "over",  "none",
    "no",      "contact", "keeping", "away",      "staying", "stay"};
constexpr frames::Words kSweepKnown[] = {kLimitCues};
// how many objects: "all", "two of the"
constexpr const char* kSweepCounts[] = {"all",  "any", "one",   "two",  "three", "four",
                                        "five", "of",  "every", "each", "single"};

// a line kept clear, said by a negation before a verb of going past it ("don't exceed the line")
bool KeepsLineClear(const Tokens& t) {
  static const char* const kNegations[] = {"dont", "not", "never", "without"};
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    size_t verb = i + 1 < t.size() && t[i + 1].Is("to") ? i + 2 : i + 1;
    if (IsWordOf(t[i], kNegations) && verb < t.size() && IsWordOf(t[verb], lexicon::kSweepLimits)) {
      return true;
    }
    // "no contact with the line", "none of it over the line"
    if ((t[i].Is("no") && t[i + 1].Is("contact")) || (t[i].Is("none") && t[i + 1].Is("of"))) {
      return true;
    }
  }
  return false;
}

// a sweep verb, or a move said without one whose line is kept clear ("every small block ->
// the rectangle, don't exceed the line"): only a sweep keeps a line clear
bool FrameAsks(const frames::Reader& r) {
  return r.Has(frames::Frame::kSweep) || KeepsLineClear(r.tokens());
}

// the clause of the sweep: its verb's, or the first that names a place
const frames::Clause& SweepClause(const frames::Reader& r) {
  auto sweep = std::find_if(r.clauses().begin(), r.clauses().end(), [](const frames::Clause& c) {
    return c.frame == frames::Frame::kSweep;
  });
  if (sweep != r.clauses().end()) return *sweep;
  auto placed = std::find_if(r.clauses().begin(), r.clauses().end(),
                             [](const frames::Clause& c) { return !c.target.empty(); });
  return placed != r.clauses().end() ? *placed : r.clauses().front();
}

// the objects of the first sweep and how many, its zone, and the line: the last object named
// after a cue of keeping clear of it
std::string FrameSays(const frames::Reader& r, Rephrasing& out) {
  const Tokens& t = r.tokens();
  const frames::Clause& sweep = SweepClause(r);
  // where the sweep's verb stands, or its clause starts when it has none
  size_t verb = sweep.verb == std::string::npos ? sweep.span.from : sweep.verb;
  frames::Phrase objects = sweep.object, bounds = sweep.target;
  // "Into {bounds}, sweep ...": the zone said before the sweep
  if (size_t into = FindWordAt(t, lexicon::kPrepositions, 0, sweep.span.from); bounds.empty()) {
    if (into != std::string::npos) bounds = frames::FindPhrase(t, into + 1, sweep.span.from);
  }
  // the count words before the objects, wherever they stand
  std::string count;
  // "The blue small blocks, all of them, should be swept into ...": the objects said first
  if (objects.empty() && sweep.verb != std::string::npos) {
    size_t from = verb;
    while (from > 0 && !t[from - 1].EndsSentence()) --from;
    frames::Phrase before = frames::FindPhrase(t, from, verb);
    if (before.kind == frames::Phrase::Kind::kWords ||
        before.kind == frames::Phrase::Kind::kImage) {
      objects = before;
    }
  }
  size_t i = objects.empty() ? verb + 1 : objects.span.from;
  size_t first = i;
  while (first > 0 && (IsWordOf(t[first - 1], kSweepCounts) || t[first - 1].Is("the"))) --first;
  for (size_t k = first; k < i; ++k) count += t[k].text + " ";
  size_t cue = FindWordAt(t, kLimitCues, bounds.empty() ? i : bounds.span.to, t.size());
  frames::Phrase line;
  for (size_t k = cue; k < t.size();) {
    frames::Phrase p = frames::FindPhrase(t, k, t.size());
    if (p.empty()) break;
    // "... the blue line so you never touch it": the line, not the pronoun that stands for it
    if (p.kind != frames::Phrase::Kind::kPronoun || line.empty()) line = p;
    k = p.span.to;
  }
  // "Without touching {constraint}, sweep ...", "Don't touch {constraint} while you sweep ...":
  // the line said before the sweep
  if (size_t before = FindWordAt(t, kLimitCues, 0, verb); line.empty()) {
    if (before != std::string::npos) line = frames::FindPhrase(t, before, verb);
    // "The line must not be exceeded while you sweep ...": the line is the subject of its limit
    if (line.empty() && before != std::string::npos) line = frames::FindPhrase(t, 0, before);
    // "I don't want any {swept_obj} swept ...": the objects said first are no line
    if (!line.empty() && !objects.empty() && line.span.from == objects.span.from) line = {};
  }
  // "...; the line must not be exceeded": the line is the subject of its limit
  if (line.empty() && cue != std::string::npos) {
    size_t subject = cue;
    while (subject > 0 && !t[subject - 1].EndsSentence() && !t[subject - 1].IsPunct(',')) {
      --subject;
    }
    if (subject >= (bounds.empty() ? i : bounds.span.to)) {
      line = frames::FindPhrase(t, subject, cue);
    }
  }
  auto said = [&t](const frames::Phrase& p) { return p.empty() ? "?" : frames::Text(t, p); };
  out.reading = "sweep: objects " + (objects.empty() ? "?" : count + said(objects)) + ", zone " +
                said(bounds) + ", line " + said(line);
  if (objects.empty()) out.question = "which objects should be swept?";
  if (bounds.empty()) out.question = "into which zone should they be swept?";
  if (line.empty()) out.question = "which line must they keep clear of?";
  if (!out.question.empty()) return "";
  return "sweep " + count + said(objects) + " into " + said(bounds) + " without exceeding " +
         said(line) + ".";
}

constexpr frames::Part kFramePart = {kSweepLexicons, kSweepKnown, 50, &FrameAsks, &FrameSays};

}  // namespace

const FamilySpec& SweepFamily() {
  static const FamilySpec spec = {Family::kSweep, "sweep",    "sweep_without_exceeding",
                                  "sweep.py",     nullptr,    &Examples,
                                  "sweep",        2,          &Claims,
                                  &Read,          &kFramePart};
  return spec;
}

}  // namespace internal
}  // namespace i2a::llm
