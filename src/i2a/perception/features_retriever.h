// The features retriever: crops scored against a query by colour, pattern and shape descriptors
// (descriptors.h), without model weights (the default behind MakeRetriever("features")).
//
// An image query (a prompt template, or a crop of another image) scores each crop by how alike
// their colour histograms, patterns and shapes (sizes included: both images come from the same
// cameras) are; an image that shows an object without its texture (VIMA's neutral grey, the
// vocabulary's untextured look) is a shape, and crops are scored by their outlines and sizes
// alone (OutlineSimilarity: no model of any shape, so L3's unseen shapes match as well). A text
// query is read into the textures and kinds it allows (text_query.h); each crop then gets the
// probability, over every texture of the vocabulary, that its colours and pattern are one of
// the allowed textures, times the same over kinds for its shape, as CLIP turns image-prompt
// similarities into a softmax over prompts. A score far below any sensible match is 0 ("cannot
// be this").
//
// The vocabulary is where the retriever's knowledge ends, in three places: a text query is read
// as the names and colour and pattern words the vocabulary has, and the words it does not know
// are passed over, so a texture or shape outside it falls to the nearest reading its known words
// give ("the magma heart" is any heart; "the red and green stripe heart", when only "red" and
// "green" are known, a red heart), and a text with no known word throws NoMatch saying so; text
// scores are shares of a softmax over the vocabulary's textures and kinds only, so an unknown
// texture counts as whichever known one it looks most like; and whether an image shows a shape
// only is judged against the vocabulary's textures (an unknown texture nearer the neutral grey
// than any known one is read as a shape). Image-to-image scores use no vocabulary.
//
//   auto r = perception::MakeFeaturesRetriever();
//   int i = perception::Retrieve(*r, crops, perception::Query::Text("the red heart"));
//   auto trained = perception::MakeFeaturesRetriever(perception::TrainingVocabulary());
#pragma once

#include <memory>

#include "i2a/perception/retriever.h"
#include "i2a/perception/vocabulary.h"

namespace i2a::perception {

// with the catalogue's vocabulary, or another one (which must outlive the retriever)
std::unique_ptr<Retriever> MakeFeaturesRetriever();
std::unique_ptr<Retriever> MakeFeaturesRetriever(const Vocabulary& vocabulary);

}  // namespace i2a::perception
