#include "i2a/llm/limits.h"

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "i2a/llm/angles.h"
#include "i2a/llm/families/frame_parts.h"
#include "i2a/llm/frames.h"
#include "i2a/llm/lexicon.h"
#include "i2a/llm/spelling.h"
#include "i2a/llm/wordnet.h"

namespace i2a::llm {
namespace {

using wordnet::Pos;

bool IsWord(const Token& x) { return x.kind == Token::Kind::kWord; }

std::string VerbOf(const Token& x) {
  return IsWord(x) ? wordnet::BaseForm(x.text, Pos::kVerb) : std::string();
}

bool IsCatalogue(const Token& x) { return IsWord(x) && CatalogueWords().count(x.text) > 0; }

// the word after t[i], past the words that may stand between a negation or a governing verb and
// the verb it bears on ("do not ever put", "hurry up and put"), or t.size()
template <size_t N>
size_t NextPast(const Tokens& t, size_t i, const char* const (&between)[N]) {
  size_t k = i + 1;
  while (k < t.size() && (IsWordOf(t[k], between) || t[k].IsPunct(','))) ++k;
  return k;
}

// tokens [from, to) as the instruction wrote them, quoted
std::string Quoted(const Tokens& t, size_t from, size_t to) {
  std::string out;
  for (size_t i = from; i < to && i < t.size(); ++i) {
    std::string word = t[i].IsPlaceholder() ? "{" + t[i].text + "}" : t[i].Written();
    out += (out.empty() || t[i].kind == Token::Kind::kPunct ? "" : " ") + word;
  }
  return "'" + out + "'";
}

[[noreturn]] void RefuseReading(const std::string& why, const Reading& reading) {
  Refuse(why + "; read as " + DescribeReading(reading));
}

// a doing no family does: "it cannot paint: no action it has ... does that"
[[noreturn]] void RefuseDoing(const std::string& verb, const Reading& reading) {
  RefuseReading(
      "it cannot " + verb + ": no action it has (put, rotate, rearrange, sweep ...) does that",
      reading);
}

// what kind of thing WordNet's most frequent noun sense of x names ("noun.food"), or ""
std::string NounKindOf(const Token& x) {
  std::string noun = wordnet::BaseForm(x.text, Pos::kNoun);
  return noun.empty() ? "" : wordnet::NounKind(noun);
}

// ---- what it is told not to do ----

const char* const kNegations[] = {"dont",     "never",  "not",    "doesnt",
                                  "shouldnt", "mustnt", "without"};
const char* const kAfterNegation[] = {"you", "please", "ever", "even", "just", "to", "be"};
// verbs whose negation asks for the action: "don't forget to put it back"
const char* const kNegatedAsks[] = {"forget", "fail", "hesitate", "neglect", "miss"};

// whether a sweep's negation is its limit ("without touching the line", "don't cross it"):
// every verb but the sweep's own and the other frames' actions
bool IsSweepLimit(const Token& verb) {
  return !IsWordOf(verb, lexicon::kSweepVerbs) && !IsWordOf(verb, lexicon::kPutVerbs) &&
         !IsWordOf(verb, lexicon::kRotateVerbs);
}

// whether the verb at t[k] is said of the other objects ("don't touch anything else", "without
// moving the others"): the programs move only the objects they name
bool AboutTheOthers(const Tokens& t, size_t k) {
  static const char* const kOthers[] = {"else", "other", "others", "rest"};
  for (size_t i = k + 1; i < t.size() && i <= k + 4 && t[i].kind != Token::Kind::kPunct; ++i) {
    if (IsWordOf(t[i], kOthers)) return true;
  }
  return false;
}

// whether a limit follows the sweep verb at t[k]: "without pushing them past the line"
bool LimitFollows(const Tokens& t, size_t k) {
  static const char* const kBeyond[] = {"past", "beyond", "over", "across", "through"};
  for (size_t i = k + 1; i < t.size() && i <= k + 3; ++i) {
    if (IsWordOf(t[i], kBeyond) || IsWordOf(t[i], lexicon::kSweepLimits)) return true;
  }
  return false;
}

// a negation of an action ("don't put", "never rotate", "without moving it"), of a description
// ("the object that is not red") or of nothing said ("Don't!")
void RefuseNegated(const Tokens& t, const Reading& reading) {
  for (size_t i = 0; i < t.size(); ++i) {
    if (!IsWordOf(t[i], kNegations)) continue;
    size_t k = NextPast(t, i, kAfterNegation);
    std::string said = Quoted(t, i, k + 1);
    if (k == t.size() || t[k].EndsSentence()) {
      RefuseReading("it is told not to (" + said + ") and does nothing it is told not to do",
                    reading);
    }
    bool verb = !VerbOf(t[k]).empty();
    // "make sure they don't cross the line": "cross" is also a shape; "I don't want ..." is no
    // line's limit
    static const char* const kWishes[] = {"want", "need", "like", "wish", "intend", "mean"};
    bool limit = !IsWordOf(t[k], kWishes) && (IsSweepLimit(t[k]) || LimitFollows(t, k));
    if (verb && reading.family == Family::kSweep && limit) continue;
    if (IsCatalogue(t[k])) {
      RefuseReading("it cannot find an object by what it is not (" + said + ")", reading);
    }
    if (!verb || IsWordOf(t[k], kNegatedAsks) || AboutTheOthers(t, k)) continue;
    RefuseReading(
        "it is told not to " + t[k].text + " (" + said + ") and does nothing it is told not to do",
        reading);
  }
}

// "leave it where it is", "leave it alone", "while keeping it perfectly still": the object is not
// to be moved, whatever else is said ("hold it steady" says how to move it, and is read past)
void RefuseLeftInPlace(const Tokens& t, const Reading& reading) {
  static const char* const kObjects[] = {"it",    "them",   "everything", "every",   "each", "all",
                                         "of",    "the",    "object",     "objects", "one",  "ones",
                                         "thing", "things", "these",      "those"};
  static const char* const kBetween[] = {"exactly",    "just",    "right",      "perfectly",
                                         "completely", "totally", "absolutely", "entirely",
                                         "very",       "quite"};
  static const char* const kUnmoved[] = {"alone",      "untouched", "still",    "motionless",
                                         "stationary", "unmoved",   "immobile", "put"};
  for (size_t i = 0; i + 2 < t.size(); ++i) {
    std::string verb = VerbOf(t[i]);
    bool keeps = verb == "leave" || verb == "keep" || verb == "hold";
    // "leave everything else where it is" says it of the other objects
    if (!keeps || AboutTheOthers(t, i)) continue;
    size_t object = i + 1;  // "it", "them all", "every object", "all of the objects", {x}
    while (object < t.size() && object < i + 5 &&
           (IsWordOf(t[object], kObjects) || t[object].IsPlaceholder() || IsCatalogue(t[object]))) {
      ++object;
    }
    if (object == i + 1) continue;
    size_t k = NextPast(t, object - 1, kBetween);
    bool stays =
        k < t.size() &&
        (IsWordOf(t[k], kUnmoved) ||
         (t[k].Is("where") && k + 2 < t.size() && (t[k + 2].Is("is") || t[k + 2].Is("are"))) ||
         MatchesAt(t, k, {"as", "it", "is"}) || MatchesAt(t, k, {"on", "the", "table"}));
    if (stays) {
      RefuseReading("it is told to leave the object as it is (" + Quoted(t, i, k + 1) +
                        ") and does nothing it is told not to do",
                    reading);
    }
  }
}

// ---- actions no family does ----

// the kinds of doing (WordNet's lexicographer files) that act on the world
bool ActsOnTheWorld(const std::string& kind) {
  static const char* const kActing[] = {"verb.body",        "verb.change",     "verb.consumption",
                                        "verb.contact",     "verb.creation",   "verb.motion",
                                        "verb.competition", "verb.possession", "verb.weather"};
  return OneOf(kind, kActing);
}

const char* const kGoverned[] = {"up", "on", "ahead", "and", "to", "by", "over"};
// verbs that say how a put lets go of its object: "put it in the bowl and leave it there"
const char* const kLettingGo[] = {"leave", "release", "let"};

// what a request may end with and asks nothing more: "and thanks", "and hurry"
const char* const kPolite[] = {"thank", "thanks", "hurry", "enjoy", "relax", "smile"};

// a verb that governs a verb the reader knows: "hurry up and put", "go put", "start by putting"
bool Governs(const Tokens& t, size_t i) {
  size_t k = NextPast(t, i, kGoverned);
  return k < t.size() && KnownWords().count(t[k].text) > 0 && !VerbOf(t[k]).empty();
}

// an action verb the reader reads: put, rotate, sweep, rearrange and theirs
bool IsAction(const Token& x) {
  using frames::Frame;
  return IsWordOf(x, lexicon::kPutVerbs) || IsWordOf(x, lexicon::kRotateVerbs) ||
         IsWordOf(x, lexicon::kSweepVerbs) || IsWordOf(x, lexicon::kRearrangeVerbs) ||
         frames::Says(x, Frame::kPut) || frames::Says(x, Frame::kRotate) ||
         frames::Says(x, Frame::kSweep);  // the frames' own verbs too: "lift", "grab", "pivot"
}

// t[i] as an action verb where a verb stands: "stack them", not "the stack" or "this stack"
bool IsActionVerb(const Tokens& t, size_t i) {
  static const char* const kDeterminers[] = {"this", "that", "these", "those"};
  return IsAction(t[i]) && frames::VerbPosition(t, i) &&
         !(i > 0 && IsWordOf(t[i - 1], kDeterminers));
}

// where the first action verb stands, or t.size()
size_t FirstAction(const Tokens& t) {
  size_t i = 0;
  while (i < t.size() && !IsActionVerb(t, i)) ++i;
  return i;
}

// whether t[i] has an object: "eat it", "melt the heart", "paint {dragged_obj}" ("reach for
// it" and "come back" have none)
bool HasObject(const Tokens& t, size_t i) {
  static const char* const kObjects[] = {"it", "them",       "this", "that", "the",  "a",
                                         "an", "everything", "all",  "each", "every"};
  if (i + 1 >= t.size()) return false;
  const Token& next = t[i + 1];
  return next.IsPlaceholder() || IsWordOf(next, kObjects) || IsCatalogue(next);
}

// an instruction whose only action is a verb no family does that acts on an object ("melt all
// the objects with the same shape as ..."): the reading took its other words for a family's
void RefuseUnknownFirstVerb(const Tokens& t, const Reading& reading) {
  static const char* const kOpeners[] = {"please", "can", "could", "would", "you", "kindly", "now"};
  size_t i = 0;
  while (i < t.size() && IsWordOf(t[i], kOpeners)) ++i;
  // verbs that say an action by its noun: "apply a 30 degree rotation to it", "perform a turn"
  static const char* const kLight[] = {"apply",   "perform", "do",     "make",    "give",
                                       "execute", "carry",   "effect", "conduct", "attempt"};
  if (i >= t.size() || !IsWord(t[i]) || KnownWords().count(t[i].text) || IsWordOf(t[i], kLight)) {
    return;
  }
  std::string verb = VerbOf(t[i]);
  // a change to the object, not a light verb a frame takes ("give it a turn", "build the stack")
  static const char* const kChanging[] = {"verb.change", "verb.consumption", "verb.body",
                                          "verb.weather", "verb.competition"};
  if (verb != t[i].text || !OneOf(wordnet::VerbKind(verb), kChanging) || !HasObject(t, i)) return;
  RefuseDoing(t[i].Written(), reading);
}

// a verb of the imperative in a verb's place that none of the frames placed, acting on an
// object, beside an action it reads ("put it in the bowl, then eat it", "melt it and put it in
// the bowl"). Without an action it reads, the verb is the action the reading took ("build the
// stack like this"); a verb not in its base form describes ("{before} becomes {after}")
void RefuseUnknownActions(const Tokens& t, const Reading& reading) {
  if (FirstAction(t) == t.size()) {
    RefuseUnknownFirstVerb(t, reading);
    return;
  }
  for (size_t i = 0; i < t.size(); ++i) {
    const Token& x = t[i];
    if (!IsWord(x) || KnownWords().count(x.text) || !frames::VerbPosition(t, i)) continue;
    std::string verb = VerbOf(x);
    if (verb != x.text || !wordnet::BaseForm(x.text, Pos::kAdverb).empty()) continue;
    // after "then" it is a step of its own whatever its kind: "and then weigh them for me";
    // after the action, joined by "and" or "then", it is one with or without an object ("and
    // count to ten", "then wave at me", "and tell me what colour it is")
    bool step = i > 0 && IsWordOf(t[i - 1], lexicon::kThenWords);
    bool later = i > FirstAction(t) && i > 0 &&
                 (step || t[i - 1].Is("and") || t[i - 1].Is("also")) && !IsWordOf(x, kPolite);
    if (!(step || later || ActsOnTheWorld(wordnet::VerbKind(verb))) || IsWordOf(x, kLettingGo)) {
      continue;
    }
    if ((!HasObject(t, i) && !later) || Governs(t, i)) continue;
    RefuseDoing(x.Written(), reading);
  }
}

// ---- what it is asked to do at the same time, or only on a condition ----

// how long a moment is, which says when, not what: "in a minute", "when you have a second"
const char* const kDurations[] = {"moment", "minute", "second", "sec", "jiffy", "while"};

// whose a thing is: "over your head", "with your left hand"
const char* const kOwners[] = {"your", "my", "his", "her", "our", "their"};

// the kinds of thing (WordNet's lexicographer files) that are no object on the table and that
// it cannot make or fetch: "a coffee" (food), "the umbrella" (artifact), "my mom" (person),
// "a joke" (communication)
bool IsThing(const std::string& kind) {
  static const char* const kThings[] = {"noun.artifact",  "noun.food",         "noun.animal",
                                        "noun.person",    "noun.plant",        "noun.object",
                                        "noun.substance", "noun.communication"};
  return OneOf(kind, kThings);
}

// the doing a "while" clause asks for beside the action ("while you dance", "while singing a
// song"): a verb no family reads that acts on the world. The clause that says how the action
// is done ("while doing it", "while you sweep them") is read past
void RefuseSimultaneous(const Tokens& t, const Reading& reading) {
  static const char* const kSubjects[] = {"you", "youre", "i", "im", "we", "are", "re", "am", "m"};
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    if (!t[i].Is("while")) continue;
    size_t k = NextPast(t, i, kSubjects);
    if (k == t.size() || KnownWords().count(t[k].text)) continue;
    std::string verb = VerbOf(t[k]);
    if (verb.empty() || !ActsOnTheWorld(wordnet::VerbKind(verb))) continue;
    RefuseReading("it does one thing at a time, and " + Quoted(t, i, k + 1) +
                      " asks for another at the same time",
                  reading);
  }
}

// whether [from, to) says something of the objects: a catalogue word, an image, an object
// pointed at, or whether one is there
bool SaysOfObjects(const Tokens& t, size_t from, size_t to) {
  static const char* const kStates[] = {"empty",   "full",      "visible", "there", "present",
                                        "missing", "available", "exists",  "free",  "occupied",
                                        "this",    "these",     "those",   "weighs"};
  for (size_t i = from; i < to; ++i) {
    if (t[i].IsPlaceholder() || IsCatalogue(t[i]) || IsWordOf(t[i], kStates)) return true;
  }
  return false;
}

// whether [from, to) says something of the world away from the table: a thing no object is
// ("when the doorbell rings", "while I'm out of the room"), a time of day ("after midnight"),
// or the weather ("if it's raining")
bool SaysOfTheWorld(const Tokens& t, size_t from, size_t to) {
  for (size_t i = from; i < to; ++i) {
    if (!IsWord(t[i]) || KnownWords().count(t[i].text) || IsCatalogue(t[i])) continue;
    std::string kind = NounKindOf(t[i]);
    if (IsThing(kind) || (kind == "noun.time" && !IsWordOf(t[i], kDurations))) return true;
    std::string verb = VerbOf(t[i]);
    if (!verb.empty() && wordnet::VerbKind(verb) == "verb.weather") return true;
  }
  return false;
}

// "once you have painted it blue", "after you melt it": a doing no family does, in a clause that
// says when, asked before the action
void RefuseStepInClause(const Tokens& t, size_t from, size_t end, const Reading& reading) {
  for (size_t k = from; k < end; ++k) {
    std::string verb = VerbOf(t[k]);
    if (verb.empty() || KnownWords().count(t[k].text) || IsCatalogue(t[k]) ||
        !ActsOnTheWorld(wordnet::VerbKind(verb)) || !HasObject(t, k)) {
      continue;
    }
    RefuseDoing(verb, reading);
  }
}

// a condition on the table or the world ("unless it is red", "if the bowl is empty", "when the
// doorbell rings", "but only once the sun has set"): the programs check no condition, so a
// reading that left it out would act either way. A condition on the asking ("if you can", "when
// you get a chance", "once you're done") is read past
void RefuseConditions(const Tokens& t, const Reading& reading) {
  // "before" and "after" more often say why or in what order ("before my guests arrive")
  static const char* const kWhen[] = {"if",   "unless", "when", "whenever",
                                      "once", "until",  "till", "while"};
  for (size_t i = 0; i < t.size(); ++i) {
    bool order = t[i].Is("after") || t[i].Is("before");
    if (!IsWordOf(t[i], kWhen) && !order) continue;
    size_t end = i + 1;
    while (end < t.size() && t[end].kind != Token::Kind::kPunct && !t[end].Is("then")) ++end;
    RefuseStepInClause(t, i + 1, end, reading);
    if (order) continue;
    // "I'd love it if {x} were placed in {y}" wishes for the action, and is no condition
    bool wishes = std::any_of(t.begin() + i, t.begin() + end, IsAction);
    bool on_objects = (t[i].Is("if") || t[i].Is("unless")) && SaysOfObjects(t, i + 1, end);
    if (!t[i].Is("unless") && (wishes || !on_objects) && !SaysOfTheWorld(t, i + 1, end)) continue;
    RefuseReading("it checks no condition before it acts, and " + Quoted(t, i, end) +
                      " makes what it does depend on one",
                  reading);
  }
}

// ---- things the catalogue has not got ----

// whether t[i] may stand in a noun phrase before its head: a catalogue word, or a word WordNet
// knows as a noun or adjective that the reader does not ("the kitchen pan", "a hot coffee")
bool InNounPhrase(const Token& x) {
  static const char* const kEnds[] = {"about", "of", "for", "with", "from", "by", "at", "like"};
  if (!IsWord(x) || IsWordOf(x, kEnds)) return false;
  if (IsCatalogue(x)) return true;
  return !KnownWords().count(x.text) && (!wordnet::BaseForm(x.text, Pos::kNoun).empty() ||
                                         !wordnet::BaseForm(x.text, Pos::kAdjective).empty());
}

// a thing that is not in the catalogue, named as what a verb acts on ("then make me a coffee",
// "bring me the umbrella", "call my mom", "tell me a joke"): the head of the noun phrase after
// the verb (past whom it is for) and its determiner
void RefuseAbsentThings(const Tokens& t, const Reading& reading) {
  static const char* const kAt[] = {"over", "above", "on", "onto", "in", "into", "under", "to"};
  // "take a picture of it", "make it bigger": what a camera or a change of the object would do
  static const char* const kShots[] = {"picture", "photo",  "photograph", "snapshot",
                                       "video",   "selfie", "screenshot", "pic"};
  static const char* const kMade[] = {"it", "them", "this", "that", "everything"};
  static const char* const kManners[] = {"sure", "certain", "quick", "fast"};
  for (size_t i = 0; i + 2 < t.size(); ++i) {
    std::string verb = VerbOf(t[i]);
    bool shot = (verb == "take" || verb == "snap" || verb == "shoot" || verb == "make") &&
                (t[i + 1].Is("a") || t[i + 1].Is("an")) && IsWordOf(t[i + 2], kShots);
    // "make it bigger", "make it red", "make it disappear"
    bool changed =
        verb == "make" && IsWordOf(t[i + 1], kMade) && !IsWordOf(t[i + 2], kManners) &&
        (!wordnet::BaseForm(t[i + 2].text, Pos::kAdjective).empty() || IsCatalogue(t[i + 2]) ||
         (!KnownWords().count(t[i + 2].text) && VerbOf(t[i + 2]) == t[i + 2].text));
    if (shot || changed) {
      RefuseReading("it can move objects, not " + Quoted(t, i, i + 3), reading);
    }
  }
  // a place on someone ("lift it over your head", "put it in my hand")
  for (size_t i = 0; i + 2 < t.size(); ++i) {
    if (!IsWordOf(t[i], kAt) || !IsWordOf(t[i + 1], kOwners)) continue;
    const Token& x = t[i + 2];
    if (!IsWord(x) || IsCatalogue(x) || KnownWords().count(x.text)) continue;
    std::string kind = NounKindOf(x);
    if (!IsThing(kind) && kind != "noun.body") continue;
    RefuseReading(Quoted(t, i, i + 3) +
                      " is no place on the table, and it puts objects only "
                      "there",
                  reading);
  }
  static const char* const kReceivers[] = {"me", "us", "him", "her", "it", "them"};
  static const char* const kDeterminers[] = {"a",   "an",  "the",   "my",   "your",   "his",
                                             "her", "our", "their", "some", "another"};
  for (size_t i = 0; i + 2 < t.size(); ++i) {
    if (VerbOf(t[i]).empty() || !frames::VerbPosition(t, i)) continue;
    size_t k = i + 1;
    if (IsWordOf(t[k], kReceivers)) ++k;
    if (k + 1 >= t.size() || !IsWordOf(t[k], kDeterminers)) continue;
    size_t head = k + 1;
    while (head + 1 < t.size() && InNounPhrase(t[head]) && InNounPhrase(t[head + 1])) ++head;
    const Token& x = t[head];
    if (!IsWord(x) || IsCatalogue(x) || KnownWords().count(x.text)) continue;
    if (!IsThing(NounKindOf(x))) continue;
    RefuseReading("'" + x.Written() + "' is no object it sees or has, and it acts only on " +
                      "the objects on the table",
                  reading);
  }
}

// ---- actions after the one it reads ----

// the families whose reading is one action: a put, a rotation
bool OneAction(Family f) {
  return f == Family::kPut || f == Family::kPutFromScene || f == Family::kNovelAdj ||
         f == Family::kRotate;
}

const char* const kPlaces[] = {"into", "in", "inside", "onto", "on", "to", "within", "atop"};

// where a single move is said: after the rotation's verb, or after the first place a put names
// ("put the {dragged_obj} into ..."), or npos
size_t MoveSaid(const Tokens& t, const Reading& reading) {
  size_t verb = FirstAction(t);
  if (verb == t.size()) return std::string::npos;
  if (reading.family == Family::kRotate) {
    for (size_t i = verb; i < t.size(); ++i) {
      if (IsWordOf(t[i], lexicon::kRotateVerbs)) return i;
    }
    return std::string::npos;
  }
  for (size_t i = verb + 1; i < t.size(); ++i) {
    size_t k = i + 1 < t.size() && t[i + 1].Is("the") ? i + 2 : i + 1;
    // "the red object in {scene}" says where the object is seen, not where it goes
    if (IsWordOf(t[i], kPlaces) && !(k < t.size() && frames::IsScene(t[k]))) return i;
  }
  return std::string::npos;
}

// a rotation's object is put down where it was: "rotate it, then set it back down" says no
// other place
bool NamesPlace(const Tokens& t, size_t verb) {
  for (size_t i = verb + 1; i < t.size() && !t[i].EndsSentence(); ++i) {
    if (IsWordOf(t[i], kPlaces) || t[i].Is("away")) return true;
  }
  return false;
}

// whether t[i] stands in a clause that says when or whether, not what: "when you get a chance"
bool InSubordinateClause(const Tokens& t, size_t i) {
  static const char* const kSubordinators[] = {"when",    "whenever", "if", "while",
                                               "because", "since",    "as"};
  static const char* const kSubjects[] = {"you", "i", "we", "it", "they", "soon"};
  for (size_t k = i; k-- > 0;) {
    if (t[k].kind == Token::Kind::kPunct) return false;
    // "as" opens a clause ("as you go"), not a comparison ("the same texture as {x}")
    bool as = t[k].Is("as") && !(k + 1 < t.size() && IsWordOf(t[k + 1], kSubjects));
    if (IsWordOf(t[k], kSubordinators) && !as) return true;
  }
  return false;
}

// an action said after the one a one-action reading carries out ("put it into the bowl and
// smash it", "rotate it, then throw it away"): the reading would leave it undone
void RefuseLaterActions(const Tokens& t, const Reading& reading) {
  size_t said = MoveSaid(t, reading);
  // "put {y} into {x}, then put {x} into {y}": a later move of another object
  auto dragged = reading.objects.find("dragged_obj");
  for (size_t i = said == std::string::npos ? t.size() : said + 1; i + 1 < t.size(); ++i) {
    bool other = t[i + 1].IsPlaceholder() && dragged != reading.objects.end() &&
                 dragged->second.kind == ObjectRef::Kind::kPlaceholder &&
                 dragged->second.text != t[i + 1].text;
    if (reading.family == Family::kPutInOrder && IsActionVerb(t, i) && other) {
      RefuseReading("it moves one object here, and " + Quoted(t, i, i + 2) + " moves another",
                    reading);
    }
  }
  bool into_one = reading.family == Family::kSameTexture || reading.family == Family::kSameProfile;
  if (!OneAction(reading.family) && !into_one) return;
  for (size_t i = said == std::string::npos ? t.size() : said + 1; i < t.size(); ++i) {
    // "put {x} into {y} and {y} into {x}": a second move, its verb left out (not the object
    // said again: "put one into the other: {x} into {y}")
    auto dragged = reading.objects.find("dragged_obj");
    bool again = dragged != reading.objects.end() && dragged->second.text == t[i].text;
    size_t before = i > 1 && t[i - 1].Is("the") ? i - 2 : i - 1;  // "and, ..., the {y} into"
    bool joined =
        t[before].Is("and") || t[before].IsPunct(',') || IsWordOf(t[before], lexicon::kThenWords);
    if (t[i].IsPlaceholder() && joined && i + 1 < t.size() && IsWordOf(t[i + 1], kPlaces) &&
        !again && reading.family != Family::kRotate) {
      RefuseReading(
          "it does one action here, and " + Quoted(t, i, i + 2) + " asks for another after it",
          reading);
    }
    if (!IsActionVerb(t, i) || InSubordinateClause(t, i) || OneOf(t[i].Written(), kLettingGo)) {
      continue;
    }
    if (reading.family == Family::kRotate && !IsWordOf(t[i], lexicon::kRotateVerbs) &&
        !NamesPlace(t, i)) {
      continue;
    }
    RefuseReading("it does one action here, and '" + t[i].Written() + "' asks for another after it",
                  reading);
  }
}

// whether a verb takes hold of an object, as the first verb of a pair does ("grab it and drop it
// into the bowl"): one the put frame lists, or one whose senses (or their nearest hypernyms) are
// a taking hold ("snatch" -> seize, "hoist" -> raise)
bool TakesHold(const Token& verb) {
  if (verb.written.empty()) return true;
  static const char* const kHolds[] = {"take", "take hold of", "get",    "get hold of", "seize",
                                       "grab", "grasp",        "lift",   "raise",       "pick up",
                                       "hold", "catch",        "take up"};
  std::string base = wordnet::BaseForm(verb.written, Pos::kVerb);
  for (const wordnet::Sense& sense : wordnet::VerbSenses(base, 4, 1)) {
    for (const std::vector<std::string>& level : sense.levels) {
      for (const std::string& w : level) {
        if (OneOf(w, kHolds)) return true;
      }
    }
  }
  return false;
}

// a verb pair whose first verb does something to the object before the put ("wash it and put it
// in the bowl", "cut it and put it in the bowl"): a verb WordNet placed as a move by a far sense
void RefuseFirstOfPairs(const Tokens& t, const Reading& reading) {
  if (!OneAction(reading.family) || reading.family == Family::kRotate) return;
  size_t said = MoveSaid(t, reading);
  std::vector<size_t> verbs;
  for (size_t i = 0; i < std::min(said, t.size()); ++i) {
    if (IsActionVerb(t, i)) verbs.push_back(i);
  }
  for (size_t k = 0; k + 1 < verbs.size(); ++k) {
    const Token& first = t[verbs[k]];
    // "hurry up and put ...": a verb without an object is no pair's first
    if (!HasObject(t, verbs[k]) || TakesHold(first)) continue;
    RefuseReading("it cannot " + first.Written() +
                      " an object: of a pair of actions on it, the "
                      "first takes hold of it ('grab it and drop it in ...')",
                  reading);
  }
}

// ---- places it cannot put at ----

// a place beside an object, not in or on it: "next to", "behind", "to the left of"
const char* const kBeside[] = {"beside",  "near",   "nearby",  "behind",     "under",
                               "beneath", "below",  "above",   "underneath", "between",
                               "outside", "across", "against", "along"};

// the families that put an object into or onto another, whose target a relation would change
bool PutsInto(Family f) {
  return f == Family::kPut || f == Family::kPutFromScene || f == Family::kPutInOrder ||
         f == Family::kNovelAdj || f == Family::kSameTexture || f == Family::kSameProfile;
}

void RefuseRelations(const Tokens& t, const Reading& reading) {
  if (!PutsInto(reading.family)) return;
  // "put it into the bowl and out of the bowl": out of a place after it is put into one
  size_t said = MoveSaid(t, reading);
  for (size_t i = said == std::string::npos ? t.size() : said + 1; i + 1 < t.size(); ++i) {
    if (t[i].Is("out") && t[i + 1].Is("of")) {
      RefuseReading("it puts an object into or onto another, not out of it", reading);
    }
  }
  for (size_t i = 0; i < t.size(); ++i) {
    bool beside = IsWordOf(t[i], kBeside);
    bool next_to = t[i].Is("next") && i + 1 < t.size() && t[i + 1].Is("to");
    bool side_of = (t[i].Is("left") || t[i].Is("right") || t[i].Is("front")) && i + 1 < t.size() &&
                   t[i + 1].Is("of");
    if (!beside && !next_to && !side_of) continue;
    RefuseReading("it puts an object into or onto another, not " + t[i].Written() +
                      (next_to || side_of ? " " + t[i + 1].Written() : "") + " it",
                  reading);
  }
}

// "at the same time", "simultaneously", "at once": several actions, or several places, at once
void RefuseAtOnce(const Tokens& t, const Reading& reading) {
  for (size_t i = 0; i < t.size(); ++i) {
    size_t very = MatchesAt(t, i, {"at", "the", "very", "same"}) ? 1 : 0;
    bool same = (very || MatchesAt(t, i, {"at", "the", "same"})) && i + very + 3 < t.size() &&
                (t[i + very + 3].Is("time") || t[i + very + 3].Is("moment") ||
                 t[i + very + 3].Is("instant"));
    size_t said = t[i].Is("simultaneously")         ? 1
                  : same                            ? 4 + very
                  : MatchesAt(t, i, {"at", "once"}) ? 2
                                                    : 0;
    if (said == 0) continue;
    RefuseReading(std::string(PutsInto(reading.family) ? "it puts an object into one place"
                                                       : "it does one thing") +
                      " at a time, not " + Quoted(t, i, i + said),
                  reading);
  }
}

// the word a place names after its preposition, past articles and a part of it ("into the
// middle of the bowl"): t[i] is the preposition
size_t PlaceHead(const Tokens& t, size_t i) {
  static const char* const kArticles[] = {"the", "a", "an", "its", "their"};
  size_t k = i + 1;
  while (k < t.size() && IsWordOf(t[k], kArticles)) ++k;
  if (k + 1 < t.size() && IsWord(t[k]) && t[k + 1].Is("of")) {
    k += 2;
    while (k < t.size() && IsWordOf(t[k], kArticles)) ++k;
  }
  return k;
}

// a place that is no object it knows ("into the refrigerator"), or several places at once
// ("into two bowls", "at the same time"), for the families that put into one place at a time
void RefusePlaces(const Tokens& t, const Reading& reading) {
  for (size_t i = 0; i < t.size(); ++i) {
    // "to" also says what for ("to match {scene}"), but not before an article ("to the kitchen")
    bool to_place = t[i].Is("to") && i + 1 < t.size() && (t[i + 1].Is("the") || t[i + 1].Is("a"));
    if (!IsWordOf(t[i], kPlaces) || (t[i].Is("to") && !to_place)) continue;
    // "in a moment", "in a minute": when, not where
    size_t k = PlaceHead(t, i);
    if (k == t.size() || IsWordOf(t[k], kDurations)) continue;
    size_t used = 0;
    std::optional<double> n =
        t[k].kind == Token::Kind::kNumber ? std::optional(t[k].number) : NumberInWords(t, k, &used);
    if (n && *n > 1 && PutsInto(reading.family)) {
      RefuseReading("it puts an object into one place at a time, not " + Quoted(t, i, k + 2),
                    reading);
    }
    RefuseUnknownThings(t, k, k + 1, /*phrase=*/true);
  }
}

// ---- how it cannot place an object ----

// what its pick and place cannot do to an object: turn it over ("upside down", "on its side"),
// leave it part way ("halfway into the bowl"), or keep to a time ("in exactly 5 seconds")
void RefuseManners(const Tokens& t, const Reading& reading) {
  // "90 degrees clockwise and counterclockwise": both senses of a turn at once
  bool clockwise = false, anticlockwise = false;
  for (size_t i = 0; i < t.size(); ++i) {
    bool anti = t[i].Is("anticlockwise") || t[i].Is("counterclockwise") ||
                (i > 0 && t[i].Is("clockwise") && (t[i - 1].Is("counter") || t[i - 1].Is("anti")));
    anticlockwise |= anti;
    clockwise |= t[i].Is("clockwise") && !anti;
  }
  if (clockwise && anticlockwise) {
    RefuseReading("it turns an object one way, not both clockwise and anticlockwise", reading);
  }
  static const std::vector<std::vector<std::string>> kOver = {
      {"upside", "down"}, {"on", "its", "side"}, {"on", "its", "edge"}, {"on", "its", "end"},
      {"on", "end"},      {"face", "down"},      {"standing", "up"},    {"inside", "out"}};
  static const char* const kPartWay[] = {"halfway", "partly", "partially", "part", "half"};
  static const char* const kUnits[] = {"second", "seconds", "secs",  "minute", "minutes",
                                       "mins",   "hour",    "hours", "ms",     "milliseconds",
                                       "pm",     "am",      "oclock"};
  static const char* const kWhen[] = {"tomorrow", "tonight", "yesterday", "noon", "midnight"};
  for (size_t i = 0; i < t.size(); ++i) {
    for (const std::vector<std::string>& p : kOver) {
      if (!MatchesAt(t, i, p)) continue;
      RefuseReading(
          "it sets objects down as they lie, and cannot turn one " + Quoted(t, i, i + p.size()),
          reading);
    }
    if (IsWordOf(t[i], kPartWay) && i + 1 < t.size() && IsWordOf(t[i + 1], kPlaces)) {
      RefuseReading("it puts an object all the way in, not " + Quoted(t, i, i + 2), reading);
    }
    if (IsWordOf(t[i], kWhen) || MatchesAt(t, i, {"next", "week"}) ||
        MatchesAt(t, i, {"later", "today"})) {
      RefuseReading("it acts when it is asked, not at a time (" + Quoted(t, i, i + 1) + ")",
                    reading);
    }
    // "with your left hand", "using only your mind": a body or a mind it has not got (its tools
    // are artifacts: "with your gripper")
    if ((t[i].Is("with") || t[i].Is("using")) && i + 2 < t.size()) {
      size_t k = t[i + 1].Is("only") || t[i + 1].Is("just") ? i + 2 : i + 1;
      // the phrase's last word ("your left hand"), its robot's own parts aside
      size_t head = k + 1;
      while (head + 1 < t.size() && head < k + 3 && IsWord(t[head + 1]) &&
             !IsWordOf(t[head + 1], kPlaces) && !t[head + 1].Is("and")) {
        ++head;
      }
      static const char* const kOwnParts[] = {"arm", "arms", "gripper", "grippers", "camera"};
      if (head < t.size() && IsWordOf(t[k], kOwners) && IsWord(t[head]) &&
          !IsWordOf(t[head], kOwnParts)) {
        std::string kind = NounKindOf(t[head]);
        if (kind == "noun.body" || kind == "noun.cognition") {
          RefuseReading("it moves objects with its gripper, not " + Quoted(t, i, head + 1),
                        reading);
        }
      }
    }
    size_t used = 0;
    bool number = t[i].kind == Token::Kind::kNumber || NumberInWords(t, i, &used);
    size_t unit = i + std::max<size_t>(used, 1);
    if (number && unit < t.size() && IsWordOf(t[unit], kUnits)) {
      RefuseReading("it cannot keep to a time (" + Quoted(t, i, unit + 1) + ")", reading);
    }
  }
}

// ---- what it would have to choose, leave out, or only answer ----

// the families whose reading keeps an order of images or places
bool KeepsAnOrder(Family f) {
  return f == Family::kFollowOrder || f == Family::kFollowMotion || f == Family::kPutInOrder ||
         f == Family::kRearrange || f == Family::kRearrangeRestore;
}

// "but in reverse", "backwards", "the other way round": the order shown, undone
void RefuseReversed(const Tokens& t, const Reading& reading) {
  if (!KeepsAnOrder(reading.family)) return;
  for (size_t i = 0; i < t.size(); ++i) {
    bool reverse = t[i].Is("reverse") || t[i].Is("reversed") || t[i].Is("backwards") ||
                   t[i].Is("backward") || MatchesAt(t, i, {"opposite", "order"}) ||
                   MatchesAt(t, i, {"other", "way", "round"}) ||
                   MatchesAt(t, i, {"other", "way", "around"});
    if (reverse) {
      RefuseReading("it keeps the order it is shown, not " + Quoted(t, i, i + 1), reading);
    }
  }
}

// "except the red ones", "apart from {x}": an exception its programs cannot leave out
void RefuseExceptions(const Tokens& t, const Reading& reading) {
  for (size_t i = 0; i < t.size(); ++i) {
    bool except = t[i].Is("except") || t[i].Is("excluding") || MatchesAt(t, i, {"apart", "from"}) ||
                  MatchesAt(t, i, {"other", "than"}) || MatchesAt(t, i, {"save", "for"});
    if (except) {
      RefuseReading("it cannot leave out what " + Quoted(t, i, i + 1) + " excepts", reading);
    }
  }
}

// "either put it in the bowl or rotate it", "into the bowl or the pan": a choice it would make
// for the user
void RefuseAlternatives(const Tokens& t, const Reading& reading) {
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    bool either = t[i].Is("either");
    bool choice = t[i].Is("or") && (IsActionVerb(t, i + 1) || t[i + 1].IsPlaceholder() ||
                                    (t[i + 1].Is("the") && i + 2 < t.size() &&
                                     (IsCatalogue(t[i + 2]) || t[i + 2].IsPlaceholder())));
    if (either || choice) {
      RefuseReading(
          "it does what it is told, and " + Quoted(t, i, i + 2) + " leaves it a choice to make",
          reading);
    }
  }
}

// a question that asks nothing to be done ("Is {x} in {y}?", "Does it fit?", "Do you think ...
// fits ...?"), or a request to tell ("tell me when ...", "check that ..."), with no action verb
// in the instruction: it would answer, and it only acts
void RefuseQuestions(const Tokens& t, const Reading& reading) {
  if (std::any_of(t.begin(), t.end(), IsAction)) return;
  static const char* const kAsking[] = {
      "is",     "are",     "does",    "did",      "was",    "were",  "what",
      "whats",  "where",   "how",     "why",      "who",    "tell",  "check",
      "verify", "confirm", "explain", "describe", "report", "count", "say"};
  bool thinks = MatchesAt(t, 0, {"do", "you", "think"}) || MatchesAt(t, 0, {"do", "you", "know"});
  if (!t.empty() && (IsWordOf(t[0], kAsking) || thinks)) {
    RefuseReading("it is asked " + Quoted(t, 0, thinks ? 3 : 1) +
                      ", which no action answers, and it only acts",
                  reading);
  }
}

// whether x is a word neither the reader nor WordNet knows ("glorp"): after spelling is
// corrected and definitions are applied, a word that names nothing
bool NamesNothing(const Token& x) {
  // the words that join clauses, which WordNet does not hold either
  static const char* const kJoining[] = {"when",  "whenever", "while",    "whilst",  "where",
                                         "which", "whose",    "whom",     "whether", "unless",
                                         "until", "though",   "although", "whereas", "yet"};
  // a misspelling spelling correction could not settle ("pth" for "path") is read past
  if (!IsWord(x) || KnownWords().count(x.text) || IsCatalogue(x) || x.text.size() < 3 ||
      IsWordOf(x, kJoining) || NearKnownWord(x.text)) {
    return false;
  }
  for (Pos pos : {Pos::kNoun, Pos::kVerb, Pos::kAdjective, Pos::kAdverb}) {
    if (!wordnet::BaseForm(x.text, pos).empty()) return false;
  }
  return true;
}

// "put a glorp into the bowl": a made-up word where an object is named that nothing defined;
// a reading that read past it would move some other object
void RefuseUndefinedNames(const Tokens& t, const Reading& reading) {
  static const char* const kDeterminers[] = {"a",     "an",   "the",   "this", "that", "these",
                                             "those", "some", "every", "each", "any",  "my"};
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    if (!IsWordOf(t[i], kDeterminers)) continue;
    size_t k = i + 1;
    while (k + 1 < t.size() && IsCatalogue(t[k])) ++k;  // "the red glorp"
    // a name ends its phrase: "a glorp into", "the glorp."
    // ... or stands before an image it would describe: "the glorpier {x}"
    bool ends = k + 1 == t.size() || t[k + 1].kind == Token::Kind::kPunct ||
                t[k + 1].IsPlaceholder() || IsWordOf(t[k + 1], kPlaces) || t[k + 1].Is("and") ||
                t[k + 1].Is("then");
    if (ends && NamesNothing(t[k])) {
      RefuseReading("'" + t[k].Written() + "' is a word it does not know, and nothing here " +
                        "defines it; which object is the " + t[k].Written() + "?",
                    reading);
    }
  }
}

// "give me the red object", "hand it right to me": a put into someone's hands
void RefuseHandedOver(const Tokens& t, const Reading& reading) {
  static const char* const kGiving[] = {"give", "hand", "pass", "bring", "fetch", "throw", "toss"};
  static const char* const kPeople[] = {"me", "us", "him", "her"};
  static const char* const kObjects[] = {"it", "them", "this", "that", "everything", "all"};
  // what is given names an object ("give me the red object"), not help ("give me a hand")
  auto names_object = [&t](size_t k) {
    while (k < t.size() && (t[k].Is("the") || t[k].Is("a") || t[k].Is("an"))) ++k;
    return k < t.size() && (t[k].IsPlaceholder() || IsCatalogue(t[k]) || IsWordOf(t[k], kObjects));
  };
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    bool gives = IsWordOf(t[i], kGiving) || OneOf(t[i].Written(), kGiving);
    bool to_someone = t[i].Is("to") && IsWordOf(t[i + 1], kPeople);
    if ((gives && IsWordOf(t[i + 1], kPeople) && names_object(i + 2)) || to_someone) {
      RefuseReading(
          "it puts objects on the table, not into someone's hands (" + Quoted(t, i, i + 2) + ")",
          reading);
    }
  }
}

// "sort of tidy things up", "kind of move it": a hedge on what is asked, which a reading would
// have to guess
void RefuseHedges(const Tokens& t, const Reading& reading) {
  for (size_t i = 0; i + 2 < t.size(); ++i) {
    bool hedge = (t[i].Is("sort") || t[i].Is("kind")) && t[i + 1].Is("of") &&
                 !VerbOf(t[i + 2]).empty() && frames::VerbPosition(t, i);
    if (hedge || MatchesAt(t, i, {"or", "something"}) || MatchesAt(t, i, {"or", "whatever"})) {
      RefuseReading("it does not act on a guess at what " + Quoted(t, i, i + 2) + " means",
                    reading);
    }
  }
}

// ---- a sweep told to cross its line ----

// "..., and also push them past the line": a sweep told, besides keeping its line clear, to take
// the objects across it. A crossing word counts when no word before it in its clause keeps
// clear ("without", "not", "avoid", "careful", "short of")
void RefuseCrossedLine(const Tokens& t, const Reading& reading) {
  if (reading.family != Family::kSweep) return;
  // "past", "across", and the limit verbs said without a negation ("while touching the line")
  static const char* const kCrossing[] = {"past",     "beyond",    "across", "touching",
                                          "crossing", "exceeding", "touch",  "cross",
                                          "exceed",   "reaching",  "hitting"};
  static const char* const kKeepingClear[] = {"without",  "not",     "dont",  "never",   "avoid",
                                              "avoiding", "careful", "clear", "short",   "no",
                                              "stop",     "before",  "stay",  "staying", "keep",
                                              "none",     "nothing", "nor",   "neither", "free"};
  for (size_t i = 0; i < t.size(); ++i) {
    if (!IsWordOf(t[i], kCrossing)) continue;
    bool clear = false;
    for (size_t k = i; k-- > 0 && t[k].kind != Token::Kind::kPunct && !t[k].Is("and");) {
      clear |= IsWordOf(t[k], kKeepingClear);
    }
    if (!clear) {
      RefuseReading("it keeps the objects clear of the line, and " + Quoted(t, i, i + 1) +
                        " asks to take them across it",
                    reading);
    }
  }
}

// ---- repetitions ----

// "twice", "three times": each of its actions is done once
bool Repeats(const Tokens& t, size_t i) {
  static const char* const kAgain[] = {"twice",        "thrice",       "repeatedly",
                                       "forever",      "endlessly",    "nonstop",
                                       "indefinitely", "continuously", "constantly"};
  if (IsWordOf(t[i], kAgain) || MatchesAt(t, i, {"over", "and", "over"}) ||
      MatchesAt(t, i, {"again", "and", "again"})) {
    return true;
  }
  // "keep spinning it": an action said as going on
  if (VerbOf(t[i]) == "keep" && i + 1 < t.size()) {
    const std::string& next = t[i + 1].Written();
    // "keep moving objects until the table matches it" says when to stop
    size_t end = i + 1;
    while (end < t.size() && !t[end].EndsSentence() && !t[end].Is("until")) ++end;
    bool until = end < t.size() && t[end].Is("until");
    return !until && next.size() > 3 && next.compare(next.size() - 3, 3, "ing") == 0 &&
           IsAction(t[i + 1]);
  }
  if (!t[i].Is("times") || i == 0) return false;
  size_t used = 0;
  return t[i - 1].kind == Token::Kind::kNumber || NumberInWords(t, i - 1, &used) ||
         t[i - 1].Is("many") || t[i - 1].Is("several") || t[i - 1].Is("multiple");
}

void RefuseRepetitions(const Tokens& t, const Reading& reading) {
  for (size_t i = 0; i < t.size(); ++i) {
    if (!Repeats(t, i)) continue;
    size_t from = t[i].Is("times") ? i - 1 : i;
    size_t to = t[i].Is("over") || t[i].Is("again") || VerbOf(t[i]) == "keep" ? i + 3 : i + 1;
    RefuseReading("it does each thing it is asked once, not " + Quoted(t, from, to), reading);
  }
}

}  // namespace

void RefuseWhatItCannotDo(const Tokens& t, const Reading& reading) {
  RefuseNegated(t, reading);
  RefuseLeftInPlace(t, reading);
  RefuseSimultaneous(t, reading);
  RefuseConditions(t, reading);
  RefuseAbsentThings(t, reading);
  RefuseUnknownActions(t, reading);
  RefuseLaterActions(t, reading);
  RefuseFirstOfPairs(t, reading);
  RefuseRelations(t, reading);
  RefuseAtOnce(t, reading);
  RefuseManners(t, reading);
  RefusePlaces(t, reading);
  RefuseRepetitions(t, reading);
  RefuseCrossedLine(t, reading);
  RefuseReversed(t, reading);
  RefuseExceptions(t, reading);
  RefuseAlternatives(t, reading);
  RefuseQuestions(t, reading);
  RefuseHandedOver(t, reading);
  RefuseHedges(t, reading);
  RefuseUndefinedNames(t, reading);
}

}  // namespace i2a::llm
