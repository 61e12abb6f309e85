// The made-up words of VIMA's novel-concept tasks (06 novel_adj, 07 novel_noun, 08
// novel_adj_and_noun) and the prompt pieces that define them: a noun by an image of the object it
// names, an object image that shows only the shape (neutral grey), and the light and dark looks
// that colour adjectives compare. Internal to tasks/.
//
//   auto [dragged_noun, base_noun] = tasks::DrawNouns(rng);               // "dax", "wug"
//   std::string text = tasks::NounDefinitions(rng, "dragged_obj");
//   // "This is a {novel_name_base_obj} {base_obj}. This is a {novel_name_dragged_obj}
//   // {dragged_obj}.", its word slots filled later from spec.words
//   spec.placeholders.push_back(tasks::NeutralPlaceholder("base_obj", base));
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "i2a/core/rng.h"
#include "i2a/tasks/episode_spec.h"
#include "i2a/world/scene.h"

namespace i2a::tasks {

// VIMA's adjectives, defined by example image pairs: daxer, blicker, modier, kobar
const std::vector<std::string>& NovelAdjectives();
// VIMA's nouns, defined by an image each: dax, blicket, wug, zup
const std::vector<std::string>& NovelNouns();

// two distinct nouns: the dragged object's and the base's
std::pair<std::string, std::string> DrawNouns(Rng& rng);
// the word slots of the two nouns
inline const std::string kDraggedNounSlot = "novel_name_dragged_obj";
inline const std::string kBaseNounSlot = "novel_name_base_obj";
// "This is a {novel_name_dragged_obj} {<dragged_placeholder>}." and "This is a
// {novel_name_base_obj} {base_obj}." in an order drawn at random, as VIMA shuffles them, joined
// by a space
std::string NounDefinitions(Rng& rng, const std::string& dragged_placeholder);

// the placeholder of `object` alone in neutral grey at its catalogue size (a height-scaled
// object is shown at its normal height), so that the image gives away neither the texture nor the
// height; its description is the kind alone ("letter A"), all the image shows
Placeholder NeutralPlaceholder(const std::string& name, const world::ObjectSpec& object);

// the textures of `names` that VIMA's light-and-dark list holds (the colours but olive, the
// two-colour stripes and polka dots, the swirls: those with a "dark ..." version), each followed
// by its dark version
std::vector<std::string> LightAndDark(const std::vector<std::string>& names);
// the light and the dark version of a texture of that list, given either
std::string LightVersion(const std::string& texture);
std::string DarkVersion(const std::string& texture);

}  // namespace i2a::tasks
