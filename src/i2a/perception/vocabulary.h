// The words a text query may use and what each looks like: for every texture name its colour
// histogram and pattern (at a few on-screen sizes, since a texture is stretched once over each
// object's footprint), and for every object kind its footprint's shape as the top camera sees
// it. Text retrieval scores a crop against these, as CLIP scores an image against prompts.
//
// The catalogue vocabulary is built once from the object and texture catalogues (assets/); the
// training vocabulary is the same without what only L3 shows (its novel textures, their dark
// variants and its novel kinds): what a retriever trained on L1 and L2, as VIMA's agents are,
// has seen (`--retriever-vocabulary l1l2`, the ablation of L3's novelty). A vocabulary can also
// be built by hand (tests) from the same pieces.
//
//   const perception::Vocabulary& v = perception::CatalogueVocabulary();
//   for (const perception::TextureWord& t : v.textures) ...   // "red and blue stripe", ...
//   perception::NamedVocabulary("l1l2").textures   // no "magma", "dark magma", ... ("star" not
//                                                  // among its kinds)
#pragma once

#include <string>
#include <vector>

#include "i2a/perception/descriptors.h"

namespace i2a::perception {

// a texture as it looks on an object whose footprint spans `size` pixels at scale 1
struct TextureLook {
  double size = 0;
  ColourHistogram colour{};
  PatternStats pattern;
};

struct TextureWord {
  std::string name;                // "red and blue stripe"
  std::vector<std::string> words;  // {"red", "and", "blue", "stripe"}
  std::vector<TextureLook> looks;  // by increasing size
};

struct KindWord {
  std::string name;                // "letter R"
  std::vector<std::string> words;  // {"letter", "r"}
  ShapeStats shape;                // the footprint at scale 1
};

struct Vocabulary {
  std::vector<TextureWord> textures;
  // how an object shown without its texture looks (the neutral grey of prompt images that show
  // a shape only, as in the novel-word tasks); not a word a query may use. Empty looks when the
  // vocabulary has no such convention.
  TextureWord untextured;
  std::vector<KindWord> kinds;
  std::vector<std::string> colours;   // colour words ("red", ...), for partial descriptions
  std::vector<std::string> patterns;  // pattern words ("stripe", "polka dot", "swirl", ...)
};

// the on-screen footprint sizes (pixels at scale 1) texture looks are made at
inline constexpr double kTextureLookSizes[] = {20, 32, 48, 72};

// the looks of a texture image (RGB, any size) at the sizes above
std::vector<TextureLook> LooksOf(const Image& texture);

// lower case, letters and digits only, split at everything else
std::vector<std::string> WordsOf(const std::string& text);

// every texture and kind of the catalogues; built on first use, safe from many threads
const Vocabulary& CatalogueVocabulary();
// the catalogue's vocabulary without the textures and kinds L3 draws that neither L1 nor L2
// does (nor the dark variants of those textures), and without colour words that then name no
// texture ("orange", "pink"); built on first use, safe from many threads
const Vocabulary& TrainingVocabulary();

// "all" (CatalogueVocabulary) and "l1l2" (TrainingVocabulary)
std::vector<std::string> VocabularyNames();
// the vocabulary of that name; throws InputError naming the bad value and the accepted ones
const Vocabulary& NamedVocabulary(const std::string& name);

}  // namespace i2a::perception
