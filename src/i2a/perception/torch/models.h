// TorchScript models for the weight-backed perception backends (CLIP and SAM), behind a plain
// header: the only code of the project that includes libtorch is models.cc, so that every other
// file compiles without its headers, and models.cc is a module opened on first use (module.h), so
// that only a process that loads a model maps libtorch. A model is loaded once per process for each
// (files, device) and shared by every worker thread; loading checks what the backends need from the
// files (methods, attributes, the shapes a probe run gives) and throws InputError saying what was
// expected.
//
//   auto clip = torchscript::ClipModel::Load("ViT-B-32.pt", "cpu");
//   std::vector<std::vector<float>> e = clip->EncodeTexts({tokens});
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace i2a::perception::torchscript {

// throws InputError unless `device` is "cpu", or "cuda" with a CUDA build of libtorch and a GPU
void CheckDevice(const std::string& device);
// whether libtorch can run on a CUDA GPU here
bool CudaAvailable();

// float images in NCHW order, contiguous
struct ImageBatch {
  int n = 0, channels = 3, height = 0, width = 0;
  std::vector<float> data;
};

// CLIP: OpenAI's released TorchScript archives as they are, or an open_clip model exported by
// scripts/export_open_clip.py (methods encode_image and encode_text, attributes
// input_resolution, context_length and vocab_size)
class ClipModel {
 public:
  struct Info {
    int input_resolution = 0;  // side of the square image encode_image takes
    int context_length = 0;    // tokens encode_text takes per text
    int vocab_size = 0;        // 0 when the archive does not say
    int embed_dim = 0;         // length of either embedding
  };
  virtual ~ClipModel() = default;
  static std::shared_ptr<const ClipModel> Load(const std::string& path, const std::string& device);
  virtual const Info& info() const = 0;
  // one embedding per image (not normalised)
  virtual std::vector<std::vector<float>> EncodeImages(const ImageBatch& images) const = 0;
  // one embedding per token row (each context_length long)
  virtual std::vector<std::vector<float>> EncodeTexts(
      const std::vector<std::vector<int64_t>>& tokens) const = 0;
};

// SAM as scripts/export_sam.py writes it: an image encoder (forward(image [1,3,S,S]) ->
// embedding, attributes image_size, mask_threshold, pixel_mean, pixel_std) and a prompt decoder
// (forward(embedding, point_coords [B,N,2], point_labels [B,N]) -> (low-resolution mask logits
// [B,M,h,w], predicted IoU [B,M]))
class SamModel {
 public:
  struct Info {
    int image_size = 0;  // side of the padded square the encoder takes
    float mask_threshold = 0;
    std::array<float, 3> pixel_mean{}, pixel_std{};  // RGB, in 0-255 units
  };
  // an image's embedding, computed once and decoded for many prompts
  class Embedding {
   public:
    virtual ~Embedding() = default;
  };
  // the decoder's output for some prompts: `per_prompt` masks each, at low resolution
  class LowResMasks {
   public:
    virtual ~LowResMasks() = default;
  };
  struct Prediction {
    int prompts = 0, per_prompt = 0;
    std::vector<float> iou;  // [prompts][per_prompt]
    std::shared_ptr<const LowResMasks> masks;
  };
  // masks of a prediction at the original image's size, as segment_anything's
  // postprocess_masks makes them
  struct Logits {
    int count = 0, height = 0, width = 0;
    std::vector<float> values;  // [count][height][width]
  };
  virtual ~SamModel() = default;
  static std::shared_ptr<const SamModel> Load(const std::string& encoder,
                                              const std::string& decoder,
                                              const std::string& device);
  virtual const Info& info() const = 0;
  // `image` is one normalised image, padded to image_size x image_size
  virtual std::shared_ptr<const Embedding> Embed(const ImageBatch& image) const = 0;
  // one positive point per prompt, (x, y) in the resized image's pixels
  virtual Prediction Decode(const Embedding& embedding,
                            const std::vector<std::array<float, 2>>& points) const = 0;
  // masks `which` (indices prompt * per_prompt + mask) of a prediction, upsampled to the padded
  // square, cut to the resized image (`input_rows` x `input_cols`) and resized to the original
  // (`rows` x `cols`); upsampling only the masks still wanted is most of what the automatic
  // mask generator saves by filtering on predicted IoU first
  virtual Logits Upscale(const Prediction& prediction, const std::vector<int>& which,
                         int input_rows, int input_cols, int rows, int cols) const = 0;
};

}  // namespace i2a::perception::torchscript
