#include "i2a/llm/instruction.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "i2a/assets/catalogue.h"
#include "i2a/assets/texture.h"
#include "i2a/core/edit_distance.h"
#include "i2a/llm/angles.h"
#include "i2a/llm/families/families.h"
#include "i2a/llm/frames.h"
#include "i2a/llm/tokens.h"
#include "i2a/llm/writer.h"

namespace i2a::llm {
namespace {

// a reason to refuse that no other reading lifts (the user's clicks do not fit the words)
[[noreturn]] void Refuse(const std::string& why) {
  throw Refusal("planner: cannot read instruction: " + why);
}

// ---- the words it knows ----

const char* const kPutVerbs[] = {"put",      "place",   "move", "drop", "set",      "bring",
                                 "stack",    "insert",  "pick", "take", "carry",    "lay",
                                 "transfer", "deposit", "load", "get",  "position", "relocate"};
const char* const kRotateVerbs[] = {"rotate", "spin", "turn", "twist", "revolve", "swivel"};
const char* const kRearrangeVerbs[] = {"rearrange", "arrange", "reorganize", "reorganise",
                                       "reposition"};
const char* const kRestoreWords[] = {"restore", "back",    "return", "original", "originally",
                                     "started", "initial", "reset",  "undo",     "revert"};
const char* const kPrepositions[] = {"into", "in",     "inside", "onto", "on",
                                     "to",   "within", "atop",   "over"};
const char* const kThenWords[] = {"then", "next", "afterwards", "after", "later", "followed"};
const char* const kPointingWords[] = {"this", "that", "these", "those", "here", "there"};
const char* const kCancelWords[] = {"cancel", "abort", "stop", "halt", "nevermind"};
// a sequence of frames shows a motion of one object, or an order of moves
const char* const kMotionWords[] = {"motion", "movement", "path", "trajectory"};
const char* const kOrderWords[] = {"order", "sequence"};
const char* const kDirectionWords[] = {"north", "south", "east", "west"};
// what objects share with a base: its texture, or its profile (VIMA's same_shape means the
// outline's family, square or round)
const char* const kTextureAttribute[] = {"texture", "colour", "color", "pattern", "look"};
const char* const kProfileAttribute[] = {"profile", "outline", "silhouette", "shape"};
const char* const kAllWords[] = {"all", "every", "each", "any"};
const char* const kEverything[] = {"everything", "everyone", "anything"};
// a sweep: its verbs, how a line is to be kept clear ("without exceeding the line"), and how
// many objects it asks for
const char* const kSweepVerbs[] = {"sweep", "push", "brush", "shove"};
const char* const kSweepLimits[] = {"exceeding", "touching", "crossing", "passing", "reaching",
                                    "hitting",   "exceed",   "touch",    "cross",   "pass"};
const char* const kSweepAll[] = {"all", "every", "each"};
const char* const kSweepOne[] = {"any", "one", "a", "an", "single"};

const char* const kOtherWords[] = {"the",
                                   "a",
                                   "an",
                                   "object",
                                   "objects",
                                   "one",
                                   "it",
                                   "its",
                                   "and",
                                   "of",
                                   "from",
                                   "by",
                                   "degrees",
                                   "degree",
                                   "deg",
                                   "radians",
                                   "radian",
                                   "rad",
                                   "pi",
                                   "clockwise",
                                   "anticlockwise",
                                   "counterclockwise",
                                   "counter",
                                   "anti",
                                   "finally",
                                   "please",
                                   "now",
                                   "scene",
                                   "setup",
                                   "this",
                                   "use",
                                   "instruction",
                                   "wrong",
                                   "instead",
                                   "meant",
                                   "correction",
                                   "actually",
                                   "sorry",
                                   "task",
                                   "container",
                                   "up",
                                   "over",
                                   "half",
                                   "quarter",
                                   "full",
                                   "times",
                                   "twice",
                                   "where",
                                   "was",
                                   "same",
                                   "place",
                                   "position",
                                   "first",
                                   "second",
                                   "again",
                                   "i",
                                   "you",
                                   "could",
                                   "would",
                                   "kindly",
                                   "carefully",
                                   "mind",
                                   "never",
                                   "forget",
                                   "nothing",
                                   "do",
                                   "dont",
                                   "not",
                                   "is",
                                   "are",
                                   "with",
                                   "shown",
                                   "seen",
                                   "picture",
                                   "image",
                                   "left",
                                   "right",
                                   "zero",
                                   "one",
                                   "two",
                                   "three",
                                   "four",
                                   "five",
                                   "six",
                                   "seven",
                                   "eight",
                                   "nine",
                                   "ten",
                                   "eleven",
                                   "twelve",
                                   "thirteen",
                                   "fourteen",
                                   "fifteen",
                                   "sixteen",
                                   "seventeen",
                                   "eighteen",
                                   "nineteen",
                                   "twenty",
                                   "thirty",
                                   "forty",
                                   "fifty",
                                   "sixty",
                                   "seventy",
                                   "eighty",
                                   "ninety",
                                   "hundred",
                                   "forty",
                                   "turn",
                                   "follow",
                                   "these",
                                   "frames",
                                   "shows",
                                   "stood",
                                   "previously",
                                   "formerly",
                                   "neighbour",
                                   "neighbor",
                                   "defined",
                                   "rotating",
                                   "specific",
                                   "angle",
                                   "examples",
                                   "example",
                                   "without",
                                   "blocks",
                                   "objects",
                                   "line",
                                   "zone"};

}  // namespace

// the catalogue's words: colours, texture words and shape words
const std::set<std::string>& CatalogueWords() {
  static const std::set<std::string> words = [] {
    std::set<std::string> out;
    auto add = [&out](const std::string& name) {
      for (const Token& t : Tokenize(name)) {
        if (t.kind == Token::Kind::kWord) out.insert(t.text);
      }
    };
    for (const std::string& n : assets::TextureNames()) add(n);
    for (const std::string& n : assets::KindNames()) add(n);
    add("stripes striped dots dotted dark");
    return out;
  }();
  return words;
}

const std::set<std::string>& KnownWords() {
  static const std::set<std::string> words = [] {
    std::set<std::string> out = CatalogueWords();
    auto add = [&out](const auto& list) {
      for (const char* w : list) out.insert(w);
    };
    add(kPutVerbs);
    add(kRotateVerbs);
    add(kRearrangeVerbs);
    add(kRestoreWords);
    add(kPrepositions);
    add(kThenWords);
    add(kPointingWords);
    add(kCancelWords);
    add(kMotionWords);
    add(kOrderWords);
    add(kDirectionWords);
    add(kTextureAttribute);
    add(kProfileAttribute);
    add(kAllWords);
    add(kEverything);
    add(kSweepVerbs);
    add(kSweepLimits);
    add(kSweepOne);
    add(kOtherWords);
    for (const std::string& w : FrameWords()) out.insert(w);
    return out;
  }();
  return words;
}

namespace {

// whether `b` is `a` with two neighbouring letters swapped
bool IsSwap(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i + 1 < a.size(); ++i) {
    if (a[i] != b[i]) {
      return a[i] == b[i + 1] && a[i + 1] == b[i] &&
             a.compare(i + 2, std::string::npos, b, i + 2) == 0;
    }
  }
  return false;
}

// a misspelt word becomes the one known word closest to it, when only one is that close: in a
// word of 4 letters two neighbouring letters swapped ("inot") or one left out ("hart"), one
// edit from 5 letters ("plcae"), two from 8; other words stay as written (a one-letter change
// of a short word is too often another word: "make", "take")
std::string Corrected(const std::string& word) {
  const std::set<std::string>& known = KnownWords();
  if (known.count(word) || word.size() < 4 || !MayCorrect(word)) return word;
  // a word one letter off a short cancel word ("step", "salt") is too likely another word
  static const std::set<std::string> kNeverGuessed = {"stop", "halt", "abort", "cancel"};
  int allowed = word.size() >= 8 ? 2 : 1;
  std::string best;
  int best_distance = allowed + 1, ties = 0;
  for (const std::string& k : known) {
    if (kNeverGuessed.count(k)) continue;
    if (std::abs(static_cast<int>(k.size()) - static_cast<int>(word.size())) > allowed) continue;
    if (word.size() == 4 && !IsSwap(word, k) && k.size() != 5) continue;
    int d = EditDistance(word, k, /*swaps=*/true);
    if (d < best_distance) {
      best_distance = d;
      best = k;
      ties = 1;
    } else if (d == best_distance) {
      ++ties;
    }
  }
  return best_distance <= allowed && ties == 1 ? best : word;
}

void CorrectSpelling(Tokens& tokens) {
  for (Token& t : tokens) {
    if (t.kind == Token::Kind::kWord) t.text = Corrected(t.text);
  }
}

// ---- corrections and cancellations ----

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
                                                                 {"make", "that"}};
  size_t from = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    for (const auto& m : kMarkers) {
      if (!MatchesAt(t, i, m)) continue;
      size_t after = i + m.size();
      if (after < t.size() && t[after].Is("of")) continue;  // "instead of that"
      while (after < t.size() && t[after].kind == Token::Kind::kPunct) ++after;
      // "put it there instead." ends on the marker: nothing follows to replace the rest
      bool words_follow = false;
      for (size_t k = after; k < t.size(); ++k) words_follow |= t[k].kind != Token::Kind::kPunct;
      if (words_follow) from = after;
      break;
    }
  }
  return Tokens(t.begin() + static_cast<long>(from), t.end());
}

bool Cancels(const Tokens& t) {
  for (size_t i = 0; i < t.size(); ++i) {
    if (IsWordOf(t[i], kCancelWords) || MatchesAt(t, i, {"never", "mind"}) ||
        MatchesAt(t, i, {"forget", "it"}) || MatchesAt(t, i, {"do", "nothing"}) ||
        MatchesAt(t, i, {"dont", "do"}) || MatchesAt(t, i, {"do", "not", "do"}) ||
        MatchesAt(t, i, {"scratch", "that"}) || MatchesAt(t, i, {"dont", "bother"})) {
      return true;
    }
  }
  return false;
}

// ---- objects ----

class ObjectReader {
 public:
  ObjectReader(const Tokens& t, int clicks) : t_(t), clicks_(clicks) {}

  // the object named by tokens [from, to)
  ObjectRef Read(size_t from, size_t to, const std::string& role) {
    for (size_t i = from; i < to; ++i) {
      if (t_[i].kind == Token::Kind::kPlaceholder)
        return {ObjectRef::Kind::kPlaceholder, t_[i].text};
    }
    for (size_t i = from; i < to; ++i) {
      if (IsWordOf(t_[i], kPointingWords) || (t_[i].Is("it") && next_click_ == 0 && clicks_ > 0)) {
        if (next_click_ >= clicks_) {
          // without clicks, "that" may be no pointing at all ("so that it ends up in ..."):
          // the frames may read it
          std::string why = "it points at more objects than the user clicked (" +
                            std::to_string(clicks_) + (clicks_ == 1 ? " click)" : " clicks)");
          if (clicks_ == 0) CannotRead(why);
          Refuse(why);
        }
        return {ObjectRef::Kind::kClick, "", next_click_++};
      }
    }
    std::string words = Description(from, to);
    if (words.empty()) CannotRead("it does not say which object is the " + RoleName(role));
    return {ObjectRef::Kind::kText, "the " + words};
  }

  int clicks_used() const { return next_click_; }

 private:
  static std::string RoleName(const std::string& role) {
    return role == "dragged_obj" ? "one to move" : "target";
  }

  // the words of [from, to) that describe an object: articles, politeness and verbs dropped;
  // empty unless one of them is a catalogue word
  std::string Description(size_t from, size_t to) const {
    RefuseUnknownThings(t_, from, to, /*phrase=*/true);
    static const std::set<std::string> kDrop = {"the", "a",      "an",        "please", "now",
                                                "up",  "kindly", "carefully", "gently", "one"};
    std::string out;
    bool named = false;
    for (size_t i = from; i < to; ++i) {
      const Token& x = t_[i];
      // "letter a" is a shape, not an article
      bool letter_name = i > from && t_[i - 1].Is("letter");
      if (x.kind != Token::Kind::kWord || (kDrop.count(x.text) && !letter_name)) continue;
      named |= CatalogueWords().count(x.text) > 0;
      out += (out.empty() ? "" : " ") + x.text;
    }
    return named ? out : "";
  }

  const Tokens& t_;
  int clicks_;
  int next_click_ = 0;
};

// ---- the families ----

template <size_t N>
std::optional<size_t> FindWord(const Tokens& t, const char* const (&list)[N], size_t from = 0,
                               size_t to = std::string::npos) {
  for (size_t i = from; i < t.size() && i < to; ++i) {
    if (IsWordOf(t[i], list)) return i;
  }
  return std::nullopt;
}

bool HasRestore(const Tokens& t, size_t from, size_t to) {
  return FindWord(t, kRestoreWords, from, to).has_value();
}

std::optional<std::string> ScenePlaceholder(const Tokens& t) {
  for (const Token& x : t) {
    if (x.kind == Token::Kind::kPlaceholder && x.text.find("scene") != std::string::npos) {
      return x.text;
    }
  }
  return std::nullopt;
}

// where the object phrase after a put verb ends: the first preposition not followed by the
// scene (02's "the red object in {scene}")
std::optional<size_t> PutPreposition(const Tokens& t, size_t from, size_t to) {
  for (size_t i = from; i < to; ++i) {
    if (!IsWordOf(t[i], kPrepositions)) continue;
    size_t k = i + 1;
    if (k < to && t[k].Is("the")) ++k;
    bool before_scene = k < to && t[k].kind == Token::Kind::kPlaceholder &&
                        t[k].text.find("scene") != std::string::npos;
    if (!before_scene) return i;
  }
  return std::nullopt;
}

// the object phrase ends before "and put it ..." ("pick up the block and put it in the bowl")
size_t PhraseEnd(const Tokens& t, size_t from, size_t to) {
  for (size_t i = from; i + 1 < to; ++i) {
    if (t[i].Is("and") && (IsWordOf(t[i + 1], kPutVerbs) || t[i + 1].Is("it"))) return i;
  }
  return to;
}

// [from, to) without leading words that only join ("then put it into the ..." -> "the ...")
size_t SkipJoiners(const Tokens& t, size_t from, size_t to) {
  while (from < to && (t[from].kind == Token::Kind::kPunct || t[from].Is("and") ||
                       IsWordOf(t[from], kThenWords) || IsWordOf(t[from], kPutVerbs) ||
                       IsWordOf(t[from], kPrepositions) || t[from].Is("it") || t[from].Is("by") ||
                       t[from].Is("that") || t[from].Is("finally"))) {
    if (t[from].Is("that") && from + 1 < to && t[from + 1].Is("one")) break;
    ++from;
  }
  return from;
}

struct Span {
  size_t from, to;
};

// the phrases after the put preposition up to the sentence's end, split at "then", "finally"
// and the like: "{base_obj_1}", "then in {base_obj_2}", "and finally put it back ..."
std::vector<Span> PlacePhrases(const Tokens& t, size_t from, size_t to) {
  std::vector<Span> out;
  size_t start = from;
  for (size_t i = from; i <= to; ++i) {
    if (i < to && !IsWordOf(t[i], kThenWords) && !t[i].Is("finally")) continue;
    size_t end = i;
    while (end > start && (t[end - 1].IsPunct(',') || t[end - 1].Is("and"))) --end;
    if (end > start) out.push_back({start, end});
    start = i + 1;
  }
  return out;
}

Reading ReadPutFromScene(const Tokens& t, size_t verb, size_t prep, const Span& base,
                         const std::string& scene) {
  Reading r;
  r.family = Family::kPutFromScene;
  r.scene = scene;
  size_t in_scene = verb + 1;
  while (in_scene < prep && !(IsWordOf(t[in_scene], kPrepositions) || t[in_scene].Is("from") ||
                              t[in_scene].Is("of"))) {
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
  std::vector<Span> places;
  bool restore = HasRestore(t, end, t.size());
  for (const Span& p : PlacePhrases(t, *prep + 1, end)) {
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
  size_t object_end = PhraseEnd(t, verb + 1, *prep);
  if (FindWord(t, kAllWords, verb + 1, object_end) ||
      FindWord(t, kEverything, verb + 1, object_end)) {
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
  if (objects.clicks_used() != clicks) {
    Refuse("it points at " + std::to_string(objects.clicks_used()) +
           " objects but the user clicked " + std::to_string(clicks) + " points");
  }
  return r;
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
  if (objects.clicks_used() != clicks) {
    Refuse("it points at " + std::to_string(objects.clicks_used()) +
           " objects but the user clicked " + std::to_string(clicks) + " points");
  }
  return r;
}

Reading ReadRearrange(const Tokens& t) {
  std::optional<std::string> scene = ScenePlaceholder(t);
  if (!scene) CannotRead("rearranging needs the goal scene as an image ({scene})");
  Reading r;
  r.family = HasRestore(t, 0, t.size()) ? Family::kRearrangeRestore : Family::kRearrange;
  r.scene = *scene;
  return r;
}

// the placeholders among tokens [from, to), in order
std::vector<std::string> Placeholders(const Tokens& t, size_t from, size_t to) {
  std::vector<std::string> out;
  for (size_t i = from; i < to && i < t.size(); ++i) {
    if (t[i].kind == Token::Kind::kPlaceholder) out.push_back(t[i].text);
  }
  return out;
}

void CheckFrames(const std::vector<std::string>& frames) {
  if (frames.size() < 2) {
    CannotRead("following a sequence needs at least two frames as images ({frame_0} {frame_1})");
  }
}

// "Follow this motion for {dragged_obj}: {frame_0} {frame_1} {frame_2}.": the object is the
// placeholder after "for" (or the first one before the motion word), the frames the others
// after the motion word
Reading ReadFollowMotion(const Tokens& t, size_t motion) {
  Reading r;
  r.family = Family::kFollowMotion;
  std::string object;
  for (size_t i = 0; i + 1 < t.size() && object.empty(); ++i) {
    if ((t[i].Is("for") || t[i].Is("of")) && t[i + 1].kind == Token::Kind::kPlaceholder) {
      object = t[i + 1].text;
    }
  }
  std::vector<std::string> before = Placeholders(t, 0, motion);
  if (object.empty() && !before.empty()) object = before.front();
  for (const std::string& p : Placeholders(t, motion + 1, t.size())) {
    if (p != object) r.frames.push_back(p);
  }
  CheckFrames(r.frames);
  if (object.empty()) CannotRead("it does not say which object follows the motion");
  r.objects["dragged_obj"] = {ObjectRef::Kind::kPlaceholder, object};
  return r;
}

// "Stack objects in this order {frame_0} {frame_1} {frame_2}.": every frame follows the word
// "order"
Reading ReadFollowOrder(const Tokens& t, size_t order) {
  Reading r;
  r.family = Family::kFollowOrder;
  r.frames = Placeholders(t, order + 1, t.size());
  CheckFrames(r.frames);
  return r;
}

// "First put {dragged_obj} into {base_obj} then put the object that was previously at its
// north into the same {base_obj}.": the first put names the object and the base, the direction
// word where its old neighbour stood
Reading ReadOldNeighbour(const Tokens& t, size_t verb, size_t direction, int clicks) {
  if (clicks > 0) CannotRead("an old neighbour is found from the object, not by pointing");
  size_t end = SentenceEnd(t, verb);
  std::optional<size_t> prep = PutPreposition(t, verb + 1, end);
  if (!prep) CannotRead("it does not say where to put the object (into, onto, in ...)");
  std::vector<Span> places = PlacePhrases(t, *prep + 1, std::min(end, direction));
  if (places.empty()) CannotRead("it does not say where to put the object");
  Reading r;
  r.family = Family::kOldNeighbour;
  r.direction = t[direction].text;
  ObjectReader objects(t, 0);
  r.objects["dragged_obj"] = objects.Read(verb + 1, PhraseEnd(t, verb + 1, *prep), "dragged_obj");
  r.objects["base_obj"] = objects.Read(places[0].from, places[0].to, "base_obj");
  return r;
}

// '"Twist" is defined as rotating object a specific angle. For examples: From {before_twist_1}
// to {after_twist_1}. ... Now twist all red objects.': the placeholders in pairs are the
// examples, and the words after the last rotate verb name the objects' texture
Reading ReadTwist(const Tokens& t) {
  std::vector<std::string> shown = Placeholders(t, 0, t.size());
  if (shown.size() % 2 != 0) CannotRead("its examples are not pairs of before and after images");
  Reading r;
  r.family = Family::kTwist;
  for (size_t i = 0; i < shown.size(); i += 2) r.demos.push_back({shown[i], shown[i + 1]});
  size_t verb = t.size();
  for (size_t i = 0; i < t.size(); ++i) {
    if (IsWordOf(t[i], kRotateVerbs)) verb = i;
  }
  size_t from = verb + 1, end = SentenceEnd(t, verb);
  while (from < end && IsWordOf(t[from], kAllWords)) ++from;
  ObjectRef objects = ObjectReader(t, 0).Read(from, end, "dragged_obj");
  if (objects.kind != ObjectRef::Kind::kText) {
    CannotRead("the objects to twist must be named by their texture in words");
  }
  r.dragged_texture = objects.text.substr(4);  // without "the "
  return r;
}

// "Put all objects with the same texture as {base_obj} into it.": the object after "as" is the
// base the others go into
Reading ReadSameAttribute(const Tokens& t, size_t verb, size_t same, Family family) {
  size_t as = same;
  while (as < t.size() && !t[as].Is("as")) ++as;
  size_t end = SentenceEnd(t, verb);
  if (as >= end) CannotRead("it does not say which object the others must match (as ...)");
  std::optional<size_t> prep = PutPreposition(t, as + 1, end);
  Reading r;
  r.family = family;
  r.objects["base_obj"] = ObjectReader(t, 0).Read(as + 1, prep.value_or(end), "base_obj");
  return r;
}

// the attribute family of "same <attribute>" (within two words of "same"), where it is
std::optional<std::pair<size_t, Family>> SameAttribute(const Tokens& t) {
  for (size_t i = 0; i < t.size(); ++i) {
    if (!t[i].Is("same")) continue;
    for (size_t k = i + 1; k < t.size() && k <= i + 2; ++k) {
      if (IsWordOf(t[k], kTextureAttribute)) return std::pair{i, Family::kSameTexture};
      if (IsWordOf(t[k], kProfileAttribute)) return std::pair{i, Family::kSameProfile};
    }
  }
  return std::nullopt;
}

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
    } else if (IsWordOf(t[from], kSweepOne)) {
      count = std::max(count, 1);
    } else if (!t[from].Is("of") && !t[from].Is("the")) {
      break;
    }
  }
  r.count = all ? 0 : count;
  std::optional<size_t> prep = FindWord(t, kPrepositions, from, end);
  if (!prep) CannotRead("it does not say where to sweep the objects (into ...)");
  std::optional<size_t> without = std::nullopt;
  for (size_t i = *prep; i < end && !without; ++i) {
    if (t[i].Is("without") || (t[i].Is("not") && i + 1 < end && IsWordOf(t[i + 1], kSweepLimits))) {
      without = i;
    }
  }
  if (!without)
    CannotRead("it does not say which line the objects must keep clear of (without ...)");
  std::optional<size_t> limit = FindWord(t, kSweepLimits, *without, end);
  if (!limit) CannotRead("it does not say how the objects keep clear of the line (exceeding ...)");
  ObjectReader objects(t, 0);
  ObjectRef swept = objects.Read(from, *prep, "dragged_obj");
  if (swept.kind == ObjectRef::Kind::kText) swept.text = Singular(swept.text);
  r.objects["swept_obj"] = swept;
  r.objects["bounds"] = objects.Read(*prep + 1, *without, "base_obj");
  r.objects["constraint"] = objects.Read(*limit + 1, end, "base_obj");
  return r;
}

template <size_t N>
std::vector<std::string> ListOf(const char* const (&list)[N]) {
  return {std::begin(list), std::end(list)};
}

}  // namespace

const ReaderWords& InstructionWords() {
  static const ReaderWords words{ListOf(kPutVerbs), ListOf(kRotateVerbs), ListOf(kPrepositions)};
  return words;
}

// ---- words the instruction defines ----

// whether [from, to) is "This is a <word> <what it is>", the word being none the reader knows
bool Defines(const Tokens& t, size_t from, size_t to) {
  return to >= from + 5 && t[from].Is("this") && t[from + 1].Is("is") &&
         (t[from + 2].Is("a") || t[from + 2].Is("an")) && t[from + 3].kind == Token::Kind::kWord &&
         !KnownWords().count(t[from + 3].text);
}

// "This is a dax {dragged_obj_1}." defines "dax" as what follows it (an image, or words: "This
// is a dax letter A."). The definitions are taken out and each later use of a defined word
// becomes what it stands for, so "Put a dax into a wug." reads as a put of those two objects.
Tokens ApplyDefinitions(const Tokens& t) {
  std::map<std::string, Tokens> defined;
  Tokens rest;
  for (size_t from = 0; from < t.size();) {
    size_t end = SentenceEnd(t, from), next = std::min(end + 1, t.size());
    if (Defines(t, from, end)) {
      defined[t[from + 3].text] = Tokens(t.begin() + from + 4, t.begin() + end);
    } else {
      rest.insert(rest.end(), t.begin() + from, t.begin() + next);
    }
    from = next;
  }
  Tokens out;
  for (const Token& x : rest) {
    auto it = x.kind == Token::Kind::kWord ? defined.find(x.text) : defined.end();
    if (it == defined.end()) {
      out.push_back(x);
    } else {
      out.insert(out.end(), it->second.begin(), it->second.end());
    }
  }
  return out;
}

// ---- comparisons by made-up adjectives ----

// what "{a} is kobar than {b}." sentences show: the word, and the pairs of images compared
struct Comparisons {
  std::string word;
  std::vector<std::pair<std::string, std::string>> pairs;
};

const char* const kComparisonVerbs[] = {"is", "looks", "seems", "appears"};

// the word of [from, to) when it is "{a} is [more] <word> than {b}", the word being none the
// reader knows; "" otherwise
std::string ComparisonWord(const Tokens& t, size_t from, size_t to) {
  size_t w = from + 2;
  if (w < to && t[w].Is("more")) ++w;
  bool form = w + 3 == to && t[from].kind == Token::Kind::kPlaceholder &&
              IsWordOf(t[from + 1], kComparisonVerbs) && t[w].kind == Token::Kind::kWord &&
              t[w + 1].Is("than") && t[w + 2].kind == Token::Kind::kPlaceholder;
  return form && !KnownWords().count(t[w].text) ? t[w].text : "";
}

// takes the comparison sentences out of `t` into `*out`, and the word (with a "less" or "more"
// before it, "less" setting `*less`) out of the sentences that use it
Tokens TakeComparisons(const Tokens& t, Comparisons* out, bool* less) {
  Tokens rest;
  for (size_t from = 0; from < t.size();) {
    size_t end = SentenceEnd(t, from), next = std::min(end + 1, t.size());
    std::string word = ComparisonWord(t, from, end);
    if (word.empty()) {
      rest.insert(rest.end(), t.begin() + from, t.begin() + next);
    } else if (!out->word.empty() && word != out->word) {
      CannotRead("its examples compare by two words, '" + out->word + "' and '" + word + "'");
    } else {
      out->word = word;
      out->pairs.push_back({t[from].text, t[end - 1].text});
    }
    from = next;
  }
  if (out->word.empty()) return t;
  Tokens used;
  bool uses = false;
  for (const Token& x : rest) {
    if (!x.Is(out->word.c_str())) {
      used.push_back(x);
      continue;
    }
    uses = true;
    if (!used.empty() && (used.back().Is("less") || used.back().Is("more"))) {
      *less = used.back().Is("less");
      used.pop_back();
    }
  }
  if (!uses) CannotRead("its examples show what '" + out->word + "' means, but it does not use it");
  return used;
}

// "{a} is kobar than {b}": a comparison by a word the reader does not know that is not between
// two images, so nothing shows what it means; a program that ignored it would pick either object
void RefuseUnknownComparisons(const Tokens& t) {
  for (size_t i = 1; i + 1 < t.size(); ++i) {
    if (t[i - 1].Is("is") && t[i].kind == Token::Kind::kWord && t[i + 1].Is("than") &&
        !KnownWords().count(t[i].text)) {
      CannotRead("it compares objects by '" + t[i].text +
                 "', a word it does not know, and no example images show what it means");
    }
  }
}

// a put of the object the compared word fits (or, with "less", does not): the examples' pairs
// show what the word means, and the object to move is one of the dragged image's shape
void ComparedPut(const Comparisons& compared, bool less, Reading& r) {
  if (r.family != Family::kPut) {
    CannotRead("it shows what '" + compared.word + "' means but does not ask to put the " +
               compared.word + " object into a base");
  }
  if (r.objects["dragged_obj"].kind != ObjectRef::Kind::kPlaceholder) {
    CannotRead("the object to compare by '" + compared.word + "' must be shown as an image");
  }
  r.family = Family::kNovelAdj;
  r.demos = compared.pairs;
  r.less = less;
}

namespace {

// the family `t` reads like, read by that family's reading; throws WriteFailure
Reading ReadFamily(const Tokens& t, int clicks, const std::string& text) {
  Reading r;
  std::optional<size_t> rotate = FindWord(t, kRotateVerbs);
  std::optional<size_t> put = FindWord(t, kPutVerbs);
  size_t angle_at = 0;
  // "turn" with no angle beside a put verb is not a rotation ("put it in, then turn back")
  bool rotates = rotate && (!put || FindAngle(t, *rotate + 1, t.size(), &angle_at));
  std::optional<size_t> motion = FindWord(t, kMotionWords);
  std::optional<size_t> order = FindWord(t, kOrderWords);
  std::optional<size_t> direction = FindWord(t, kDirectionWords);
  std::optional<std::pair<size_t, Family>> same = SameAttribute(t);
  // a rotation shown by pairs of images and said by no angle; put beside it is task 17's "then
  // turn back" (checked first: twist's examples say "from ... to")
  bool twists = rotate && !put && Placeholders(t, 0, t.size()).size() >= 2 &&
                !FindAngle(t, 0, t.size(), &angle_at);
  std::optional<size_t> sweep = FindWord(t, kSweepVerbs);
  // the families that name more than a put: their words decide before a put's reading does
  if (twists) {
    r = ReadTwist(t);
  } else if (sweep && !put) {
    r = ReadSweep(t, *sweep, clicks);
  } else if (put && same && *put < same->first) {
    r = ReadSameAttribute(t, *put, same->first, same->second);
  } else if (motion) {
    r = ReadFollowMotion(t, *motion);
  } else if (order && Placeholders(t, 0, *order).empty() &&
             !Placeholders(t, *order + 1, t.size()).empty()) {
    r = ReadFollowOrder(t, *order);
  } else if (put && direction && *put < *direction) {
    r = ReadOldNeighbour(t, *put, *direction, clicks);
  } else if (FindWord(t, kRearrangeVerbs)) {
    r = ReadRearrange(t);
  } else if (rotates) {
    r = ReadRotate(t, *rotate, clicks);
  } else if (put) {
    r = ReadPut(t, *put, clicks);
  } else {
    CannotRead("no action it knows (put, rotate, rearrange, ...) in '" + text + "'");
  }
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
  // and so are the made-up adjectives its examples compare by
  Comparisons compared;
  bool less = false;
  Tokens all = TakeComparisons(ApplyDefinitions(Tokenize(text)), &compared, &less);
  PlaceWords(all);
  CorrectSpelling(all);
  Tokens t = FollowCorrection(all);
  if (t.empty()) CannotRead("it is empty");
  RefuseUnknownComparisons(t);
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
  if (!compared.word.empty()) ComparedPut(compared, less, r);
  return r;
}

namespace {

// the frame a family is read by, by the names for them
const char* FrameName(Family family) {
  switch (family) {
    case Family::kPut:
      return "put";
    case Family::kPutFromScene:
      return "put from scene";
    case Family::kRotate:
      return "rotate";
    case Family::kRearrange:
      return "rearrange";
    case Family::kRearrangeRestore:
      return "rearrange then restore";
    case Family::kPutInOrder:
      return "put in order";
    case Family::kFollowMotion:
      return "follow motion";
    case Family::kFollowOrder:
      return "follow order";
    case Family::kOldNeighbour:
      return "old neighbour";
    case Family::kTwist:
      return "twist";
    case Family::kSameTexture:
      return "same texture";
    case Family::kSameProfile:
      return "same profile";
    case Family::kSweep:
      return "sweep";
    case Family::kNovelAdj:
      return "put by a defined adjective";
  }
  return "";
}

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
  std::vector<std::pair<std::string, std::string>> out = {{"frame", FrameName(r.family)}};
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
