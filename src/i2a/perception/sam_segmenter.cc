#include "i2a/perception/sam_segmenter.h"

#include <algorithm>
#include <deque>
#include <mutex>

#include "i2a/core/error.h"
#include "i2a/perception/postprocess.h"
#include "i2a/perception/preprocess.h"
#include "i2a/perception/resample.h"
#include "i2a/perception/torch/models.h"

namespace i2a::perception {
namespace {

using torchscript::SamModel;

// views are 128 rows at scale 1
constexpr double kBaseRows = 128;
// embeddings kept: the image a program segments and the one it clicks on are the same
constexpr size_t kCachedEmbeddings = 4;

// an image ready for decoding: its embedding and the size it was resized to
struct Embedded {
  std::shared_ptr<const SamModel::Embedding> embedding;
  int input_rows = 0, input_cols = 0;
};

class SamSegmenter : public Segmenter {
 public:
  SamSegmenter(std::shared_ptr<const SamModel> model, const MaskGeneratorParams& params)
      : model_(std::move(model)), params_(params) {}

  std::string name() const override { return "sam"; }
  bool reads_truth() const override { return false; }

  std::vector<Mask> Segment(const Frame& frame, const SegmentOptions& options) const override {
    Image image = Prepared(frame, options);
    Embedded e = Embed(image);
    // the grid's points in the original image, then in the resized one
    double sx = static_cast<double>(e.input_cols) / image.cols;
    double sy = static_cast<double>(e.input_rows) / image.rows;
    std::vector<std::array<float, 2>> points;
    for (const auto& [x, y] : PointGrid(params_.points_per_side)) {
      points.push_back(
          {static_cast<float>(x * image.cols * sx), static_cast<float>(y * image.rows * sy)});
    }
    std::vector<MaskCandidate> candidates;
    for (size_t first = 0; first < points.size(); first += params_.points_per_batch) {
      size_t last = std::min(points.size(), first + params_.points_per_batch);
      std::vector<std::array<float, 2>> batch(points.begin() + first, points.begin() + last);
      SamModel::Prediction p = model_->Decode(*e.embedding, batch);
      // SAM's first filter, on predicted IoU, before anything is upsampled
      std::vector<int> wanted;
      std::vector<float> iou;
      for (int m = 0; m < static_cast<int>(p.iou.size()); ++m) {
        if (params_.pred_iou_thresh <= 0 || p.iou[m] > params_.pred_iou_thresh) {
          wanted.push_back(m);
          iou.push_back(p.iou[m]);
        }
      }
      torchscript::SamModel::Logits l =
          model_->Upscale(p, wanted, e.input_rows, e.input_cols, image.rows, image.cols);
      for (MaskCandidate& c :
           FilterCandidates(Planes(l), iou, model_->info().mask_threshold, params_)) {
        candidates.push_back(std::move(c));
      }
    }
    std::vector<Mask> masks = SelectMasks(std::move(candidates), Scaled(params_, image.rows));
    if (options.postprocess) return Postprocess(std::move(masks));
    std::stable_sort(masks.begin(), masks.end(), [](const Mask& a, const Mask& b) {
      return cv::countNonZero(a) > cv::countNonZero(b);
    });
    return masks;
  }

  std::vector<Mask> SegmentAt(const Frame& frame, const std::vector<Point>& points,
                              const SegmentOptions& options) const override {
    if (points.empty()) return {};
    Image image = Prepared(frame, options);
    Embedded e = Embed(image);
    std::vector<std::array<float, 2>> prompts;
    for (const Point& p : points) {
      prompts.push_back(
          {static_cast<float>(p.col * static_cast<double>(e.input_cols) / image.cols),
           static_cast<float>(p.row * static_cast<double>(e.input_rows) / image.rows)});
    }
    SamModel::Prediction p = model_->Decode(*e.embedding, prompts);
    // of SAM's masks for each click, the one with the highest predicted IoU
    std::vector<int> best;
    for (int i = 0; i < p.prompts; ++i) {
      auto first = p.iou.begin() + i * p.per_prompt;
      best.push_back(i * p.per_prompt +
                     static_cast<int>(std::max_element(first, first + p.per_prompt) - first));
    }
    SamModel::Logits chosen =
        model_->Upscale(p, best, e.input_rows, e.input_cols, image.rows, image.cols);
    std::vector<Mask> out;
    for (const cv::Mat1f& logits : Planes(chosen)) {
      Mask mask = logits > model_->info().mask_threshold;
      if (options.postprocess) {
        std::vector<Mask> kept = Postprocess({mask});
        mask = kept.empty() ? Mask::zeros(image.size(), CV_8UC1) : kept.front();
      }
      out.push_back(mask);
    }
    return out;
  }

 private:
  static Image Prepared(const Frame& frame, const SegmentOptions& options) {
    return options.preprocess ? RemoveShadows(frame.rgb, EstimateBackground(frame.rgb)) : frame.rgb;
  }

  // the small-region area is for a 128-row view and grows with larger ones, as our
  // post-processing's sizes do
  static MaskGeneratorParams Scaled(MaskGeneratorParams p, int rows) {
    double scale = std::max(1.0, rows / kBaseRows);
    p.min_mask_region_area = static_cast<int>(p.min_mask_region_area * scale * scale);
    return p;
  }

  // each mask of upscaled logits, a view of them
  static std::vector<cv::Mat1f> Planes(const SamModel::Logits& l) {
    size_t plane = static_cast<size_t>(l.height) * l.width;
    std::vector<cv::Mat1f> out;
    for (int m = 0; m < l.count; ++m) {
      out.push_back(cv::Mat1f(l.height, l.width, const_cast<float*>(l.values.data() + m * plane)));
    }
    return out;
  }

  // the image's embedding, from the cache or the encoder
  Embedded Embed(const Image& image) const {
    std::string key = ContentKey(image);
    {
      std::lock_guard lock(mutex_);
      for (const auto& [k, e] : cache_) {
        if (k == key) return e;
      }
    }
    cv::Size input = SamInputSize(image.size(), model_->info().image_size);
    Embedded e{.embedding = model_->Embed(SamPreprocess(image, model_->info())),
               .input_rows = input.height,
               .input_cols = input.width};
    std::lock_guard lock(mutex_);
    cache_.emplace_back(key, e);
    if (cache_.size() > kCachedEmbeddings) cache_.pop_front();
    return e;
  }

  std::shared_ptr<const SamModel> model_;
  MaskGeneratorParams params_;
  mutable std::mutex mutex_;
  mutable std::deque<std::pair<std::string, Embedded>> cache_;
};

}  // namespace

cv::Size SamInputSize(cv::Size image, int image_size) {
  double scale = static_cast<double>(image_size) / std::max(image.height, image.width);
  return {static_cast<int>(image.width * scale + 0.5),
          static_cast<int>(image.height * scale + 0.5)};
}

torchscript::ImageBatch SamPreprocess(const Image& rgb, const SamModel::Info& info) {
  Image resized =
      ResizeLikePillow(rgb, SamInputSize(rgb.size(), info.image_size), PillowFilter::kBilinear);
  int s = info.image_size;
  torchscript::ImageBatch batch{.n = 1,
                                .height = s,
                                .width = s,
                                .data = std::vector<float>(3 * static_cast<size_t>(s) * s, 0.f)};
  for (int r = 0; r < resized.rows; ++r) {
    for (int c = 0; c < resized.cols; ++c) {
      const cv::Vec3b& px = resized.at<cv::Vec3b>(r, c);
      for (int ch = 0; ch < 3; ++ch) {
        batch.data[(static_cast<size_t>(ch) * s + r) * s + c] =
            (static_cast<float>(px[ch]) - info.pixel_mean[ch]) / info.pixel_std[ch];
      }
    }
  }
  return batch;
}

std::unique_ptr<Segmenter> MakeSamSegmenter(const ModelFiles& files,
                                            const MaskGeneratorParams& params) {
  if (files.sam_encoder.empty() || files.sam_decoder.empty()) {
    throw InputError("--segmenter sam needs --sam-encoder FILE.pt and --sam-decoder FILE.pt");
  }
  return std::make_unique<SamSegmenter>(
      SamModel::Load(files.sam_encoder, files.sam_decoder, files.device), params);
}

}  // namespace i2a::perception
