// The features retriever: crops scored against a query by colour, pattern and shape descriptors
// (descriptors.h), without model weights (the default behind MakeRetriever("features")).
//
// An image query (a prompt template, or a crop of another image) scores each crop by how alike
// their colour histograms, patterns and shapes (sizes included: both images come from the same
// cameras) are; an image that shows an object without its texture (VIMA's neutral grey, the
// vocabulary's untextured look) is a shape, and crops are scored by their outlines and sizes
// alone (OutlineSimilarity: no model of any shape, so L3's unseen shapes match as well). A text query is read into the textures and kinds it allows (text_query.h); each
// crop then gets the probability, over every texture of the vocabulary, that its colours and
// pattern are one of the allowed textures, times the same over kinds for its shape, as CLIP
// turns image-prompt similarities into a softmax over prompts. A score far below any sensible
// match is 0 ("cannot be this"), and a text naming nothing the vocabulary knows throws NoMatch
// saying so.
//
//   auto r = perception::MakeFeaturesRetriever();
//   int i = perception::Retrieve(*r, crops, perception::Query::Text("the red heart"));
#pragma once

#include <memory>

#include "i2a/perception/retriever.h"
#include "i2a/perception/vocabulary.h"

namespace i2a::perception {

// with the catalogue's vocabulary, or another one (which must outlive the retriever)
std::unique_ptr<Retriever> MakeFeaturesRetriever();
std::unique_ptr<Retriever> MakeFeaturesRetriever(const Vocabulary& vocabulary);

}  // namespace i2a::perception
