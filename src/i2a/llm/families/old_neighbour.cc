// old_neighbour (16): an object into a base, then the one that stood beside it. The old
// neighbour is the nearest other object ahead in the direction (within 45 degrees of it), from
// where the dragged object stood before anything moved.
#include <algorithm>

#include "i2a/llm/families/family_specs.h"
#include "i2a/llm/families/frame_parts.h"
#include "i2a/llm/families/readings.h"
#include "i2a/llm/object_phrases.h"

namespace i2a::llm::internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality == "text") {
    return {{Family::kOldNeighbour,
             Naming::kQuery,
             "First put the red swirl block into the green bowl then put the object that was "
             "previously at its west into the same green bowl.",
             0,
             {{"dragged_obj", "'the red swirl block'"},
              {"base_obj", "'the green bowl'"},
              {"direction", "'west'"}}}};
  }
  if (modality == "pointing") return {};
  return {{Family::kOldNeighbour,
           Naming::kQuery,
           "First put {dragged_obj} into {base_obj} then put the object that was previously at "
           "its north into the same {base_obj}.",
           0,
           {{"dragged_obj", TemplateRef("dragged_obj")},
            {"base_obj", TemplateRef("base_obj")},
            {"direction", "'north'"}}}};
}

// "First put {dragged_obj} into {base_obj} then put the object that was previously at its
// north into the same {base_obj}.": the first put names the object and the base, the direction
// word where its old neighbour stood
Reading ReadOldNeighbour(const Tokens& t, size_t verb, size_t direction, int clicks) {
  if (clicks > 0) CannotRead("an old neighbour is found from the object, not by pointing");
  size_t end = SentenceEnd(t, verb);
  std::optional<size_t> prep = PutPreposition(t, verb + 1, end);
  if (!prep) CannotRead("it does not say where to put the object (into, onto, in ...)");
  std::vector<TokenSpan> places = PlacePhrases(t, *prep + 1, std::min(end, direction));
  if (places.empty()) CannotRead("it does not say where to put the object");
  Reading r;
  r.family = Family::kOldNeighbour;
  r.direction = t[direction].text;
  ObjectReader objects(t, 0);
  r.objects["dragged_obj"] = objects.Read(verb + 1, PhraseEnd(t, verb + 1, *prep), "dragged_obj");
  r.objects["base_obj"] = objects.Read(places[0].from, places[0].to, "base_obj");
  return r;
}

bool Claims(const Cues& c) { return c.put && c.direction && *c.put < *c.direction; }

Reading Read(const Cues& c) { return ReadOldNeighbour(c.t, *c.put, *c.direction, c.clicks); }

}  // namespace

// ---- the old-neighbour frame: a put and a direction word, said again as old_neighbour's
// sentence ----

namespace {

constexpr const char* kDirectionWords[] = {"north", "south", "east", "west"};

// the direction word of a put, or npos
size_t Direction(const frames::Reader& r) {
  // a put, said by its verb or by a place alone ("{x} into {y}; then whatever was north of it")
  bool put = r.Has(frames::Frame::kPut) || r.Has(frames::Frame::kLocate) ||
             std::any_of(r.clauses().begin(), r.clauses().end(),
                         [](const frames::Clause& c) { return !c.target.empty(); });
  return put ? FindWordAt(r.tokens(), kDirectionWords, 0, r.tokens().size()) : std::string::npos;
}

bool FrameAsks(const frames::Reader& r) { return Direction(r) != std::string::npos; }

// the put's object and first place, then the direction its old neighbour stood in
std::string FrameSays(const frames::Reader& r, Rephrasing& out) {
  const Tokens& t = r.tokens();
  Rephrasing put;
  Move move = Moves(r, put);
  if (!put.question.empty() || move.targets.empty()) {
    out.question = put.question.empty() ? "where should the object go?" : put.question;
    return "";
  }
  std::string dragged = frames::Text(t, move.object), base = frames::Text(t, move.targets[0]);
  std::string direction = t[Direction(r)].text;
  out.reading = "old neighbour: object " + dragged + ", target " + base + ", then its old " +
                direction + " neighbour into it";
  return "first put " + dragged + " into " + base +
         " then put the object that was previously at its " + direction + " into the same " + base +
         ".";
}

constexpr frames::Part kFramePart = {{}, {}, 70, &FrameAsks, &FrameSays};

}  // namespace

const FamilySpec& OldNeighbourFamily() {
  static const FamilySpec spec = {Family::kOldNeighbour,
                                  "old_neighbour",
                                  "manipulate_old_neighbor",
                                  "old_neighbour.py",
                                  nullptr,
                                  &Examples,
                                  "old neighbour",
                                  6,
                                  &Claims,
                                  &Read,
                                  &kFramePart};
  return spec;
}

}  // namespace i2a::llm::internal
