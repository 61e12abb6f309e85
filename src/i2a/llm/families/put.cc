// put (01, and 07's made-up nouns): an object into a base. put.py finds both by queries, the base
// first so that the object to move is another one; put_pointing.py takes them from the clicks.
#include <algorithm>
#include <optional>

#include "i2a/llm/families/family_specs.h"
#include "i2a/llm/families/frame_parts.h"
#include "i2a/llm/families/readings.h"
#include "i2a/llm/lexicon.h"
#include "i2a/llm/object_phrases.h"

namespace i2a::llm::internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality == "text") {
    return {
        {Family::kPut,
         Naming::kQuery,
         "Put the red and yellow stripe heart into the blue bowl.",
         0,
         {{"dragged_obj", "'the red and yellow stripe heart'"}, {"base_obj", "'the blue bowl'"}}}};
  }
  if (modality == "pointing") {
    return {{Family::kPut,
             Naming::kPointing,
             "Put this object into that one.",
             2,
             {{"dragged_obj", "0"}, {"base_obj", "1"}}}};
  }
  return {
      {Family::kPut,
       Naming::kQuery,
       "Put the {dragged_obj} into the {base_obj}.",
       0,
       {{"dragged_obj", TemplateRef("dragged_obj")}, {"base_obj", TemplateRef("base_obj")}}},
      {Family::kPut,
       Naming::kQuery,
       "This is a dax {dragged_obj_1}. This is a wug {base_obj}. Put a dax into a wug.",
       0,
       {{"dragged_obj", TemplateRef("dragged_obj_1")}, {"base_obj", TemplateRef("base_obj")}},
       "novel_noun"},
  };
}

Reading ReadPutFromScene(const Tokens& t, size_t verb, size_t prep, const TokenSpan& base,
                         const std::string& scene) {
  Reading r;
  r.family = Family::kPutFromScene;
  r.scene = scene;
  size_t in_scene = verb + 1;
  while (in_scene < prep && !(IsWordOf(t[in_scene], lexicon::kPrepositions) ||
                              t[in_scene].Is("from") || t[in_scene].Is("of"))) {
    ++in_scene;
  }
  ObjectReader objects(t, 0);
  ObjectRef dragged = objects.Read(verb + 1, in_scene, "dragged_obj");
  ObjectRef target = objects.Read(base.from, base.to, "base_obj");
  if (dragged.kind != ObjectRef::Kind::kText || target.kind != ObjectRef::Kind::kText) {
    CannotRead("an object seen in a scene image must be named by its texture");
  }
  r.dragged_texture = dragged.text.substr(4);  // without "the "
  r.base_texture = target.text.substr(4);
  return r;
}

Reading ReadPut(const Tokens& t, size_t verb, int clicks) {
  size_t end = SentenceEnd(t, verb);
  std::optional<size_t> prep = PutPreposition(t, verb + 1, end);
  if (!prep) CannotRead("it does not say where to put the object (into, onto, in ...)");
  // the places, in order, and whether anything after them asks to put the object back
  std::vector<TokenSpan> places;
  bool restore = HasRestore(t, end, t.size());
  for (const TokenSpan& p : PlacePhrases(t, *prep + 1, end)) {
    if (HasRestore(t, p.from, p.to)) {
      restore = true;
    } else {
      places.push_back({places.empty() ? p.from : SkipJoiners(t, p.from, p.to), p.to});
    }
  }
  if (places.empty()) CannotRead("it does not say where to put the object");
  if (std::optional<std::string> scene =
          ScenePlaceholder(Tokens(t.begin() + verb, t.begin() + *prep))) {
    return ReadPutFromScene(t, verb, *prep, places[0], *scene);
  }
  // a scene named outside the object, or many objects, are for the frames to read
  if (ScenePlaceholder(t)) CannotRead("it names a scene, but not as where the object is seen");
  // frames of a sequence show a motion or an order: "move {x} through the positions in {frame_0}"
  if (std::any_of(t.begin(), t.end(), &frames::IsFrameImage)) {
    CannotRead("it shows frames of a sequence, which no single put follows");
  }
  size_t object_end = PhraseEnd(t, verb + 1, *prep);
  if (FindWord(t, lexicon::kAllWords, verb + 1, object_end) ||
      FindWord(t, lexicon::kEverything, verb + 1, object_end)) {
    CannotRead("it names many objects to put, not one");
  }
  Reading r;
  ObjectReader objects(t, clicks);
  r.objects["dragged_obj"] = objects.Read(verb + 1, object_end, "dragged_obj");
  if (places.size() == 1) {
    if (restore) CannotRead("putting an object back after one base is not a task it knows");
    r.family = Family::kPut;
    r.objects["base_obj"] = objects.Read(places[0].from, places[0].to, "base_obj");
    const ObjectRef &dragged = r.objects["dragged_obj"], &base = r.objects["base_obj"];
    if (dragged.kind == base.kind && dragged.kind != ObjectRef::Kind::kClick &&
        dragged.text == base.text) {
      CannotRead("it puts " + dragged.text + " into itself");
    }
  } else if (places.size() == 2) {
    r.family = Family::kPutInOrder;
    r.objects["base_obj_1"] = objects.Read(places[0].from, places[0].to, "base_obj_1");
    r.objects["base_obj_2"] = objects.Read(places[1].from, places[1].to, "base_obj_2");
    r.restore = restore;
  } else {
    CannotRead("it names more than two places in turn");
  }
  objects.CheckEveryClickUsed();
  return r;
}

bool Claims(const Cues& c) { return c.put.has_value(); }

Reading Read(const Cues& c) { return ReadPut(c.t, *c.put, c.clicks); }

}  // namespace

// ---- the put frame: its verbs, and a put said again as put's sentence (or, into two places
// or back, put_in_order's) ----

Move Moves(const frames::Reader& r, Rephrasing& out) {
  using frames::Phrase;
  const Tokens& t = r.tokens();
  Move m;
  Phrase mention;
  // a pronoun with nothing before it to stand for, unless a later clause names the object
  // ("put one into the other: the {x} into the {y}")
  std::string unnamed;
  bool colon = false;  // whether the clause before was an object image said alone, then ':'
  for (const frames::Clause& c : r.clauses()) {
    Phrase object = c.object;
    bool pronoun = object.kind == Phrase::Kind::kPronoun;
    if (pronoun && !mention.empty()) object = mention;
    if (m.object.empty() && !object.empty() && !pronoun) m.object = object;
    // "put {y} into {x}, then put {x} into {y}": a second object, moved by a clause of its own
    bool another = !m.object.empty() && !pronoun && !object.empty() &&
                   c.frame == frames::Frame::kPut && !c.target.empty() &&
                   frames::Text(t, object) != frames::Text(t, m.object);
    if (another && out.question.empty()) {
      out.question = "it moves one object here: which, " + frames::Text(t, m.object) + " or " +
                     frames::Text(t, object) + "?";
    }
    if (m.object.empty() && pronoun && mention.empty() && !c.target.empty() && unnamed.empty()) {
      unnamed = "which object goes into " + frames::Text(t, c.target) + "?";
    }
    // "{x}: {a}, then {b}": after an object said alone before a colon, a place said alone
    bool listed = !m.targets.empty() || (!m.object.empty() && colon);
    colon = c.span.to < t.size() && t[c.span.to].IsPunct(':') && c.verb == std::string::npos &&
            c.target.empty() && c.object.kind == Phrase::Kind::kImage;
    // "into {a}, then {b}": a place said alone after the first is another place
    if (c.verb == std::string::npos && c.target.empty() && listed && !c.restore &&
        (c.object.kind == Phrase::Kind::kImage || c.object.kind == Phrase::Kind::kWords ||
         c.object.kind == Phrase::Kind::kPointing)) {
      if (m.targets.empty() || frames::Text(t, m.targets.back()) != frames::Text(t, c.object)) {
        m.targets.push_back(c.object);
      }
      continue;
    }
    bool back = c.restore && (c.target.empty() || c.target.kind == Phrase::Kind::kWords ||
                              c.target.kind == Phrase::Kind::kPronoun);
    // "then into the purple pallet before it is returned to its original container": a place,
    // then the restore after it
    size_t restore_at = c.span.from;
    while (restore_at < c.span.to && !frames::Says(t[restore_at], frames::Frame::kRestore)) {
      ++restore_at;
    }
    size_t into = FindWordAt(t, lexicon::kPrepositions, c.span.from, restore_at);
    Phrase place =
        into == std::string::npos ? Phrase{} : frames::FindPhrase(t, into + 1, restore_at);
    bool place_then_back =
        back && !m.targets.empty() &&
        (place.kind == Phrase::Kind::kWords || place.kind == Phrase::Kind::kImage);
    if (place_then_back) {
      m.targets.push_back(place);
      m.restore = true;
    } else if (back && c.span.from > 0) {
      m.restore = true;
    } else if (!c.target.empty() && c.target.kind != Phrase::Kind::kPronoun &&
               (c.frame != frames::Frame::kNone || !m.targets.empty() ||
                c.verb == std::string::npos)) {
      bool same =
          !m.targets.empty() && frames::Text(t, m.targets.back()) == frames::Text(t, c.target);
      if (!same) m.targets.push_back(c.target);
    }
    if (!object.empty() && object.kind != Phrase::Kind::kPronoun) mention = object;
  }
  if (m.object.empty() && !unnamed.empty()) out.question = unnamed;
  if (m.object.empty() && out.question.empty()) {
    out.question = m.targets.empty()
                       ? "which object should be moved, and where to?"
                       : "which object goes into " + frames::Text(t, m.targets[0]) + "?";
  }
  if (!m.object.empty() && m.targets.empty()) {
    out.question = "where should " + frames::Text(t, m.object) + " go?";
  }
  return m;
}

namespace {

// the verbs of a put, as base forms; of a put said from the object ("{x} goes in {y}")
constexpr const char* kPutVerbs[] = {
    "put",  "place", "move",   "drop",     "set",     "bring", "stack", "insert",   "pick",
    "take", "carry", "lay",    "transfer", "deposit", "load",  "get",   "position", "relocate",
    "grab", "lift",  "gather", "collect",  "pile",    "stick", "pop",   "slide",    "shift",
    "toss", "plop",  "stuff",  "fetch",    "grasp",   "visit"};
constexpr const char* kLocateVerbs[] = {"go",   "belong", "end",  "sit",  "land", "be",
                                        "stay", "fit",    "rest", "wind", "lie"};
constexpr const char* kPutAnchors[] = {"put",     "place",       "set",   "lay",      "position",
                                       "deposit", "insert",      "move",  "displace", "transfer",
                                       "take",    "get hold of", "carry", "bring",    "lodge"};
constexpr frames::Lexicon kPutLexicons[] = {
    {frames::Frame::kPut, "put", kPutVerbs, {}, kPutAnchors, /*opens_clause=*/true},
    {frames::Frame::kLocate, nullptr, kLocateVerbs, {}, {}, /*opens_clause=*/false}};

// a clause with a place and an object, and no verb of another frame ("{x} into {y}, please")
bool HasTargetOnly(const frames::Reader& r) {
  const Tokens& t = r.tokens();
  const std::vector<frames::Clause>& clauses = r.clauses();
  for (size_t k = 0; k < clauses.size(); ++k) {
    const frames::Clause& c = clauses[k];
    bool listed = c.span.to < t.size() && t[c.span.to].IsPunct(':') &&
                  c.object.kind == frames::Phrase::Kind::kImage;  // "{x}: {a}, then {b}"
    // "this object, into that container": a place alone after an object alone
    bool after_object = k > 0 && c.object.empty() && c.verb == std::string::npos &&
                        !clauses[k - 1].object.empty() && clauses[k - 1].target.empty() &&
                        clauses[k - 1].verb == std::string::npos;
    if ((!c.target.empty() && (!c.object.empty() || after_object)) || listed) return true;
  }
  return false;
}

bool FrameAsks(const frames::Reader& r) {
  return r.Has(frames::Frame::kPut) || r.Has(frames::Frame::kLocate) || HasTargetOnly(r);
}

std::string FrameSays(const frames::Reader& r, Rephrasing& out) {
  const Tokens& t = r.tokens();
  Move m = Moves(r, out);
  if (!out.question.empty()) {
    if (!m.targets.empty()) out.reading = "put: target " + frames::Text(t, m.targets[0]);
    if (!m.object.empty()) out.reading = "put: object " + frames::Text(t, m.object);
    return "";
  }
  if (m.targets.size() > 2) {
    out.question = "which two places, in turn, should it go to?";
    return "";
  }
  std::string object = frames::Text(t, m.object);
  std::string sentence = "put " + object + " into " + frames::Text(t, m.targets[0]);
  out.reading = "put: object " + object + ", target " + frames::Text(t, m.targets[0]);
  if (m.targets.size() == 2) {
    sentence += " then " + frames::Text(t, m.targets[1]);
    out.reading += " then " + frames::Text(t, m.targets[1]);
  }
  sentence += ".";
  if (m.restore) {
    sentence += " finally restore it into its original container.";
    out.reading += ", then back where it started";
  }
  return sentence;
}

constexpr frames::Part kFramePart = {kPutLexicons, {}, 80, &FrameAsks, &FrameSays};

}  // namespace

const FamilySpec& PutFamily() {
  static const FamilySpec spec = {Family::kPut,
                                  "put",
                                  "visual_manipulation",
                                  "put.py",
                                  "put_pointing.py",
                                  &Examples,
                                  "put",
                                  9,
                                  &Claims,
                                  &Read,
                                  &kFramePart};
  return spec;
}

}  // namespace i2a::llm::internal
