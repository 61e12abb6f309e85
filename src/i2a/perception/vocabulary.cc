#include "i2a/perception/vocabulary.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <set>

#include "i2a/assets/catalogue.h"
#include "i2a/assets/partitions.h"
#include "i2a/assets/texture.h"
#include "i2a/core/error.h"
#include "i2a/perception/mask_geometry.h"

namespace i2a::perception {
namespace {

// the catalogue renders a texture's colours about this much darker on a lit top face
constexpr double kLitGain = 0.984;

const char* const kPatternWords[] = {"stripe", "polka dot", "swirl", "paisley"};

TextureWord TextureEntry(const std::string& name) {
  const assets::Texture& t = assets::FindTexture(name);
  Image image =
      t.is_flat ? Image(8, 8, CV_8UC3, cv::Scalar(t.rgb[0], t.rgb[1], t.rgb[2])) : t.image;
  Image lit;
  image.convertTo(lit, -1, kLitGain);
  return {name, WordsOf(name), LooksOf(lit)};
}

Vocabulary BuildCatalogueVocabulary() {
  Vocabulary v;
  for (const std::string& name : assets::TextureNames()) v.textures.push_back(TextureEntry(name));
  v.untextured = TextureEntry(std::string(assets::kNeutralTexture));
  for (const assets::ObjectKind& kind : assets::Kinds()) {
    v.kinds.push_back({kind.name, WordsOf(kind.name), ShapeOf(KindFootprint(kind), 1.0)});
  }
  v.colours = assets::ColourNames();
  v.patterns.assign(std::begin(kPatternWords), std::end(kPatternWords));
  return v;
}

using NameSet = std::set<std::string, std::less<>>;

// every texture name a level's sets draw from
NameSet LevelTextures(assets::Level level) {
  const assets::LevelSets& s = assets::LevelPartition(level);
  NameSet out(s.dragged_textures.begin(), s.dragged_textures.end());
  out.insert(s.base_textures.begin(), s.base_textures.end());
  out.insert(s.dragged_textures_without_base.begin(), s.dragged_textures_without_base.end());
  return out;
}

// every kind name a level's sets draw from
NameSet LevelKinds(assets::Level level) {
  const assets::LevelSets& s = assets::LevelPartition(level);
  NameSet out(s.dragged_objects.begin(), s.dragged_objects.end());
  out.insert(s.asymmetric_dragged_objects.begin(), s.asymmetric_dragged_objects.end());
  out.insert(s.base_objects.begin(), s.base_objects.end());
  for (const auto& [task, bases] : s.base_objects_by_task) out.insert(bases.begin(), bases.end());
  return out;
}

// the names of L3's sets that neither L1's nor L2's have
NameSet OnlyInL3(NameSet (*names)(assets::Level)) {
  NameSet out, seen = names(assets::Level::kL1), l2 = names(assets::Level::kL2);
  seen.insert(l2.begin(), l2.end());
  for (const std::string& n : names(assets::Level::kL3)) {
    if (!seen.contains(n)) out.insert(n);
  }
  return out;
}

// a texture's name without "dark ", the variant novel_adj darkens a texture into
std::string_view Undarkened(std::string_view name) {
  constexpr std::string_view kDark = "dark ";
  return name.starts_with(kDark) ? name.substr(kDark.size()) : name;
}

Vocabulary BuildTrainingVocabulary() {
  Vocabulary v = CatalogueVocabulary();
  NameSet novel_textures = OnlyInL3(LevelTextures), novel_kinds = OnlyInL3(LevelKinds);
  std::erase_if(v.textures,
                [&](const TextureWord& t) { return novel_textures.contains(Undarkened(t.name)); });
  std::erase_if(v.kinds, [&](const KindWord& k) { return novel_kinds.contains(k.name); });
  std::erase_if(v.colours, [&](const std::string& colour) {
    return std::none_of(v.textures.begin(), v.textures.end(), [&](const TextureWord& t) {
      return std::find(t.words.begin(), t.words.end(), colour) != t.words.end();
    });
  });
  return v;
}

}  // namespace

std::vector<TextureLook> LooksOf(const Image& texture) {
  std::vector<TextureLook> looks;
  for (double size : kTextureLookSizes) {
    int side = static_cast<int>(size);
    Image small;
    cv::resize(texture, small, {side, side}, 0, 0, cv::INTER_AREA);
    Mask all(small.size(), CV_8UC1, cv::Scalar(255));
    looks.push_back({size, ColourOf(small, all), PatternOf(small, all, 1.0)});
  }
  return looks;
}

std::vector<std::string> WordsOf(const std::string& text) {
  std::vector<std::string> words(1);
  for (char ch : text) {
    unsigned char c = static_cast<unsigned char>(ch);
    if (std::isalnum(c)) {
      words.back() += static_cast<char>(std::tolower(c));
    } else if (!words.back().empty()) {
      words.emplace_back();
    }
  }
  if (words.back().empty()) words.pop_back();
  return words;
}

const Vocabulary& CatalogueVocabulary() {
  static const Vocabulary vocabulary = BuildCatalogueVocabulary();
  return vocabulary;
}

const Vocabulary& TrainingVocabulary() {
  static const Vocabulary vocabulary = BuildTrainingVocabulary();
  return vocabulary;
}

std::vector<std::string> VocabularyNames() { return {"all", "l1l2"}; }

const Vocabulary& NamedVocabulary(const std::string& name) {
  if (name == "all") return CatalogueVocabulary();
  if (name == "l1l2") return TrainingVocabulary();
  throw InputError("unknown retriever vocabulary '" + name + "'; accepted: all, l1l2");
}

}  // namespace i2a::perception
