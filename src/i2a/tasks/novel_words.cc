#include "i2a/tasks/novel_words.h"

#include <algorithm>

#include "i2a/assets/catalogue.h"
#include "i2a/assets/texture.h"
#include "i2a/tasks/sampling.h"

namespace i2a::tasks {
namespace {

const std::string kDark = "dark ";

bool HasDarkVersion(const std::string& texture) {
  // VIMA's light-and-dark list leaves olive out, though the catalogue draws a dark olive too
  if (texture == "olive" || texture.rfind(kDark, 0) == 0) return false;
  const std::vector<std::string>& names = assets::TextureNames();
  return std::find(names.begin(), names.end(), kDark + texture) != names.end();
}

}  // namespace

const std::vector<std::string>& NovelAdjectives() {
  static const std::vector<std::string> words = {"daxer", "blicker", "modier", "kobar"};
  return words;
}

const std::vector<std::string>& NovelNouns() {
  static const std::vector<std::string> words = {"dax", "blicket", "wug", "zup"};
  return words;
}

std::pair<std::string, std::string> DrawNouns(Rng& rng) {
  std::vector<std::string> nouns = NovelNouns();
  rng.Shuffle(nouns);
  return {nouns[0], nouns[1]};
}

std::string NounDefinitions(Rng& rng, const std::string& dragged_placeholder) {
  std::vector<std::string> sentences = {
      "This is a {" + kDraggedNounSlot + "} {" + dragged_placeholder + "}.",
      "This is a {" + kBaseNounSlot + "} {base_obj}."};
  rng.Shuffle(sentences);
  return sentences[0] + " " + sentences[1];
}

Placeholder NeutralPlaceholder(const std::string& name, const world::ObjectSpec& object) {
  world::ObjectSpec shown = object;
  shown.shape = assets::KindShape(assets::FindKind(object.kind), object.scale);
  shown.texture = std::string(assets::kNeutralTexture);
  return {name, Placeholder::Type::kObject, ObjectAssetScene(shown), object.kind};
}

std::vector<std::string> LightAndDark(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const std::string& t : names) {
    if (!HasDarkVersion(t)) continue;
    out.push_back(t);
    out.push_back(kDark + t);
  }
  return out;
}

std::string LightVersion(const std::string& texture) {
  return texture.rfind(kDark, 0) == 0 ? texture.substr(kDark.size()) : texture;
}

std::string DarkVersion(const std::string& texture) { return kDark + LightVersion(texture); }

}  // namespace i2a::tasks
