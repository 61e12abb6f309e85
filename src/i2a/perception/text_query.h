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
//
// Whether an object the classifier names "red swirl" / "heart" could be what the words describe
// is asked at the granularity the words name: "red" allows every texture with red in it (a red
// swirl, dark red), "letter R" every letter (the classifier tells letters apart less well than
// their family), "block" every block (a shorter block looks the same from above).
//
//   perception::AgreesWith(q, v, texture_index, kind_index)
#pragma once

#include <string>
#include <vector>

#include "i2a/perception/vocabulary.h"

namespace i2a::perception {

struct TextQuery {
  std::vector<int> textures;  // indices into the vocabulary's textures; empty: any texture
  std::vector<int> kinds;     // indices into the vocabulary's kinds; empty: any kind
  // the colour and pattern words the text says ("red", "stripe"), in the vocabulary's spelling
  std::vector<std::string> texture_words;
  bool Empty() const { return textures.empty() && kinds.empty(); }
};

TextQuery ParseTextQuery(const std::string& text, const Vocabulary& vocabulary);

// whether an object classified as the vocabulary's texture `texture` and kind `kind` (indices)
// agrees with every attribute the query names, each at the granularity its words name it
bool AgreesWith(const TextQuery& query, const Vocabulary& vocabulary, int texture, int kind);
// its two halves: the texture agrees with every colour and pattern word, the kind with the
// shape named (or its family)
bool TextureAgrees(const TextQuery& query, const Vocabulary& vocabulary, int texture);
bool KindAgrees(const TextQuery& query, const Vocabulary& vocabulary, int kind);
// whether the texture holds one of the colours the query names ("red and blue polka dot" and
// "dark red swirl" share red): what a blurred pattern still shows
bool SharesAColour(const TextQuery& query, const Vocabulary& vocabulary, int texture);

}  // namespace i2a::perception
