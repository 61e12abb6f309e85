#include "i2a/perception/clip_retriever.h"

#include <cmath>
#include <mutex>
#include <opencv2/core.hpp>
#include <unordered_map>

#include "i2a/core/error.h"
#include "i2a/perception/clip_tokenizer.h"
#include "i2a/perception/resample.h"
#include "i2a/perception/torch/models.h"

namespace i2a::perception {
namespace {

constexpr float kMean[3] = {0.48145466f, 0.4578275f, 0.40821073f};
constexpr float kStd[3] = {0.26862954f, 0.26130258f, 0.27577711f};
// the paper's softmax temperature and floor
constexpr double kLogitScale = 100, kFloor = 0.1;
// crops a retriever remembers before it forgets them all (an episode sees far fewer)
constexpr size_t kMaxCached = 4096;

using Embedding = std::vector<float>;

Embedding Normalised(Embedding e) {
  double norm = 0;
  for (float v : e) norm += static_cast<double>(v) * v;
  norm = std::sqrt(norm);
  if (norm > 0) {
    for (float& v : e) v = static_cast<float>(v / norm);
  }
  return e;
}

double Dot(const Embedding& a, const Embedding& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += static_cast<double>(a[i]) * b[i];
  return s;
}

class ClipRetriever : public Retriever {
 public:
  ClipRetriever(std::shared_ptr<const torchscript::ClipModel> model, ClipTokenizer tokenizer)
      : model_(std::move(model)), tokenizer_(std::move(tokenizer)) {}

  std::string name() const override { return "clip"; }
  bool reads_truth() const override { return false; }

  std::vector<double> Scores(const std::vector<Crop>& crops, const Query& query) const override {
    // one query at a time: the cache's pointers stay valid while it runs
    std::lock_guard lock(mutex_);
    std::vector<const Embedding*> embedded = EmbedCrops(crops);
    if (query.is_text()) {
      int context = model_->info().context_length;
      Embedding q = Normalised(model_->EncodeTexts({tokenizer_.Encode(query.text, context)}).at(0));
      return Floored(Softmax(embedded, q));
    }
    if (query.image->image.empty()) return std::vector<double>(crops.size(), 0.0);
    Image turned;
    cv::rotate(query.image->image, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
    std::vector<double> upright = Softmax(embedded, EmbedImage(query.image->image));
    std::vector<double> rotated = Softmax(embedded, EmbedImage(turned));
    for (size_t i = 0; i < upright.size(); ++i) upright[i] = (upright[i] + rotated[i]) / 2;
    return Floored(upright);
  }

 private:
  // each crop's normalised embedding (null for an empty crop), from the cache or the model;
  // the caller holds mutex_
  std::vector<const Embedding*> EmbedCrops(const std::vector<Crop>& crops) const {
    std::vector<std::string> keys, missing_keys;
    std::vector<const Image*> missing;
    for (const Crop& c : crops) {
      keys.push_back(c.image.empty() ? "" : ContentKey(c.image));
      if (!keys.back().empty() && !cache_.count(keys.back())) {
        missing.push_back(&c.image);
        missing_keys.push_back(keys.back());
      }
    }
    if (cache_.size() + missing.size() > kMaxCached) cache_.clear();
    std::vector<Embedding> fresh = EncodeImages(missing);
    for (size_t i = 0; i < fresh.size(); ++i) cache_[missing_keys[i]] = std::move(fresh[i]);
    std::vector<const Embedding*> out;
    for (const std::string& k : keys) out.push_back(k.empty() ? nullptr : &cache_.at(k));
    return out;
  }

  // a query image's normalised embedding; the caller holds mutex_
  Embedding EmbedImage(const Image& image) const {
    std::string key = ContentKey(image);
    auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
    return cache_[key] = EncodeImages({&image}).at(0);
  }

  std::vector<Embedding> EncodeImages(const std::vector<const Image*>& images) const {
    int r = model_->info().input_resolution;
    torchscript::ImageBatch batch{
        .n = static_cast<int>(images.size()), .height = r, .width = r, .data = {}};
    for (const Image* image : images) {
      std::vector<float> pixels = ClipPreprocess(*image, r);
      batch.data.insert(batch.data.end(), pixels.begin(), pixels.end());
    }
    std::vector<Embedding> out;
    for (Embedding& e : model_->EncodeImages(batch)) out.push_back(Normalised(std::move(e)));
    return out;
  }

  // softmax over the non-empty crops of 100 x cosine with the query
  static std::vector<double> Softmax(const std::vector<const Embedding*>& crops,
                                     const Embedding& query) {
    std::vector<double> logits(crops.size(), -INFINITY);
    double top = -INFINITY;
    for (size_t i = 0; i < crops.size(); ++i) {
      if (!crops[i]) continue;
      logits[i] = kLogitScale * Dot(*crops[i], query);
      top = std::max(top, logits[i]);
    }
    double sum = 0;
    for (double& l : logits) sum += (l = std::isinf(l) ? 0 : std::exp(l - top));
    for (double& l : logits) l = sum > 0 ? l / sum : 0;
    return logits;
  }

  static std::vector<double> Floored(std::vector<double> scores) {
    for (double& s : scores) s = s < kFloor ? 0 : s;
    return scores;
  }

  std::shared_ptr<const torchscript::ClipModel> model_;
  ClipTokenizer tokenizer_;
  mutable std::mutex mutex_;
  mutable std::unordered_map<std::string, Embedding> cache_;
};

}  // namespace

std::vector<float> ClipPreprocess(const Image& rgb, int resolution) {
  // torchvision's Resize(r): the shorter side becomes r, the longer keeps the aspect (truncated)
  bool wide = rgb.cols > rgb.rows;
  int shorter = wide ? rgb.rows : rgb.cols, longer = wide ? rgb.cols : rgb.rows;
  int scaled = static_cast<int>(static_cast<double>(resolution) * longer / shorter);
  cv::Size size = wide ? cv::Size(scaled, resolution) : cv::Size(resolution, scaled);
  Image resized = shorter == resolution ? rgb : ResizeLikePillow(rgb, size, PillowFilter::kBicubic);
  // CenterCrop(r): offsets rounded half to even, as Python's round
  int top = static_cast<int>(std::nearbyint((resized.rows - resolution) / 2.0));
  int left = static_cast<int>(std::nearbyint((resized.cols - resolution) / 2.0));
  std::vector<float> out(3 * static_cast<size_t>(resolution) * resolution);
  for (int r = 0; r < resolution; ++r) {
    for (int c = 0; c < resolution; ++c) {
      const cv::Vec3b& p = resized.at<cv::Vec3b>(top + r, left + c);
      for (int ch = 0; ch < 3; ++ch) {
        out[(static_cast<size_t>(ch) * resolution + r) * resolution + c] =
            (p[ch] / 255.f - kMean[ch]) / kStd[ch];
      }
    }
  }
  return out;
}

std::unique_ptr<Retriever> MakeClipRetriever(const ModelFiles& files) {
  if (files.clip_model.empty() || files.clip_vocab.empty()) {
    throw InputError("--retriever clip needs --clip-model FILE.pt and --clip-vocab FILE");
  }
  auto model = torchscript::ClipModel::Load(files.clip_model, files.device);
  ClipTokenizer tokenizer = ClipTokenizer::Load(files.clip_vocab);
  int expected = model->info().vocab_size;
  if (expected > 0 && expected != tokenizer.vocab_size()) {
    throw InputError("--clip-vocab '" + files.clip_vocab + "' gives " +
                     std::to_string(tokenizer.vocab_size()) + " token ids but --clip-model '" +
                     files.clip_model + "' has a vocabulary of " + std::to_string(expected));
  }
  return std::make_unique<ClipRetriever>(std::move(model), std::move(tokenizer));
}

}  // namespace i2a::perception
