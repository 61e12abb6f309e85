#include "i2a/llm/frames.h"

#include <algorithm>
#include <map>

#include "i2a/llm/wordnet.h"

namespace i2a::llm {
namespace {

using wordnet::Pos;

// ---- the frames and their words ----

enum class Frame { kNone, kPut, kLocate, kRotate, kRearrange, kRestore, kSweep };

// verbs by frame, as base forms. kLocate: the object is the subject ("{x} goes in {y}")
const char* const kPutVerbs[] = {
    "put",      "place",    "move",  "drop", "set",      "bring",   "stack", "insert",
    "pick",     "take",     "carry", "lay",  "transfer", "deposit", "load",  "get",
    "position", "relocate", "grab",  "lift", "gather",   "collect", "pile",  "stick",
    "pop",      "slide",    "shift", "toss", "plop",     "stuff",   "fetch", "grasp"};
const char* const kLocateVerbs[] = {"go",   "belong", "end",  "sit",  "land", "be",
                                    "stay", "fit",    "rest", "wind", "lie"};
const char* const kRotateVerbs[] = {"rotate",  "spin",   "turn",  "twist",
                                    "revolve", "swivel", "pivot", "twirl"};
const char* const kRotateNouns[] = {"turn", "rotation", "spin", "twist", "revolution"};
const char* const kSweepVerbs[] = {"sweep", "push", "brush", "shove", "nudge", "scoot"};
const char* const kRearrangeVerbs[] = {
    "rearrange", "arrange", "reorganize", "reorganise", "reposition", "reproduce", "recreate",
    "replicate", "copy",    "mirror",     "match",      "rebuild",    "organize",  "organise"};
const char* const kRestoreWords[] = {"restore", "return",   "reset",      "undo",     "revert",
                                     "back",    "original", "originally", "initial",  "initially",
                                     "started", "start",    "beginning",  "reinstate"};
// WordNet words that place a verb it does not list in a frame, when its senses' synsets or
// their hypernyms hold one
const std::map<std::string, Frame>& FrameAnchors() {
  static const std::map<std::string, Frame> anchors = {
      {"put", Frame::kPut},           {"place", Frame::kPut},
      {"set", Frame::kPut},           {"lay", Frame::kPut},
      {"position", Frame::kPut},      {"deposit", Frame::kPut},
      {"insert", Frame::kPut},        {"move", Frame::kPut},
      {"displace", Frame::kPut},      {"transfer", Frame::kPut},
      {"take", Frame::kPut},          {"get hold of", Frame::kPut},
      {"carry", Frame::kPut},         {"bring", Frame::kPut},
      {"lodge", Frame::kPut},         {"rotate", Frame::kRotate},
      {"revolve", Frame::kRotate},    {"turn", Frame::kRotate},
      {"spin", Frame::kRotate},       {"swivel", Frame::kRotate},
      {"sweep", Frame::kSweep},       {"push", Frame::kSweep},
      {"brush", Frame::kSweep},       {"shove", Frame::kSweep},
      {"arrange", Frame::kRearrange}, {"rearrange", Frame::kRearrange},
      {"restore", Frame::kRestore},   {"reinstate", Frame::kRestore}};
  return anchors;
}

const char* FrameVerb(Frame f) {
  switch (f) {
    case Frame::kPut:
      return "put";
    case Frame::kRotate:
      return "rotate";
    case Frame::kSweep:
      return "sweep";
    case Frame::kRearrange:
      return "rearrange";
    case Frame::kRestore:
      return "restore";
    default:
      return "";
  }
}

const char* const kPrepositions[] = {"into", "in",     "inside", "onto",   "on",
                                     "to",   "within", "atop",   "toward", "towards"};
const char* const kThenWords[] = {"then",    "next", "afterwards", "after",       "later",
                                  "finally", "once", "lastly",     "subsequently"};
const char* const kPronouns[] = {"it", "them", "they", "one", "ones"};
const char* const kPointingWords[] = {"this", "that", "these", "those", "here", "there"};
const char* const kArticles[] = {"the", "a", "an", "some"};
// heads of a description that name no shape: "the red object", "the green one"
const char* const kGenericHeads[] = {"object", "objects", "one",   "ones",  "thing",
                                     "things", "item",    "items", "piece", "pieces",
                                     "block",  "blocks",  "shape", "shapes"};
const char* const kQuantifiers[] = {"all", "every", "each", "everything", "any", "both"};
const char* const kTextureWords[] = {"texture", "textures", "textured",  "colour",
                                     "colours", "color",    "colors",    "coloured",
                                     "colored", "pattern",  "patterned", "patterns"};
const char* const kProfileWords[] = {"profile", "outline", "silhouette", "shape",
                                     "shaped",  "form",    "shapes",     "outlines"};
const char* const kDirectionWords[] = {"north", "south", "east", "west"};
// how a sweep keeps a line clear: "without exceeding", "but don't go past", "staying clear of"
const char* const kLimitCues[] = {"without", "not",      "dont",  "never",    "avoid",  "avoiding",
                                  "clear",   "short",    "past",  "beyond",   "exceed", "exceeding",
                                  "cross",   "crossing", "touch", "touching", "behind", "before"};
const char* const kSweepCounts[] = {"all",  "any", "one",   "two",  "three", "four",
                                    "five", "of",  "every", "each", "single"};
// things that are there besides the objects, which an instruction may name without naming an
// object: "on the table", "in the workspace"
const char* const kSceneNouns[] = {
    "table",   "tabletop", "workspace", "desk",          "surface",     "scene",   "image",
    "picture", "frame",    "frames",    "layout",        "arrangement", "setup",   "spatula",
    "robot",   "arm",      "way",       "order",         "sequence",    "step",    "steps",
    "side",    "place",    "position",  "spot",          "time",        "example", "examples",
    "degree",  "degrees",  "radian",    "radians",       "clockwise",   "thanks",  "please",
    "bit",     "rest",     "stuff",     "configuration", "state"};

// function words the frames read past: "for", "with", "as", "like"
const char* const kFunctionWords[] = {
    "for",   "with",   "as",     "like",    "of",      "at",      "by",       "its",    "their",
    "they",  "is",     "are",    "was",     "were",    "be",      "been",     "will",   "can",
    "could", "would",  "should", "must",    "need",    "needs",   "want",     "wants",  "like",
    "love",  "please", "so",     "that",    "which",   "whose",   "who",      "what",   "where",
    "how",   "there",  "here",   "i",       "id",      "im",      "me",       "my",     "you",
    "your",  "we",     "us",     "lets",    "let",     "just",    "also",     "too",    "well",
    "very",  "now",    "first",  "done",    "if",      "were",    "them",     "all",    "both",
    "other", "same",   "way",    "shown",   "show",    "shows",   "these",    "those",  "up",
    "down",  "around", "over",   "thanks",  "than",    "d",       "ll",       "s",      "mind",
    "sure",  "make",   "makes",  "look",    "looks",   "see",     "find",     "has",    "have",
    "had",   "using",  "use",    "staying", "keep",    "keeping", "together", "into",   "out",
    "off",   "no",     "wait",   "scratch", "thought", "oops",    "rather",   "bother", "mean",
    "or"};

bool Known(const std::string& w) { return KnownWords().count(w) > 0; }

bool IsCatalogue(const Token& t) {
  return t.kind == Token::Kind::kWord && CatalogueWords().count(t.text) > 0;
}

// whether t[i] names something of the catalogue: "shaped" only in "L-shaped" (elsewhere it says
// what objects share: "shaped like {base_obj}")
bool NamesCatalogue(const Tokens& t, size_t i) {
  if (t[i].Is("shaped")) return i > 0 && t[i - 1].Is("l");
  return IsCatalogue(t[i]);
}

bool IsScene(const Token& t) {
  return t.IsPlaceholder() && t.text.find("scene") != std::string::npos;
}
bool IsFrameImage(const Token& t) { return t.IsPlaceholder() && t.text.rfind("frame", 0) == 0; }
// a placeholder that shows an object (not a scene or a frame)
bool IsObjectImage(const Token& t) { return t.IsPlaceholder() && !IsScene(t) && !IsFrameImage(t); }

bool IsNumberWord(const Token& t) {
  static const char* const kNumbers[] = {
      "zero",  "one",     "two",    "three",   "four",    "five",   "six",     "seven",
      "eight", "nine",    "ten",    "fifteen", "twenty",  "thirty", "forty",   "fifty",
      "sixty", "seventy", "eighty", "ninety",  "hundred", "pi",     "quarter", "half"};
  return t.kind == Token::Kind::kNumber || IsWordOf(t, kNumbers);
}

// ---- words to frames, through WordNet ----

struct Placed {
  Frame frame = Frame::kNone;
  bool ambiguous = false;
};

// the frame WordNet's senses of `base` lead to: the first sense (most frequent first) whose
// synset or hypernyms hold an anchor, at its nearest level; two frames there is ambiguous
Placed FrameThroughWordNet(const std::string& base) {
  for (const wordnet::Sense& sense : wordnet::VerbSenses(base)) {
    for (const std::vector<std::string>& level : sense) {
      std::set<Frame> frames;
      for (const std::string& w : level) {
        auto it = FrameAnchors().find(w);
        if (it != FrameAnchors().end() && w != base) frames.insert(it->second);
      }
      if (frames.size() == 1) return {*frames.begin(), false};
      if (frames.size() > 1) {
        // "turn" is also a move: the nearer sense of turning decides for a rotation
        if (frames.count(Frame::kRotate) && frames.count(Frame::kPut) && frames.size() == 2) {
          return {Frame::kRotate, false};
        }
        return {Frame::kNone, true};
      }
    }
  }
  return {};
}

// ---- clauses and their slots ----

struct Span {
  size_t from = 0, to = 0;
  bool empty() const { return from >= to; }
};

// clauses end at a sentence's end, a comma or colon, before "then" (next, finally ...), and at
// "and" before a verb or "then"
std::vector<Span> Clauses(const Tokens& t) {
  std::vector<Span> out;
  size_t start = 0;
  auto close = [&](size_t end) {
    if (end > start) out.push_back({start, end});
  };
  for (size_t i = 0; i < t.size(); ++i) {
    const Token& x = t[i];
    bool verb_after =
        i + 1 < t.size() && (IsWordOf(t[i + 1], kPutVerbs) || IsWordOf(t[i + 1], kRotateVerbs) ||
                             IsWordOf(t[i + 1], kSweepVerbs) || IsWordOf(t[i + 1], kThenWords) ||
                             IsWordOf(t[i + 1], kRestoreWords));
    if (x.EndsSentence() || x.IsPunct(',') || x.IsPunct(':')) {
      close(i);
      start = i + 1;
    } else if (IsWordOf(x, kThenWords) || (x.Is("and") && verb_after)) {
      close(i);
      start = i;
    }
  }
  close(t.size());
  return out;
}

// the description words of an object phrase: articles, catalogue words, "and" between them, a
// generic head ("object", "one"), "letter" and the letter after it
bool IsDescriptionWord(const Tokens& t, size_t i) {
  const Token& x = t[i];
  if (x.kind != Token::Kind::kWord) return false;
  if (i > 0 && t[i - 1].Is("letter")) return true;
  return NamesCatalogue(t, i) || IsWordOf(x, kArticles) || IsWordOf(x, kGenericHeads) ||
         x.Is("and") || x.Is("letter");
}

// the first object phrase in [from, to): a placeholder of an object, pointing words ("this
// one"), a pronoun, or a run of description words holding a catalogue word
struct Phrase {
  Span span;
  enum class Kind { kNone, kImage, kWords, kPointing, kPronoun, kEverything } kind = Kind::kNone;
  bool empty() const { return kind == Kind::kNone; }
};

Phrase FindPhrase(const Tokens& t, size_t from, size_t to) {
  to = std::min(to, t.size());
  for (size_t i = from; i < to; ++i) {
    if (IsObjectImage(t[i])) {
      size_t a = i;
      while (a > from && IsWordOf(t[a - 1], kArticles)) --a;
      return {{a, i + 1}, Phrase::Kind::kImage};
    }
  }
  for (size_t i = from; i < to; ++i) {
    if (!IsDescriptionWord(t, i)) continue;
    size_t end = i;
    bool named = false;
    for (; end < to && IsDescriptionWord(t, end); ++end) named |= NamesCatalogue(t, end);
    // a run of one article and a generic head names an object by pronoun ("the other one")
    while (end > i && (t[end - 1].Is("and") || IsWordOf(t[end - 1], kArticles))) --end;
    if (named && end > i) return {{i, end}, Phrase::Kind::kWords};
    i = end;
  }
  for (size_t i = from; i < to; ++i) {
    if (IsWordOf(t[i], kPointingWords)) {
      size_t end = i + 1;
      if (end < to && IsWordOf(t[end], kGenericHeads)) ++end;
      return {{i, end}, Phrase::Kind::kPointing};
    }
    if (t[i].Is("everything") || (t[i].Is("all") && !(i + 1 < to && t[i + 1].Is("of")))) {
      return {{i, i + 1}, Phrase::Kind::kEverything};
    }
    if (IsWordOf(t[i], kPronouns) || (t[i].Is("the") && i + 1 < to && t[i + 1].Is("other"))) {
      return {{i, i + 1}, Phrase::Kind::kPronoun};
    }
  }
  return {};
}

// where a clause's target starts: its first preposition not followed by a scene ("in
// {scene}") or a verb ("to match"), or "there"/"here" said for a place
size_t TargetStart(const Tokens& t, size_t from, size_t to) {
  for (size_t i = from; i < to; ++i) {
    if (IsWordOf(t[i], kPrepositions)) {
      size_t k = i + 1;
      if (k < to && t[k].Is("the")) ++k;
      if (k < to && IsScene(t[k])) continue;
      if (t[i].Is("to") && k < to && t[k].kind == Token::Kind::kWord &&
          !wordnet::BaseForm(t[k].text, Pos::kVerb).empty() && !IsCatalogue(t[k]) &&
          !IsWordOf(t[k], kArticles) && !IsWordOf(t[k], kPointingWords) &&
          !IsWordOf(t[k], kPronouns) && !IsWordOf(t[k], kRestoreWords)) {
        continue;  // "to match", "to end up"
      }
      return i;
    }
    // "put it there", but not "there is a red object"
    bool exists = i + 1 < to && (t[i + 1].Is("is") || t[i + 1].Is("are") || t[i + 1].Is("s") ||
                                 t[i + 1].Is("was"));
    if ((t[i].Is("there") || t[i].Is("here")) && i > from && !exists) return i - 1;
  }
  return std::string::npos;
}

struct ClauseReading {
  Span clause;
  Frame frame = Frame::kNone;
  size_t verb = std::string::npos;
  Phrase object, target;
  bool restore = false;
};

Frame VerbFrame(const Token& x) {
  if (IsWordOf(x, kRotateVerbs)) return Frame::kRotate;
  if (IsWordOf(x, kSweepVerbs)) return Frame::kSweep;
  if (IsWordOf(x, kPutVerbs)) return Frame::kPut;
  if (IsWordOf(x, kLocateVerbs)) return Frame::kLocate;
  if (x.Is("restore") || x.Is("return") || x.Is("reset") || x.Is("undo") || x.Is("revert")) {
    return Frame::kRestore;
  }
  return Frame::kNone;
}

ClauseReading ReadClause(const Tokens& t, Span c) {
  ClauseReading r;
  r.clause = c;
  for (size_t i = c.from; i < c.to && r.verb == std::string::npos; ++i) {
    Frame f = VerbFrame(t[i]);
    // "be" is a frame only before a place: "{x} should be in {y}"
    if (f == Frame::kNone || (t[i].Is("be") && TargetStart(t, i + 1, c.to) != i + 1)) continue;
    r.frame = f;
    r.verb = i;
  }
  r.restore = FindWordAt(t, kRestoreWords, c.from, c.to) != std::string::npos;
  size_t after = r.verb == std::string::npos ? c.from : r.verb + 1;
  size_t target = TargetStart(t, after, c.to);
  if (target != std::string::npos) {
    size_t k = target + 1;
    if (t[target].Is("to") && k < c.to && IsWordOf(t[k], kPrepositions)) ++k;  // "on to"
    r.target =
        FindPhrase(t, t[target + 1].Is("there") || t[target + 1].Is("here") ? target + 1 : k, c.to);
    if (t[target].kind == Token::Kind::kWord &&
        (t[target + 1].Is("there") || t[target + 1].Is("here"))) {
      r.target = {{target + 1, target + 2}, Phrase::Kind::kPointing};
    }
  }
  size_t object_end = target == std::string::npos ? c.to : target;
  // the verb's object, or (kLocate, a passive, a desire) the phrase before the verb
  if (r.frame != Frame::kLocate && r.verb != std::string::npos) {
    r.object = FindPhrase(t, r.verb + 1, object_end);
  }
  if (r.object.empty() && r.verb != std::string::npos) r.object = FindPhrase(t, c.from, r.verb);
  if (r.object.empty() && r.verb == std::string::npos) r.object = FindPhrase(t, c.from, object_end);
  return r;
}

std::string Text(const Tokens& t, const Phrase& p) { return Join(t, p.span.from, p.span.to); }

// the catalogue words of a phrase, for a scene's objects named by texture: "red swirl"
std::string CatalogueText(const Tokens& t, const Phrase& p) {
  std::string out;
  for (size_t i = p.span.from; i < p.span.to; ++i) {
    // "red and yellow polka dot": an "and" between two colours is part of the texture's name
    bool joins = t[i].Is("and") && i > p.span.from && i + 1 < p.span.to && IsCatalogue(t[i - 1]) &&
                 IsCatalogue(t[i + 1]);
    if ((IsCatalogue(t[i]) && !IsWordOf(t[i], kGenericHeads)) || joins) {
      out += (out.empty() ? "" : " ") + t[i].text;
    }
  }
  return out;
}

// ---- the frames' own sentences ----

class Reader {
 public:
  Reader(const Tokens& t, int clicks) : t_(t), clicks_(clicks) {
    for (Span c : Clauses(t)) {
      ClauseReading r = ReadClause(t, c);
      // without clicks, "this" and "that" point at nothing: they stand for what was named
      for (Phrase* p : {&r.object, &r.target}) {
        if (clicks == 0 && p->kind == Phrase::Kind::kPointing) p->kind = Phrase::Kind::kPronoun;
      }
      clauses_.push_back(r);
    }
  }

  Rephrasing Read() {
    Rephrasing out;
    std::string sentence;
    if (std::vector<std::string> frames = FrameImages(); frames.size() >= 2) {
      sentence = Follow(frames, out);
    } else if (Twist()) {
      sentence = TwistSentence(out);
    } else if (Scene()) {
      sentence = SceneSentence(out);
    } else if (Attribute()) {
      sentence = SameSentence(out);
    } else if (Has(Frame::kSweep)) {
      sentence = SweepSentence(out);
    } else if (RotateClause()) {
      sentence = RotateSentence(out);
    } else if (Has(Frame::kRotate)) {
      out.reading = "rotate";
      out.question = "by how much should it be rotated (an angle in degrees or radians)?";
    } else if (Direction() != std::string::npos) {
      sentence = NeighbourSentence(out);
    } else if (Has(Frame::kPut) || Has(Frame::kLocate) || HasTargetOnly()) {
      sentence = PutSentence(out);
    } else {
      out.question = "what should the robot do: put, rotate, rearrange, sweep ...?";
    }
    if (!sentence.empty()) out.tokens = Tokenize(sentence);
    out.unplaced = Unplaced();
    return out;
  }

 private:
  bool Has(Frame f) const {
    return std::any_of(clauses_.begin(), clauses_.end(),
                       [f](const ClauseReading& c) { return c.frame == f; });
  }
  bool HasTargetOnly() const {
    return std::any_of(clauses_.begin(), clauses_.end(), [](const ClauseReading& c) {
      return !c.target.empty() && !c.object.empty();
    });
  }

  std::vector<std::string> FrameImages() const {
    std::vector<std::string> out;
    for (const Token& x : t_) {
      if (IsFrameImage(x)) out.push_back("{" + x.text + "}");
    }
    return out;
  }

  // the first placeholder of an object, or ""
  std::string ObjectImage() const {
    for (const Token& x : t_) {
      if (IsObjectImage(x)) return "{" + x.text + "}";
    }
    return "";
  }

  // frames with an object moving through them are a motion; without one, an order of moves
  std::string Follow(const std::vector<std::string>& frames, Rephrasing& out) {
    std::string list;
    for (const std::string& f : frames) list += " " + f;
    std::string object = ObjectImage();
    if (!object.empty()) {
      out.reading = "follow motion: object " + object + ", frames" + list;
      return "follow this motion for " + object + ":" + list + ".";
    }
    out.reading = "follow order: frames" + list;
    return "stack objects in this order" + list + ".";
  }

  // pairs of before and after images, a rotate verb and no angle
  bool Twist() const {
    int before = 0;
    for (const Token& x : t_) before += x.IsPlaceholder() && x.text.rfind("before", 0) == 0;
    return before >= 1 && Has(Frame::kRotate);
  }

  std::string TwistSentence(Rephrasing& out) {
    std::string examples, texture;
    for (size_t i = 0; i < t_.size(); ++i) {
      if (t_[i].IsPlaceholder() && t_[i].text.rfind("before", 0) == 0) {
        size_t k = i + 1;
        while (k < t_.size() && !t_[k].IsPlaceholder()) ++k;
        if (k == t_.size()) CannotRead("its twist example {" + t_[i].text + "} has no after image");
        examples += " from {" + t_[i].text + "} to {" + t_[k].text + "}.";
      }
    }
    for (auto c = clauses_.rbegin(); c != clauses_.rend() && texture.empty(); ++c) {
      if (c->frame == Frame::kRotate && !c->object.empty()) texture = CatalogueText(t_, c->object);
    }
    if (texture.empty()) {
      out.question = "which objects should be twisted (their colour or texture)?";
      return "";
    }
    out.reading = "twist: objects of texture '" + texture + "', examples" + examples;
    return "\"twist\" is defined as rotating object a specific angle. for examples:" + examples +
           " now twist all " + texture + " objects.";
  }

  size_t ScenePos() const {
    for (size_t i = 0; i < t_.size(); ++i) {
      if (IsScene(t_[i])) return i;
    }
    return std::string::npos;
  }
  bool Scene() const { return ScenePos() != std::string::npos; }

  // a scene and a put of objects named by texture is 02; a scene and the objects at large
  // ("the table", "everything", "the objects") is a rearrangement to it, maybe then undone
  std::string SceneSentence(Rephrasing& out) {
    std::string scene = "{" + t_[ScenePos()].text + "}";
    std::string dragged, base;
    Phrase mention;
    for (const ClauseReading& c : clauses_) {
      Phrase object = c.object;
      if (object.kind == Phrase::Kind::kPronoun && !mention.empty()) object = mention;
      if ((c.frame == Frame::kPut || c.frame == Frame::kLocate || c.verb == std::string::npos) &&
          !c.target.empty() && object.kind == Phrase::Kind::kWords &&
          c.target.kind == Phrase::Kind::kWords) {
        dragged = CatalogueText(t_, object);
        base = CatalogueText(t_, c.target);
        break;
      }
      if (object.kind == Phrase::Kind::kWords) mention = object;
    }
    if (!dragged.empty() && !base.empty()) {
      out.reading =
          "put from scene: object '" + dragged + "' seen in " + scene + ", target '" + base + "'";
      return "put the " + dragged + " object in " + scene + " into the " + base + " object.";
    }
    bool restore = false;
    for (const ClauseReading& c : clauses_) restore |= c.restore && c.clause.from > ScenePos();
    // "rearrange the objects back to how they were in {scene}" names the scene as the goal
    restore &= !std::any_of(clauses_.begin(), clauses_.end(), [&](const ClauseReading& c) {
      return c.restore && c.clause.from <= ScenePos() && ScenePos() < c.clause.to;
    });
    out.reading =
        std::string(restore ? "rearrange then restore" : "rearrange") + ": scene " + scene;
    return "rearrange to this " + scene + (restore ? " and then restore." : ".");
  }

  // "all objects shaped like {base_obj}", "everything that shares {base_obj}'s texture": a
  // quantifier, an attribute, and the object the others match
  const char* AttributeName() const {
    bool texture = FindWordAt(t_, kTextureWords, 0, t_.size()) != std::string::npos;
    bool profile = FindWordAt(t_, kProfileWords, 0, t_.size()) != std::string::npos;
    if (texture == profile) return nullptr;
    return texture ? "texture" : "profile";
  }
  // many objects: a quantifier, or a plural ("the objects of {base_obj}'s shape")
  bool Attribute() const {
    static const char* const kPlurals[] = {"objects", "ones", "things", "items", "them"};
    return AttributeName() && (FindWordAt(t_, kQuantifiers, 0, t_.size()) != std::string::npos ||
                               FindWordAt(t_, kPlurals, 0, t_.size()) != std::string::npos);
  }

  std::string SameSentence(Rephrasing& out) {
    const char* attribute = AttributeName();
    Phrase base;
    for (const ClauseReading& c : clauses_) {
      for (const Phrase& p : {c.object, c.target}) {
        if (base.empty() && (p.kind == Phrase::Kind::kImage || p.kind == Phrase::Kind::kWords)) {
          base = p;
        }
      }
    }
    if (base.empty()) {
      out.question = std::string("which object's ") + attribute + " should the others match?";
      return "";
    }
    out.reading = std::string("same ") + attribute + ": base " + Text(t_, base);
    return std::string("put all objects with the same ") + attribute + " as " + Text(t_, base) +
           " into it.";
  }

  std::string SweepSentence(Rephrasing& out) {
    const ClauseReading* sweep = nullptr;
    for (const ClauseReading& c : clauses_) {
      if (c.frame == Frame::kSweep && !sweep) sweep = &c;
    }
    Phrase objects = sweep->object, bounds = sweep->target;
    // how many: the count words before the objects ("all", "two of the"), wherever they stand
    std::string count;
    size_t i = objects.empty() ? sweep->verb + 1 : objects.span.from;
    size_t first = i;
    while (first > 0 && (IsWordOf(t_[first - 1], kSweepCounts) || t_[first - 1].Is("the"))) --first;
    for (size_t k = first; k < i; ++k) count += t_[k].text + " ";
    // the line: the last object named after a cue of keeping clear of it
    size_t cue = FindWordAt(t_, kLimitCues, bounds.empty() ? i : bounds.span.to, t_.size());
    Phrase line;
    for (size_t k = cue; k < t_.size();) {
      Phrase p = FindPhrase(t_, k, t_.size());
      if (p.empty()) break;
      line = p;
      k = p.span.to;
    }
    out.reading = "sweep: objects " + (objects.empty() ? "?" : count + Text(t_, objects)) +
                  ", zone " + (bounds.empty() ? "?" : Text(t_, bounds)) + ", line " +
                  (line.empty() ? "?" : Text(t_, line));
    if (objects.empty()) out.question = "which objects should be swept?";
    if (bounds.empty()) out.question = "into which zone should they be swept?";
    if (line.empty()) out.question = "which line must they keep clear of?";
    if (!out.question.empty()) return "";
    return "sweep " + count + Text(t_, objects) + " into " + Text(t_, bounds) +
           " without exceeding " + Text(t_, line) + ".";
  }

  // a rotate verb or noun ("a 30 degree turn") with an angle in its sentence
  const ClauseReading* RotateClause() const {
    for (const ClauseReading& c : clauses_) {
      size_t end = SentenceEnd(t_, c.clause.from), from = c.clause.from;
      while (from > 0 && !t_[from - 1].EndsSentence()) --from;
      bool angle = false, rotation = false;
      for (size_t i = from; i < end; ++i) {
        angle |= IsNumberWord(t_[i]);
        rotation |= IsWordOf(t_[i], kRotateVerbs) || IsWordOf(t_[i], kRotateNouns);
      }
      if (angle && rotation) return &c;
    }
    return nullptr;
  }

  std::string RotateSentence(Rephrasing& out) {
    const ClauseReading* c = RotateClause();
    size_t end = SentenceEnd(t_, c->clause.from), from = c->clause.from;
    while (from > 0 && !t_[from - 1].EndsSentence()) --from;
    Phrase object;
    for (size_t k = from; k < end && object.empty();) {
      Phrase p = FindPhrase(t_, k, end);
      if (p.empty()) break;
      bool pronoun = p.kind == Phrase::Kind::kPronoun || p.kind == Phrase::Kind::kPointing;
      if (!pronoun || clicks_ > 0) object = p;
      k = p.span.to;
    }
    if (object.empty()) {
      out.question = "which object should be rotated?";
      return "";
    }
    // the angle and its sense, from the rest of the sentence
    std::string rest;
    for (size_t i = from; i < end; ++i) {
      if (i >= object.span.from && i < object.span.to) continue;
      if (IsNumberWord(t_[i]) || t_[i].IsPunct('-') || t_[i].IsPunct('/') || t_[i].IsPunct('*') ||
          t_[i].kind == Token::Kind::kWord) {
        rest += " " + Join(t_, i, i + 1);
      }
    }
    out.reading = "rotate: object " + Text(t_, object) + ", angle from '" + rest.substr(1) + "'";
    return "rotate " + Text(t_, object) + " by" + rest + ".";
  }

  size_t Direction() const {
    bool put = Has(Frame::kPut) || Has(Frame::kLocate);
    size_t d = FindWordAt(t_, kDirectionWords, 0, t_.size());
    return put ? d : std::string::npos;
  }

  std::string NeighbourSentence(Rephrasing& out) {
    Rephrasing put;
    Move move = Moves(put);
    if (!put.question.empty() || move.targets.empty()) {
      out.question = put.question.empty() ? "where should the object go?" : put.question;
      return "";
    }
    std::string dragged = Text(t_, move.object), base = Text(t_, move.targets[0]);
    std::string direction = t_[Direction()].text;
    out.reading = "old neighbour: object " + dragged + ", target " + base + ", then its old " +
                  direction + " neighbour into it";
    return "first put " + dragged + " into " + base +
           " then put the object that was previously at its " + direction + " into the same " +
           base + ".";
  }

  // the object a put moves and the places it goes, clause by clause: a verb pair ("grab X and
  // drop it into Y") shares its object; "it" and "them" stand for the object named before
  struct Move {
    Phrase object;
    std::vector<Phrase> targets;
    bool restore = false;
  };

  Move Moves(Rephrasing& out) {
    Move m;
    Phrase mention;
    for (const ClauseReading& c : clauses_) {
      Phrase object = c.object;
      bool pronoun = object.kind == Phrase::Kind::kPronoun;
      if (pronoun && !mention.empty()) object = mention;
      if (m.object.empty() && !object.empty() && !pronoun) m.object = object;
      if (m.object.empty() && pronoun && mention.empty() && !c.target.empty()) {
        out.question = "which object goes into " + Text(t_, c.target) + "?";
      }
      // "into {a}, then {b}": a place said alone after the first is another place
      if (c.verb == std::string::npos && c.target.empty() && !m.targets.empty() && !c.restore &&
          (c.object.kind == Phrase::Kind::kImage || c.object.kind == Phrase::Kind::kWords ||
           c.object.kind == Phrase::Kind::kPointing)) {
        if (Text(t_, m.targets.back()) != Text(t_, c.object)) m.targets.push_back(c.object);
        continue;
      }
      bool back = c.restore && (c.target.empty() || c.target.kind == Phrase::Kind::kWords ||
                                c.target.kind == Phrase::Kind::kPronoun);
      if (back && c.clause.from > 0) {
        m.restore = true;
      } else if (!c.target.empty() && c.target.kind != Phrase::Kind::kPronoun &&
                 (c.frame != Frame::kNone || !m.targets.empty() || c.verb == std::string::npos)) {
        bool same = !m.targets.empty() && Text(t_, m.targets.back()) == Text(t_, c.target);
        if (!same) m.targets.push_back(c.target);
      }
      if (!object.empty() && object.kind != Phrase::Kind::kPronoun) mention = object;
    }
    if (m.object.empty() && out.question.empty()) {
      out.question = m.targets.empty() ? "which object should be moved, and where to?"
                                       : "which object goes into " + Text(t_, m.targets[0]) + "?";
    }
    if (!m.object.empty() && m.targets.empty()) {
      out.question = "where should " + Text(t_, m.object) + " go?";
    }
    return m;
  }

  std::string PutSentence(Rephrasing& out) {
    Move m = Moves(out);
    if (!out.question.empty()) {
      if (!m.targets.empty()) out.reading = "put: target " + Text(t_, m.targets[0]);
      if (!m.object.empty()) out.reading = "put: object " + Text(t_, m.object);
      return "";
    }
    if (m.targets.size() > 2) {
      out.question = "which two places, in turn, should it go to?";
      return "";
    }
    std::string object = Text(t_, m.object);
    std::string sentence = "put " + object + " into " + Text(t_, m.targets[0]);
    out.reading = "put: object " + object + ", target " + Text(t_, m.targets[0]);
    if (m.targets.size() == 2) {
      sentence += " then " + Text(t_, m.targets[1]);
      out.reading += " then " + Text(t_, m.targets[1]);
    }
    sentence += ".";
    if (m.restore) {
      sentence += " finally restore it into its original container.";
      out.reading += ", then back where it started";
    }
    return sentence;
  }

  // the words it could not place, as written
  std::vector<std::string> Unplaced() const {
    std::vector<std::string> out;
    for (const Token& x : t_) {
      if (x.kind == Token::Kind::kWord && !Known(x.text) &&
          std::find(out.begin(), out.end(), x.Written()) == out.end()) {
        out.push_back(x.Written());
      }
    }
    return out;
  }

  const Tokens& t_;
  int clicks_;
  std::vector<ClauseReading> clauses_;
};

}  // namespace

template <size_t N>
void AddAll(std::vector<std::string>& out, const char* const (&list)[N]) {
  out.insert(out.end(), std::begin(list), std::end(list));
}

const std::vector<std::string>& FrameWords() {
  static const std::vector<std::string> words = [] {
    std::vector<std::string> out;
    AddAll(out, kPutVerbs);
    AddAll(out, kLocateVerbs);
    AddAll(out, kRotateVerbs);
    AddAll(out, kRotateNouns);
    AddAll(out, kSweepVerbs);
    AddAll(out, kRearrangeVerbs);
    AddAll(out, kRestoreWords);
    AddAll(out, kPrepositions);
    AddAll(out, kThenWords);
    AddAll(out, kPronouns);
    AddAll(out, kGenericHeads);
    AddAll(out, kQuantifiers);
    AddAll(out, kTextureWords);
    AddAll(out, kProfileWords);
    AddAll(out, kLimitCues);
    AddAll(out, kSceneNouns);
    AddAll(out, kFunctionWords);
    return out;
  }();
  return words;
}

// where a verb may stand: a clause's start, after its subject (an object, a pronoun), a modal,
// "to", "please" or an adverb ("Please just stick it in ...", "{dragged_obj} should go ...")
bool VerbPosition(const Tokens& t, size_t i) {
  static const char* const kBefore[] = {
      "please", "and",  "then",   "to",    "you",    "i",       "we",     "can",        "could",
      "would",  "will", "should", "must",  "kindly", "just",    "now",    "id",         "d",
      "ll",     "lets", "also",   "first", "next",   "finally", "later",  "afterwards", "it",
      "them",   "they", "be",     "been",  "is",     "are",     "gently", "carefully",  "quickly",
      "simply", "go",   "and",    "need",  "needs",  "want"};
  if (i == 0) return true;
  const Token& p = t[i - 1];
  if (IsWordOf(p, kArticles)) return false;  // "a" is also the letter A's name
  return p.kind == Token::Kind::kPunct || p.IsPlaceholder() || IsWordOf(p, kBefore) ||
         IsCatalogue(p) || IsWordOf(p, kGenericHeads) || IsWordOf(p, kPointingWords);
}

void PlaceWords(Tokens& t) {
  for (size_t i = 0; i < t.size(); ++i) {
    Token& x = t[i];
    if (x.kind != Token::Kind::kWord || Known(x.text)) continue;
    std::string written = x.text;
    std::string verb = wordnet::BaseForm(x.text, Pos::kVerb);
    std::string noun = wordnet::BaseForm(x.text, Pos::kNoun);
    if (!verb.empty() && verb != x.text && Known(verb)) {
      x.text = verb;  // "placed", "rotated", "shaped"
    } else if (!noun.empty() && noun != x.text && CatalogueWords().count(noun)) {
      x.text = noun;  // "hearts", "bowls"
    } else if (!verb.empty() && VerbPosition(t, i)) {
      Placed placed = FrameThroughWordNet(verb);
      if (placed.frame == Frame::kNone) continue;
      x.text = FrameVerb(placed.frame);  // "stick", "pivot"
    } else {
      continue;
    }
    x.written = written;
  }
}

void RefuseUnknownThings(const Tokens& t, size_t from, size_t to, bool phrase) {
  for (size_t i = from; i < to && i < t.size(); ++i) {
    const Token& x = t[i];
    if (x.kind != Token::Kind::kWord || x.text.size() < 3 || Known(x.text)) continue;
    if (wordnet::BaseForm(x.text, Pos::kNoun).empty()) continue;
    if (!wordnet::BaseForm(x.text, Pos::kAdjective).empty() ||
        !wordnet::BaseForm(x.text, Pos::kAdverb).empty()) {
      continue;  // "small", "gently": a description's manner, not a thing
    }
    // out of an object phrase, a word that is also a verb may be the action ("sandwich")
    if (!phrase && !wordnet::BaseForm(x.text, Pos::kVerb).empty()) continue;
    throw Refusal("planner: cannot read instruction: '" + x.Written() +
                  "' names no shape, texture or colour of the catalogue; which object "
                  "is the " +
                  x.Written() + "?");
  }
}

Rephrasing Rephrase(const Tokens& t, int clicks) { return Reader(t, clicks).Read(); }

}  // namespace i2a::llm
