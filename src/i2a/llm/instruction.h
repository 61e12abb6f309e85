// Reading an instruction the way the offline writer needs it: which task family it asks for,
// which objects it names (by a {placeholder}, by words, or by the user's clicks), its angle and
// whether it asks to restore, which frames show a motion or an order of moves, and in which
// direction an old neighbour stood, which examples show a twist and which attribute objects
// share with a base, and how many objects a sweep asks for. It reads only the text (and how
// many clicks came with it).
//
// It takes what people write besides VIMA's templates: synonyms (place/move/drop/set for put,
// spin/turn/twist for rotate, put back/return for restore), extra words, punctuation and case,
// dropped articles, small misspellings (corrected against the words it knows: its verbs and
// the catalogue's colours, textures and shapes), angles in degrees, radians or multiples of pi,
// clockwise or anticlockwise, a cancellation ("I cancel this task. Stop!") and a correction
// ("That instruction is wrong, use this one: ..."), of which it follows the latter. Words the
// instruction defines ("This is a dax {dragged_obj_1}.") stand for what they were defined as;
// a comparison by a word it does not know between two images ("{a} is kobar than {b}.", 06 and
// 08) shows what the word means, and the put that uses it ("Put the less kobar {dragged_obj}
// into the {base_obj}.") asks for the object that has (or lacks) it; such a comparison of
// objects named in words it refuses.
//
//   llm::Reading r = llm::ReadInstruction("Spin the red letter A 0.5 radians.", 0);
//   r.family == llm::Family::kRotate; r.objects["dragged_obj"].text == "the red letter A"
//   // throws llm::WriteFailure("planner: cannot read instruction: ...") when it cannot
#pragma once

#include <map>
#include <string>
#include <vector>

#include "i2a/core/json.h"
#include "i2a/llm/examples.h"

namespace i2a::llm {

struct ObjectRef {
  enum class Kind { kPlaceholder, kText, kClick };
  Kind kind = Kind::kText;
  std::string text;  // the placeholder name, or the description ("the red heart")
  int click = 0;     // the click's index, in click order
};

struct Angle {
  double value = 0;      // as written, signed clockwise
  bool radians = false;  // value is in radians (pi multiples included)
  std::string written;   // the value as a Python expression in its unit: "0.5", "math.pi / 3"
};

struct Reading {
  Family family = Family::kPut;
  // by role: "dragged_obj", "base_obj" (kPut, kOldNeighbour), "base_obj_1", "base_obj_2"
  // (kPutInOrder), "dragged_obj" (kFollowMotion)
  std::map<std::string, ObjectRef> objects;
  std::string scene;                          // the scene placeholder's name (02, 04, 05)
  std::string dragged_texture, base_texture;  // kPutFromScene: "red swirl object"; kTwist
  Angle angle;                                // kRotate
  bool restore = false;                       // kPutInOrder: back into the first base
  std::vector<std::string> frames;  // kFollowMotion, kFollowOrder: the frames' placeholders
  std::string direction;            // kOldNeighbour: "north", "south", "east" or "west"
  // kTwist: the examples' (before, after) placeholders; the objects' texture is dragged_texture.
  // kNovelAdj: the compared pairs' placeholders, the first of each having the adjective
  std::vector<std::pair<std::string, std::string>> demos;
  int count = 0;          // kSweep: how many objects to sweep ("swept_obj"), every match when 0
  bool less = false;      // kNovelAdj: "the less kobar ...": the object that lacks the adjective
  bool pointing = false;  // every object is named by a click
  // set instead of the rest when the instruction cancels the task
  std::string cancelled;
  // the frame's own sentence the instruction was said again as, when its family's reading did
  // not take it as written ("put the {dragged_obj} into the {base_obj}." for "The
  // {dragged_obj} should go in the {base_obj}."), or ""
  std::string rephrased = {};
};

// the reading as its frame and slots, in the order they matter: {"frame", "put"}, {"object",
// "{dragged_obj}"}, {"target", "the green bowl"}, ... ({"cancelled", ...} for a cancellation)
std::vector<std::pair<std::string, std::string>> ReadingSlots(const Reading& reading);
// the same on one line: "put: object {dragged_obj}, target the green bowl"
std::string DescribeReading(const Reading& reading);
// the reading as JSON (what `i2a read --json` prints and Python's i2a.read returns): "frame" and
// "slots" as ReadingSlots says them, then every field of the Reading ("family" by its name in
// FamilyTable, "objects" by role with their kind, text and click, "angle", "demos" as pairs ...)
Json ReadingJson(const Reading& reading);

// reads `text`; `clicks` is how many points the user clicked (0 outside pointing mode)
Reading ReadInstruction(const std::string& text, int clicks);

// the verbs and prepositions the reader takes, by what they ask for (what the grammar of spoken
// instructions offers, so that it allows what the reader reads)
struct ReaderWords {
  std::vector<std::string> put_verbs, rotate_verbs, prepositions;
};
const ReaderWords& InstructionWords();

}  // namespace i2a::llm
