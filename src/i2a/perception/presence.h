// Whether words name an object that is on the table. Every crop is classified zero-shot, as
// the API's CLIPClassify does (each texture and kind name of the retriever's vocabulary as a
// text query to the retriever, so it works with every backend), and the words are present when
// some crop's few best names agree with every colour, texture and shape they name
// (text_query.h, AgreesWith), the texture named scores within a margin of the crop's best where
// the crop is large enough to show its texture well, the shape named scores within a margin of
// the crop's best and its outline within a margin of the best-matching outline of the
// catalogue's shapes, its own geometry does not rule the shape out where it shows its whole
// outline (a hole the shape has not, or too little of its corners: mask_geometry.h), and the
// crop's own pixels show every colour named (a texture that is not
// on the table leaves no pixels of its colours; a plain colour covers most of the object). Where
// crops carry the depth image (Crop::depth), a base is taken for an object inside it only when
// its depth shows something there. When none does, acting on the nearest match would act on a
// guess.
//
//   std::optional<std::string> why = perception::WhyAbsent(*retriever, crops, "the purple star");
//   // "no object on the table looks like 'purple star'", or nullopt when one does
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "i2a/perception/retriever.h"

namespace i2a::perception {

// a vocabulary's texture names and kind names, in its order
std::vector<std::string> TextureNames(const Vocabulary& v);
std::vector<std::string> KindNames(const Vocabulary& v);

// for each crop, the indices of the `k` names among `names` that score highest for it, best
// first; ties keep the names' order
std::vector<std::vector<int>> RankNames(const Retriever& retriever, const std::vector<Crop>& crops,
                                        const std::vector<std::string>& names, size_t k);

// why no crop outside `excluded` looks like `text`, or nullopt when one may (also when the text
// names nothing the vocabulary knows: the retriever says so itself)
std::optional<std::string> WhyAbsent(const Retriever& retriever, const std::vector<Crop>& crops,
                                     const std::string& text,
                                     const std::vector<int>& excluded = {});

}  // namespace i2a::perception
