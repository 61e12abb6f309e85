// The clip retriever (the paper's CLIP, behind MakeRetriever("clip")): crops and queries
// embedded by a CLIP TorchScript model (torch/models.h), scored as the paper scores them. Each
// crop is preprocessed as CLIP's own transform does it (shorter side resized to the model's
// resolution with Pillow's bicubic, centre crop, CLIP's mean and std); a text query is tokenized
// by CLIP's tokenizer (clip_tokenizer.h). A crop's score is the softmax over the crops of
// 100 x the cosine of its embedding and the query's; an image query is also embedded turned by
// 90 degrees (counter-clockwise, the whole image kept) and the two softmaxes are averaged;
// scores under 0.1 are 0 ("cannot be this"). Empty crops score 0 and take no share.
// Embeddings are cached by crop content for the retriever's life, which is one episode.
//
//   auto r = perception::MakeClipRetriever({.clip_model = "ViT-B-32.pt",
//                                           .clip_vocab = "bpe_simple_vocab_16e6.txt.gz"});
#pragma once

#include <memory>

#include "i2a/perception/model_files.h"
#include "i2a/perception/retriever.h"

namespace i2a::perception {

// loads (once per process) and checks the model and vocabulary; throws InputError saying what
// is wrong with them
std::unique_ptr<Retriever> MakeClipRetriever(const ModelFiles& files);

// CLIP's image transform of a crop: [3, r, r] floats, channel-major
std::vector<float> ClipPreprocess(const Image& rgb, int resolution);

}  // namespace i2a::perception
