#include "i2a/llm/frames.h"

#include <algorithm>
#include <map>
#include <set>

#include "i2a/llm/angles.h"
#include "i2a/llm/families/families.h"
#include "i2a/llm/families/frame_parts.h"
#include "i2a/llm/wordnet.h"

namespace i2a::llm {
namespace frames {

const std::vector<const Part*>& Parts() {
  static const std::vector<const Part*> parts = [] {
    std::vector<const Part*> out;
    for (const FamilySpec& spec : FamilyTable()) {
      // same_texture and same_profile share one part
      if (spec.frame_part && std::find(out.begin(), out.end(), spec.frame_part) == out.end()) {
        out.push_back(spec.frame_part);
      }
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const Part* a, const Part* b) { return a->order < b->order; });
    return out;
  }();
  return parts;
}

namespace {

using wordnet::Pos;

// the lexicons of every part, by what the shared layer asks of them
struct Index {
  std::map<std::string, Frame> heads;           // a clause's verb -> its frame
  std::map<Frame, std::set<std::string>> says;  // a frame -> its heads and words
  std::set<std::string> openers;                // words "and" opens a clause before
  std::map<std::string, Frame> anchors;         // WordNet words -> the frame they place a verb in
  std::map<Frame, const char*> verbs;           // a frame -> the verb a placed verb becomes
};

const Index& Lexicons() {
  static const Index index = [] {
    Index out;
    for (const Part* part : Parts()) {
      for (const Lexicon& lexicon : part->lexicons) {
        std::set<std::string>& says = out.says[lexicon.frame];
        for (Words words : {lexicon.heads, lexicon.words}) {
          for (const char* w : words) {
            says.insert(w);
            if (lexicon.opens_clause) out.openers.insert(w);
          }
        }
        for (const char* w : lexicon.heads) out.heads.emplace(w, lexicon.frame);
        for (const char* w : lexicon.anchors) out.anchors.emplace(w, lexicon.frame);
        if (lexicon.verb) out.verbs[lexicon.frame] = lexicon.verb;
      }
    }
    return out;
  }();
  return index;
}

}  // namespace

bool Says(const Token& x, Frame frame) {
  auto it = Lexicons().says.find(frame);
  return x.kind == Token::Kind::kWord && it != Lexicons().says.end() &&
         it->second.count(x.text) > 0;
}

namespace {

// ---- the words every frame shares ----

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
// things that are there besides the objects, which an instruction may name without naming an
// object: "on the table", "in the workspace"
const char* const kSceneNouns[] = {
    "table",    "tabletop",   "workspace", "desk",          "surface",     "scene",   "image",
    "picture",  "frame",      "frames",    "layout",        "arrangement", "setup",   "spatula",
    "robot",    "arm",        "way",       "order",         "sequence",    "step",    "steps",
    "side",     "place",      "position",  "spot",          "time",        "example", "examples",
    "degree",   "degrees",    "radian",    "radians",       "clockwise",   "thanks",  "please",
    "bit",      "rest",       "stuff",     "configuration", "state",       "photo",   "photograph",
    "snapshot", "screenshot", "pic",       "diagram",       "drawing"};

// function words the frames read past: "for", "with", "as", "like"
const char* const kFunctionWords[] = {
    "for", "with", "as", "like", "of", "at", "by", "its", "their", "they", "is", "are", "was",
    "were", "be", "been", "will", "can", "could", "would", "should", "must", "need", "needs",
    "want", "wants", "like", "love", "please", "so", "that", "which", "whose", "who", "what",
    "where", "how", "there", "here", "i", "id", "im", "me", "my", "you", "your", "we", "us", "lets",
    "let", "just", "also", "too", "well", "very", "now", "first", "done", "if", "were", "them",
    "all", "both", "other", "same", "way", "shown", "show", "shows", "these", "those", "up", "down",
    "around", "over", "thanks", "than", "d", "ll", "s", "mind", "sure", "make", "makes", "look",
    "looks", "see", "find", "has", "have", "had", "using", "use", "staying", "keep", "keeping",
    "together", "into", "out", "off", "no", "wait", "scratch", "thought", "oops", "rather",
    "bother", "mean", "or", "careful", "care", "while",
    // chatter and its short forms: "pls", "thx", "can u ...", "hey robot"
    "pls", "plz", "thx", "thanx", "ty", "u", "ur", "btw", "asap", "lol", "cheers", "ta", "yo",
    "hey", "hi", "hello", "dear", "sir", "buddy", "pal", "mate", "okay", "ok", "alright"};

bool Known(const std::string& w) { return KnownWords().count(w) > 0; }

bool IsCatalogue(const Token& t) {
  return t.kind == Token::Kind::kWord && CatalogueWords().count(t.text) > 0;
}

// whether t[i] names something of the catalogue: "shaped" only in "L-shaped" (elsewhere it says
// what objects share: "shaped like {base_obj}")
bool NamesCatalogue(const Tokens& t, size_t i) {
  if (t[i].Is("shaped")) return i > 0 && t[i - 1].Is("l");
  // "three" names a shape only in "three-sided rectangle" ("three of the blocks" counts them)
  if (t[i].Is("three")) return i + 1 < t.size() && t[i + 1].Is("sided");
  return IsCatalogue(t[i]);
}

// ---- words to frames, through WordNet ----

struct Placed {
  Frame frame = Frame::kNone;
  bool ambiguous = false;
};

// a put, a rotation and a sweep move things: a sense places a verb in them only when it is a
// motion or a contact ("eat" takes in, and its hypernym "take" is no put)
bool Fits(Frame frame, const wordnet::Sense& sense) {
  bool moves = frame == Frame::kPut || frame == Frame::kRotate || frame == Frame::kSweep;
  return !moves || sense.kind == "verb.motion" || sense.kind == "verb.contact";
}

// the frame WordNet's senses of `base` lead to: the first sense (most frequent first) whose
// synset or hypernyms hold an anchor of a frame it fits, at its nearest level; two frames there
// is ambiguous
Placed FrameThroughWordNet(const std::string& base) {
  for (const wordnet::Sense& sense : wordnet::VerbSenses(base)) {
    for (const std::vector<std::string>& level : sense.levels) {
      std::set<Frame> frames;
      for (const std::string& w : level) {
        auto it = Lexicons().anchors.find(w);
        if (it != Lexicons().anchors.end() && w != base && Fits(it->second, sense)) {
          frames.insert(it->second);
        }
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

// a word "and" opens a clause before: a verb or particle of a frame whose lexicon says so
bool OpensClause(const Token& x) {
  return x.kind == Token::Kind::kWord && Lexicons().openers.count(x.text) > 0;
}

// clauses end at a sentence's end, a comma or colon, before "then" (next, finally ...), and at
// "and" before a verb or "then"
std::vector<Span> Clauses(const Tokens& t) {
  std::vector<Span> out;
  size_t start = 0;
  auto close = [&](size_t end) {
    if (end > start) out.push_back({start, end});
  };
  bool place = false;  // whether the clause so far names a place
  for (size_t i = 0; i < t.size(); ++i) {
    const Token& x = t[i];
    bool verb_after = i + 1 < t.size() && (IsWordOf(t[i + 1], kThenWords) || OpensClause(t[i + 1]));
    // "into {base_obj_1} first and {base_obj_2} second": a second place, said alone
    verb_after |= place && i + 1 < t.size() && IsObjectImage(t[i + 1]);
    if (x.EndsSentence() || x.IsPunct(',') || x.IsPunct(':')) {
      close(i);
      start = i + 1;
      place = false;
    } else if (IsWordOf(x, kThenWords) || (x.Is("and") && verb_after)) {
      close(i);
      start = i;
      place = false;
    }
    place |= IsWordOf(x, kPrepositions);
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

}  // namespace

bool IsScene(const Token& t) {
  return t.IsPlaceholder() && t.text.find("scene") != std::string::npos;
}

bool IsFrameImage(const Token& t) { return t.IsPlaceholder() && t.text.rfind("frame", 0) == 0; }

bool IsObjectImage(const Token& x) { return x.IsPlaceholder() && !IsScene(x) && !IsFrameImage(x); }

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
    while (end < to && IsDescriptionWord(t, end)) ++end;
    // a run of one article and a generic head names an object by pronoun ("the other one"); the
    // article after it ("this one a 30 degree turn") is no letter A
    while (end > i && (t[end - 1].Is("and") || IsWordOf(t[end - 1], kArticles)) &&
           !(end >= 2 && t[end - 2].Is("letter"))) {
      --end;
    }
    bool named = false;
    for (size_t k = i; k < end; ++k) named |= NamesCatalogue(t, k);
    if (named) return {{i, end}, Phrase::Kind::kWords};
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

namespace {

// where a clause's target starts: its first preposition not followed by a scene ("in
// {scene}") or a verb ("to match"), or "there"/"here" said for a place
size_t TargetStart(const Tokens& t, size_t from, size_t to) {
  for (size_t i = from; i < to; ++i) {
    if (IsWordOf(t[i], kPrepositions)) {
      size_t k = i + 1;
      // "in the {scene}", "in this picture {scene}": where an object is seen
      static const char* const kShown[] = {"the",   "this",  "that",     "picture", "image",
                                           "photo", "scene", "snapshot", "view"};
      while (k < to && k < i + 4 && IsWordOf(t[k], kShown)) ++k;
      if (k < to && IsScene(t[k])) continue;
      k = i + 1;
      if (k < to && t[k].Is("the")) ++k;
      if (t[i].Is("to") && k < to && t[k].kind == Token::Kind::kWord &&
          !wordnet::BaseForm(t[k].text, Pos::kVerb).empty() && !IsCatalogue(t[k]) &&
          !IsWordOf(t[k], kArticles) && !IsWordOf(t[k], kPointingWords) &&
          !IsWordOf(t[k], kPronouns) && !Says(t[k], Frame::kRestore)) {
        continue;  // "to match", "to end up"
      }
      return i;
    }
    // "put it there", but not "there is a red object"
    bool exists = i + 1 < to && (t[i + 1].Is("is") || t[i + 1].Is("are") || t[i + 1].Is("s") ||
                                 t[i + 1].Is("was"));
    // "put it there", "this one goes there": "there" after the clause's verb or its object
    bool after_word = i > from || (i > 0 && t[i - 1].kind == Token::Kind::kWord);
    // "the red object shown there": where it is seen, not where it goes
    static const char* const kSeen[] = {"shown", "seen", "pictured", "visible", "depicted"};
    bool seen = i > 0 && (IsWordOf(t[i - 1], kSeen) || OneOf(t[i - 1].Written(), kSeen));
    if ((t[i].Is("there") || t[i].Is("here")) && after_word && !exists && !seen) return i - 1;
  }
  return std::string::npos;
}

// the frame a clause's verb says, by the lexicons' heads
Frame VerbFrame(const Token& x) {
  if (x.kind != Token::Kind::kWord) return Frame::kNone;
  auto it = Lexicons().heads.find(x.text);
  return it == Lexicons().heads.end() ? Frame::kNone : it->second;
}

// a subject-first put said from its place: the place first ("Into the {base_obj} goes the
// {dragged_obj}"), or as what the clause is about ("The {base_obj} is where the {dragged_obj}
// should end up"); sets r's object and target when the clause says one of them
void ReadInvertedPlace(const Tokens& t, Span c, Clause& r) {
  Phrase place, object;
  if (IsWordOf(t[c.from], kPrepositions)) {
    place = FindPhrase(t, c.from + 1, r.verb);
    object = FindPhrase(t, r.verb + 1, c.to);
  } else {
    for (size_t i = c.from + 1; i + 1 < r.verb; ++i) {
      if (!t[i].Is("where") || !(t[i - 1].Is("is") || t[i - 1].Is("s"))) continue;
      place = FindPhrase(t, c.from, i - 1);
      object = FindPhrase(t, i + 1, r.verb);
    }
  }
  if (place.empty() || object.empty()) return;
  r.target = place;
  r.object = object;
}

// whether t[i] is a verb of receiving after an object named in clause `c` ("the {base_obj}
// should get ...", "the tiger object should receive ...")
bool Receives(const Tokens& t, Span c, size_t i) {
  static const char* const kReceiving[] = {"get", "receive", "take", "hold", "have", "contain"};
  std::string verb = wordnet::BaseForm(t[i].Written(), Pos::kVerb);
  if (!OneOf(verb, kReceiving) || i == c.from) return false;
  Phrase subject = FindPhrase(t, c.from, i);
  return subject.kind == Phrase::Kind::kImage || subject.kind == Phrase::Kind::kWords;
}

Clause ReadClause(const Tokens& t, Span c) {
  Clause r;
  r.span = c;
  for (size_t i = c.from; i < c.to && r.verb == std::string::npos; ++i) {
    Frame f = VerbFrame(t[i]);
    if (f == Frame::kNone && Receives(t, c, i)) f = Frame::kPut;
    // "be" is a frame only before a place: "{x} should be in {y}"
    if (f == Frame::kNone || (t[i].Is("be") && TargetStart(t, i + 1, c.to) != i + 1)) continue;
    r.frame = f;
    r.verb = i;
  }
  r.restore = std::any_of(t.begin() + c.from, t.begin() + c.to,
                          [](const Token& x) { return Says(x, Frame::kRestore); });
  size_t after = r.verb == std::string::npos ? c.from : r.verb + 1;
  size_t target = TargetStart(t, after, c.to);
  // the place a clause names is "there" or "here" ("put it there", "move this here")
  bool there = target != std::string::npos && target + 1 < c.to &&
               (t[target + 1].Is("there") || t[target + 1].Is("here"));
  if (target != std::string::npos) {
    size_t k = target + 1;
    if (t[target].Is("to") && k < c.to && IsWordOf(t[k], kPrepositions)) ++k;  // "on to"
    r.target = FindPhrase(t, there ? target + 1 : k, c.to);
    if (t[target].kind == Token::Kind::kWord && there) {
      r.target = {{target + 1, target + 2}, Phrase::Kind::kPointing};
    }
  }
  // "move this here": the word before "here" is the object's, not a preposition
  bool here = there && !IsWordOf(t[target], kPrepositions);
  size_t object_end = target == std::string::npos ? c.to : here ? target + 1 : target;
  // the verb's object, or (kLocate, a passive, a desire) the phrase before the verb
  if (r.frame != Frame::kLocate && r.verb != std::string::npos) {
    r.object = FindPhrase(t, r.verb + 1, object_end);
  }
  if (r.object.empty() && r.verb != std::string::npos) r.object = FindPhrase(t, c.from, r.verb);
  if (r.object.empty() && r.verb == std::string::npos) r.object = FindPhrase(t, c.from, object_end);
  // "the {base_obj} should get the {dragged_obj}": the place is the subject of a verb of receiving
  if (r.verb != std::string::npos && r.target.empty() && Receives(t, c, r.verb) &&
      !r.object.empty() && r.object.span.from > r.verb) {
    r.target = FindPhrase(t, c.from, r.verb);
  }
  // "into the {base_obj} put the {dragged_obj}": a place before any verb
  bool place_first = r.verb != std::string::npos && IsWordOf(t[c.from], kPrepositions);
  if ((r.frame == Frame::kLocate || place_first) && r.target.empty()) ReadInvertedPlace(t, c, r);
  return r;
}

}  // namespace

std::string Text(const Tokens& t, const Phrase& p) { return Join(t, p.span.from, p.span.to); }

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

Reader::Reader(const Tokens& t, int clicks) : t_(t), clicks_(clicks) {
  for (Span c : Clauses(t)) {
    Clause r = ReadClause(t, c);
    // without clicks, "this" and "that" point at nothing: they stand for what was named; with
    // them, "that container" points at the one clicked
    for (Phrase* p : {&r.object, &r.target}) {
      if (clicks == 0 && p->kind == Phrase::Kind::kPointing) p->kind = Phrase::Kind::kPronoun;
      bool pointed = p->kind == Phrase::Kind::kWords && p->span.from > 0 &&
                     IsWordOf(t[p->span.from - 1], kPointingWords);
      if (clicks > 0 && pointed) *p = {{p->span.from - 1, p->span.to}, Phrase::Kind::kPointing};
    }
    clauses_.push_back(r);
  }
}

bool Reader::Has(Frame f) const {
  return std::any_of(clauses_.begin(), clauses_.end(),
                     [f](const Clause& c) { return c.frame == f; });
}

std::vector<std::string> Reader::FrameImages() const {
  std::vector<std::string> out;
  for (const Token& x : t_) {
    if (IsFrameImage(x)) out.push_back("{" + x.text + "}");
  }
  return out;
}

size_t Reader::ScenePos() const {
  for (size_t i = 0; i < t_.size(); ++i) {
    if (IsScene(t_[i])) return i;
  }
  return std::string::npos;
}

namespace {

// the words of `t` it could not place, as written
std::vector<std::string> Unplaced(const Tokens& t) {
  std::vector<std::string> out;
  for (const Token& x : t) {
    if (x.kind == Token::Kind::kWord && !Known(x.text) &&
        std::find(out.begin(), out.end(), x.Written()) == out.end()) {
      out.push_back(x.Written());
    }
  }
  return out;
}

template <size_t N>
void AddAll(std::vector<std::string>& out, const char* const (&list)[N]) {
  out.insert(out.end(), std::begin(list), std::end(list));
}

}  // namespace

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

}  // namespace frames

const std::vector<std::string>& FrameWords() {
  static const std::vector<std::string> words = [] {
    std::vector<std::string> out;
    for (const frames::Part* part : frames::Parts()) {
      for (const frames::Lexicon& lexicon : part->lexicons) {
        out.insert(out.end(), lexicon.heads.begin(), lexicon.heads.end());
        out.insert(out.end(), lexicon.words.begin(), lexicon.words.end());
      }
      for (frames::Words words : part->known) out.insert(out.end(), words.begin(), words.end());
    }
    frames::AddAll(out, frames::kPrepositions);
    frames::AddAll(out, frames::kThenWords);
    frames::AddAll(out, frames::kPronouns);
    frames::AddAll(out, frames::kGenericHeads);
    frames::AddAll(out, frames::kSceneNouns);
    frames::AddAll(out, frames::kFunctionWords);
    return out;
  }();
  return words;
}

namespace {

// whether t[i], a plural noun after a catalogue word ("the striped pyramids"), is the noun a
// description ends in rather than a verb after its subject; `noun` is its base form as a noun
bool EndsDescription(const Tokens& t, size_t i, const std::string& noun) {
  if (i == 0 || noun.empty() || !frames::IsCatalogue(t[i - 1])) return false;
  if (noun != t[i].text) return true;
  // "the red bicycle": a noun after an article and catalogue words, not a verb
  size_t k = i - 1;
  while (k > 0 && frames::IsCatalogue(t[k])) --k;
  return t[k].Is("the") || t[k].Is("a") || t[k].Is("an");
}

// "at the end", "in the end", "at last" say what "finally" says, as one word
void JoinThenPhrases(Tokens& t) {
  static const std::vector<std::vector<std::string>> kPhrases = {
      {"at", "the", "end"}, {"in", "the", "end"}, {"at", "last"}};
  for (size_t i = 0; i < t.size(); ++i) {
    for (const std::vector<std::string>& p : kPhrases) {
      if (!MatchesAt(t, i, p)) continue;
      std::string written = Join(t, i, i + p.size());
      t.erase(t.begin() + static_cast<long>(i) + 1, t.begin() + static_cast<long>(i + p.size()));
      t[i] = {Token::Kind::kWord, "finally", 0, written};
      break;
    }
  }
}

// "while doing it", "while you sweep them", "as you do so", "while you're at it": a clause that
// says the action again, or nothing, as the time it is done; it ends where its words do
size_t MannerClauseEnd(const Tokens& t, size_t i) {
  static const char* const kSubjects[] = {"you", "youre", "i",    "im",   "we",    "were",
                                          "are", "re",    "am",   "m",    "doing", "do",
                                          "it",  "so",    "this", "that", "them",  "at"};
  if (!(t[i].Is("while") || t[i].Is("as")) || i == 0 || t[i - 1].kind == Token::Kind::kPunct) {
    return i;
  }
  size_t k = i + 1;
  bool says = false;  // whether it says the action again, or "doing" or "at it"
  while (k < t.size() && t[k].kind == Token::Kind::kWord) {
    std::string verb = wordnet::BaseForm(t[k].text, wordnet::Pos::kVerb);
    bool action =
        !IsWordOf(t[k], kSubjects) && !verb.empty() && frames::Lexicons().heads.count(verb);
    if (!action && !IsWordOf(t[k], kSubjects)) break;
    says |= action || t[k].Is("doing") || t[k].Is("do") || t[k].Is("at");
    ++k;
  }
  bool ends = k == t.size() || t[k].kind == Token::Kind::kPunct;
  return says && ends && k > i + 1 ? k : i;
}

// "get the block into the zone by sweeping it": the action is said by the gerund after "by",
// and the verb before it says only that the object is moved; the gerund takes the verb's place
void TakeActionByGerund(Tokens& t) {
  static const char* const kObjects[] = {"it", "them", "this", "that"};
  for (size_t by = 0; by + 1 < t.size(); ++by) {
    if (!t[by].Is("by")) continue;
    std::string verb = wordnet::BaseForm(t[by + 1].text, wordnet::Pos::kVerb);
    auto head = frames::Lexicons().heads.find(verb);
    if (head == frames::Lexicons().heads.end() || head->second == frames::Frame::kPut ||
        head->second == frames::Frame::kLocate) {
      continue;
    }
    size_t from = by;
    while (from > 0 && !t[from - 1].EndsSentence()) --from;
    for (size_t v = from; v < by; ++v) {
      if (frames::VerbFrame(t[v]) != frames::Frame::kPut) continue;
      t[v] = {Token::Kind::kWord, verb, 0, t[v].Written()};
      size_t end = by + 2 < t.size() && IsWordOf(t[by + 2], kObjects) ? by + 3 : by + 2;
      t.erase(t.begin() + static_cast<long>(by), t.begin() + static_cast<long>(end));
      return;
    }
  }
}

// "Three steps: 1. {x} into {a}. 2. Then ...": the marks of a numbered list ("1.", "2)", "step 1:",
// "three steps:") at a sentence's start say nothing of what to do
void DropListMarks(Tokens& t) {
  static const char* const kItems[] = {"step", "steps", "thing", "things",
                                       "part", "parts", "task",  "tasks"};
  auto number = [&t](size_t i) {
    size_t used = 0;
    return i < t.size() && (t[i].kind == Token::Kind::kNumber || NumberInWords(t, i, &used));
  };
  auto mark = [&t](size_t i) {
    return i < t.size() && (t[i].IsPunct('.') || t[i].IsPunct(')') || t[i].IsPunct(':'));
  };
  for (size_t i = 0; i < t.size();) {
    bool start = i == 0 || t[i - 1].EndsSentence() || t[i - 1].IsPunct(':');
    size_t end = i;
    if (start && number(i) && mark(i + 1)) end = i + 2;                                // "1."
    if (start && IsWordOf(t[i], kItems) && number(i + 1) && mark(i + 2)) end = i + 3;  // "step 1:"
    if (start && number(i) && i + 1 < t.size() && IsWordOf(t[i + 1], kItems) && mark(i + 2)) {
      end = i + 3;  // "three steps:"
    }
    if (end == i) {
      ++i;
      continue;
    }
    t.erase(t.begin() + static_cast<long>(i), t.begin() + static_cast<long>(end));
  }
}

void DropMannerClauses(Tokens& t) {
  for (size_t i = 0; i < t.size(); ++i) {
    size_t end = MannerClauseEnd(t, i);
    if (end > i) t.erase(t.begin() + static_cast<long>(i), t.begin() + static_cast<long>(end));
  }
}

}  // namespace

// a past or a gerund written with the consonant doubled where the verb does not double it
// ("spinned", "spinning" are WordNet's; "spinned" is not): its base, or ""
std::string DoubledBase(const std::string& w) {
  for (const char* suffix : {"ed", "ing"}) {
    size_t n = std::string(suffix).size();
    if (w.size() < n + 3 || w.compare(w.size() - n, n, suffix) != 0) continue;
    std::string stem = w.substr(0, w.size() - n);
    if (stem[stem.size() - 1] == stem[stem.size() - 2]) stem.pop_back();
    if (frames::Known(stem)) return stem;
  }
  return "";
}

// "its northern neighbour" says the direction "north"; "visit {a}" says "go into {a}"
void SayPlainly(Tokens& t) {
  static const std::pair<const char*, const char*> kDirections[] = {
      {"northern", "north"}, {"southern", "south"}, {"eastern", "east"}, {"western", "west"}};
  for (size_t i = 0; i < t.size(); ++i) {
    for (const auto& [said, plain] : kDirections) {
      if (t[i].Is(said)) t[i] = {Token::Kind::kWord, plain, 0, t[i].Written()};
    }
    std::string verb = wordnet::BaseForm(t[i].text, wordnet::Pos::kVerb);
    if (t[i].kind == Token::Kind::kWord && verb == "visit") {
      std::string written = t[i].Written();
      t[i] = {Token::Kind::kWord, "go", 0, written};
      t.insert(t.begin() + static_cast<long>(i) + 1, {Token::Kind::kWord, "into", 0, ""});
    }
  }
}

void PlaceWords(Tokens& t) {
  JoinThenPhrases(t);
  SayPlainly(t);
  DropListMarks(t);
  DropMannerClauses(t);
  TakeActionByGerund(t);
  for (size_t i = 0; i < t.size(); ++i) {
    Token& x = t[i];
    if (x.kind != Token::Kind::kWord || frames::Known(x.text)) continue;
    std::string written = x.text;
    std::string verb = wordnet::BaseForm(x.text, wordnet::Pos::kVerb);
    if (verb.empty()) verb = DoubledBase(x.text);
    std::string noun = wordnet::BaseForm(x.text, wordnet::Pos::kNoun);
    if (!verb.empty() && verb != x.text && frames::Known(verb)) {
      x.text = verb;  // "placed", "rotated", "shaped"
    } else if (!noun.empty() && noun != x.text && CatalogueWords().count(noun)) {
      x.text = noun;  // "hearts", "bowls"
    } else if (!verb.empty() && frames::VerbPosition(t, i) && !EndsDescription(t, i, noun)) {
      frames::Placed placed = frames::FrameThroughWordNet(verb);
      if (placed.frame == frames::Frame::kNone) continue;
      x.text = frames::Lexicons().verbs.at(placed.frame);  // "stick", "pivot"
    } else {
      continue;
    }
    x.written = written;
  }
}

void RefuseUnknownThings(const Tokens& t, size_t from, size_t to, bool phrase) {
  for (size_t i = from; i < to && i < t.size(); ++i) {
    const Token& x = t[i];
    if (x.kind != Token::Kind::kWord || x.text.size() < 3 || frames::Known(x.text)) continue;
    if (wordnet::BaseForm(x.text, wordnet::Pos::kNoun).empty()) continue;
    if (!wordnet::BaseForm(x.text, wordnet::Pos::kAdjective).empty() ||
        !wordnet::BaseForm(x.text, wordnet::Pos::kAdverb).empty()) {
      continue;  // "small", "gently": a description's manner, not a thing
    }
    // out of an object phrase, a word that is also a verb may be the action ("sandwich")
    if (!phrase && !wordnet::BaseForm(x.text, wordnet::Pos::kVerb).empty()) continue;
    throw Refusal("planner: cannot read instruction: '" + x.Written() +
                  "' names no shape, texture or colour of the catalogue; which object "
                  "is the " +
                  x.Written() + "?");
  }
}

// the first part that asks for the instruction says it again as its frame's sentence
Rephrasing Rephrase(const Tokens& t, int clicks) {
  frames::Reader reader(t, clicks);
  // a description ends at the first word it does not know: a thing named there ("the striped
  // pyramids") is one its description names nothing of the catalogue for
  for (const frames::Clause& c : reader.clauses()) {
    for (const frames::Phrase* p : {&c.object, &c.target}) {
      if (p->kind == frames::Phrase::Kind::kWords) {
        RefuseUnknownThings(t, p->span.to, p->span.to + 1, /*phrase=*/true);
      }
    }
  }
  Rephrasing out;
  auto part = std::find_if(frames::Parts().begin(), frames::Parts().end(),
                           [&reader](const frames::Part* p) { return p->asks(reader); });
  if (part == frames::Parts().end()) {
    out.question = "what should the robot do: put, rotate, rearrange, sweep ...?";
  } else if (std::string sentence = (*part)->says(reader, out); !sentence.empty()) {
    out.tokens = Tokenize(sentence);
  }
  out.unplaced = frames::Unplaced(t);
  return out;
}

}  // namespace i2a::llm
