// The sam segmenter (the paper's SAM, behind MakeSegmenter("sam")): an image encoder and a
// prompt decoder in TorchScript (torch/models.h), run as segment_anything runs them. The image
// (shadows removed first when pre-processing is on) is resized so that its longer side is the
// encoder's size (Pillow's bilinear), normalised with the model's pixel mean and std, padded,
// and embedded once (the last few embeddings are kept, so a SegmentAt after a Segment of the same
// image does not embed it again). Segment runs the automatic mask generator (mask_generator.h:
// a grid of single-point prompts decoded in batches, then its selection) and then our
// post-processing; SegmentAt decodes one prompt per click and keeps, of SAM's three masks, the
// one with the highest predicted IoU.
//
//   auto seg = perception::MakeSamSegmenter({.sam_encoder = "e.pt", .sam_decoder = "d.pt"});
#pragma once

#include <memory>

#include "i2a/perception/mask_generator.h"
#include "i2a/perception/model_files.h"
#include "i2a/perception/segmenter.h"
#include "i2a/perception/torch/models.h"

namespace i2a::perception {

// loads (once per process) and checks both files; throws InputError saying what is wrong
std::unique_ptr<Segmenter> MakeSamSegmenter(const ModelFiles& files,
                                            const MaskGeneratorParams& params = {});

// segment_anything's ResizeLongestSide: the size an image is resized to for the encoder
cv::Size SamInputSize(cv::Size image, int image_size);
// ... and the encoder's input: resized, normalised with the model's mean and std, padded
torchscript::ImageBatch SamPreprocess(const Image& rgb, const torchscript::SamModel::Info& info);

}  // namespace i2a::perception
