// Internal to llm/: the frame layer's shared parts (frames.cc) and the part each family's file
// adds to it (a frames::Part, registered in the family table as FamilySpec::frame_part).
// frames.cc cuts an instruction into clauses and finds each clause's verb, object and target;
// a family's part lists its frame's verbs and particles (a Lexicon), says when an instruction
// is its own, and says it again as the family's own sentence, which the family's reading takes.
//
//   Tokens t = Tokenize("Give the {dragged_obj} a 30 degree turn.");
//   frames::Reader reader(t, /*clicks=*/0);  // keeps a reference to t
//   const frames::Part& rotate = *FamilyOf(Family::kRotate).frame_part;
//   Rephrasing out;
//   std::string sentence = rotate.asks(reader) ? rotate.says(reader, out) : "";
//   // sentence == "rotate the {dragged_obj} by give a 30 degree turn."
#pragma once

#include <span>
#include <string>
#include <vector>

#include "i2a/llm/frames.h"
#include "i2a/llm/tokens.h"

namespace i2a::llm::frames {

// what a clause's verb says
enum class Frame { kNone, kPut, kLocate, kRotate, kRearrange, kRestore, kSweep };

using Words = std::span<const char* const>;

// a frame's words, as base forms
struct Lexicon {
  Frame frame;
  // what a verb WordNet places in the frame becomes ("stick" -> "put"), or nullptr
  const char* verb;
  Words heads;        // the verbs that head a clause of the frame ("{x} goes in {y}": kLocate)
  Words words;        // its other words, which mark a clause as the frame's ("back" for kRestore)
  Words anchors;      // WordNet words whose synsets or hypernyms place a verb it does not list
  bool opens_clause;  // "and" before one of its heads or words opens a clause
};

// whether `x` is one of the heads or words of `frame`'s lexicon
bool Says(const Token& x, Frame frame);

// ---- clauses and their slots ----

struct Span {
  size_t from = 0, to = 0;
  bool empty() const { return from >= to; }
};

// an object phrase: a placeholder of an object, pointing words ("this one"), a pronoun, or a
// run of description words holding a catalogue word
struct Phrase {
  Span span;
  enum class Kind { kNone, kImage, kWords, kPointing, kPronoun, kEverything } kind = Kind::kNone;
  bool empty() const { return kind == Kind::kNone; }
};

// whether t[i] stands where a verb may: a clause's start, after its subject (an object, a
// pronoun), a modal, "to", "please" or an adverb
bool VerbPosition(const Tokens& t, size_t i);

// a placeholder that shows a scene ({scene}, {goal_scene})
bool IsScene(const Token& t);
// a placeholder that shows a frame of a sequence ({frame_0} ...)
bool IsFrameImage(const Token& t);
// a placeholder that shows an object (not a scene or a frame)
bool IsObjectImage(const Token& x);

// the first object phrase in [from, to)
Phrase FindPhrase(const Tokens& t, size_t from, size_t to);
std::string Text(const Tokens& t, const Phrase& p);
// the catalogue words of a phrase, for objects named by texture: "red swirl"
std::string CatalogueText(const Tokens& t, const Phrase& p);

// a clause, its frame's verb (if any), its object and target, and whether it says "back"
struct Clause {
  Span span;
  Frame frame = Frame::kNone;
  size_t verb = std::string::npos;
  Phrase object, target;
  bool restore = false;
};

// an instruction read clause by clause, which every frame's part asks
class Reader {
 public:
  Reader(const Tokens& t, int clicks);

  const Tokens& tokens() const { return t_; }
  int clicks() const { return clicks_; }
  const std::vector<Clause>& clauses() const { return clauses_; }
  // whether a clause's verb says `f`
  bool Has(Frame f) const;
  // the placeholders of frames ({frame_0} ...), in braces
  std::vector<std::string> FrameImages() const;
  // where the first scene placeholder stands, or npos
  size_t ScenePos() const;
  // that placeholder in braces ("{scene}"); only when there is one
  std::string SceneImage() const { return "{" + t_[ScenePos()].text + "}"; }

 private:
  const Tokens& t_;
  int clicks_;
  std::vector<Clause> clauses_;
};

// a family's part of the frames
struct Part {
  std::span<const Lexicon> lexicons;  // the frames whose words it lists
  std::span<const Words> known;       // its other words the reader knows: "a 30 degree turn"
  int order;                          // when it is asked among the parts, lowest first
  // whether the instruction is its frame's, and its frame's sentence (or "" with
  // `out.question` saying what it needs), `out.reading` saying what it read
  bool (*asks)(const Reader& r);
  std::string (*says)(const Reader& r, Rephrasing& out);
};

// every part of the family table, once, in the order they are asked
const std::vector<const Part*>& Parts();

}  // namespace i2a::llm::frames

namespace i2a::llm::internal {

// the object a put moves and the places it goes, clause by clause: a verb pair ("grab X and
// drop it into Y") shares its object; "it" and "them" stand for the object named before; sets
// out.question when the object or its place is missing (put.cc; old_neighbour.cc's sentence is
// made of a put's moves too)
struct Move {
  frames::Phrase object;
  std::vector<frames::Phrase> targets;
  bool restore = false;
};
Move Moves(const frames::Reader& r, Rephrasing& out);

}  // namespace i2a::llm::internal
