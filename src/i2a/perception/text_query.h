// Reading a text query ("the red and blue stripe heart", "green bowl", "the letter R", "the
// rainbow object", "a striped red block") as the textures and object kinds of a vocabulary it
// allows. Names are matched as whole words, longest first ("shorter block" before "block",
// "red and yellow polka dot" before "red"); a description the catalogue does not name in full
// ("blue and yellow stripes", "striped red block") allows every texture with all its colour
// and pattern words. Plurals and "-ed" forms of pattern words are read as the pattern
// ("stripes", "striped", "dots", "dotted").
//
//   perception::TextQuery q = perception::ParseTextQuery("the red heart", CatalogueVocabulary());
//   q.textures  // {index of "red"}      q.kinds  // {index of "heart"}
#pragma once

#include <string>
#include <vector>

#include "i2a/perception/vocabulary.h"

namespace i2a::perception {

struct TextQuery {
  std::vector<int> textures;  // indices into the vocabulary's textures; empty: any texture
  std::vector<int> kinds;     // indices into the vocabulary's kinds; empty: any kind
  bool Empty() const { return textures.empty() && kinds.empty(); }
};

TextQuery ParseTextQuery(const std::string& text, const Vocabulary& vocabulary);

}  // namespace i2a::perception
