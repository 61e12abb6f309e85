#include "i2a/perception/torch/models.h"

#include <torch/csrc/jit/ir/ir.h>
#include <torch/cuda.h>
#include <torch/script.h>

#include <fstream>
#include <map>
#include <mutex>
#include <optional>

#include "i2a/core/error.h"
#include "i2a/perception/torch/module.h"

namespace i2a::perception::torchscript {
namespace {

// the dtype codes TorchScript graphs carry for half and single precision
constexpr int64_t kHalfCode = 5, kFloatCode = 6;

void CheckDeviceHere(const std::string& device);

torch::Device DeviceOf(const std::string& name) {
  CheckDeviceHere(name);
  return name == "cuda" ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU);
}

torch::jit::Module LoadModule(const std::string& path, const std::string& what,
                              const torch::Device& device) {
  if (!std::ifstream(path)) throw InputError(what + " '" + path + "' cannot be read");
  try {
    return torch::jit::load(path, device);
  } catch (const c10::Error& e) {
    throw InputError(what + " '" + path + "' is not a TorchScript archive (" +
                     std::string(e.what_without_backtrace()).substr(0, 200) + ")");
  }
}

// an integer attribute stored as an int or as a one-element tensor (OpenAI's archives)
std::optional<int> IntAttribute(const torch::jit::Module& m, const std::string& name) {
  if (!m.hasattr(name)) return std::nullopt;
  c10::IValue v = m.attr(name);
  if (v.isInt()) return static_cast<int>(v.toInt());
  if (v.isTensor() && v.toTensor().numel() == 1) return static_cast<int>(v.toTensor().item<int64_t>());
  return std::nullopt;
}

// OpenAI's archives were traced on a GPU in half precision: their graphs name the "cuda" device
// and cast to half, which a CPU cannot run. As openai/CLIP's loader does, the device constants
// become the chosen device and the casts to half become casts to float.
void PatchGraph(torch::jit::Graph& graph, const torch::Device& device) {
  for (torch::jit::Node* node : torch::jit::findAllNodes(graph, c10::prim::Constant, true)) {
    if (!node->hasAttribute(c10::attr::value) ||
        node->kindOf(c10::attr::value) != torch::jit::AttributeKind::s) {
      continue;
    }
    if (node->output()->type()->kind() == c10::TypeKind::DeviceObjType &&
        node->s(c10::attr::value).rfind("cuda", 0) == 0) {
      node->s_(c10::attr::value, device.str());
    }
  }
  for (torch::jit::Node* node : torch::jit::findAllNodes(graph, c10::aten::to, true)) {
    for (size_t i : {1, 2}) {
      if (i >= node->inputs().size()) continue;
      torch::jit::Node* c = node->inputs()[i]->node();
      if (c->kind() == c10::prim::Constant && c->hasAttribute(c10::attr::value) &&
          c->kindOf(c10::attr::value) == torch::jit::AttributeKind::i &&
          c->i(c10::attr::value) == kHalfCode) {
        c->i_(c10::attr::value, kFloatCode);
      }
    }
  }
}

void PatchModule(torch::jit::Module& m, const torch::Device& device) {
  for (const torch::jit::Module& sub : m.modules()) {
    for (const torch::jit::Method& method : sub.get_methods()) PatchGraph(*method.graph(), device);
  }
  m.to(torch::kFloat);
}

torch::Tensor ToTensor(const ImageBatch& b, const torch::Device& device) {
  if (static_cast<size_t>(b.n) * b.channels * b.height * b.width != b.data.size()) {
    throw Error("image batch size does not match its shape");
  }
  return torch::from_blob(const_cast<float*>(b.data.data()), {b.n, b.channels, b.height, b.width},
                          torch::kFloat)
      .to(device);
}

std::vector<std::vector<float>> Rows(const torch::Tensor& t) {
  torch::Tensor c = t.to(torch::kCPU, torch::kFloat).contiguous();
  std::vector<std::vector<float>> out(c.size(0));
  for (int64_t i = 0; i < c.size(0); ++i) {
    const float* p = c[i].data_ptr<float>();
    out[i].assign(p, p + c.size(1));
  }
  return out;
}

// the 2-D [rows, any] tensor a method returned, or an InputError naming the method
torch::Tensor Matrix(const c10::IValue& v, int64_t rows, const std::string& what) {
  if (!v.isTensor() || v.toTensor().dim() != 2 || v.toTensor().size(0) != rows) {
    throw InputError(what + " must return one embedding row per input ([N, D])");
  }
  return v.toTensor();
}

// a model shared by every worker: calls only read the module, so they run concurrently
template <typename T>
class Cache {
 public:
  template <typename Make>
  std::shared_ptr<const T> Get(const std::string& key, Make make) {
    std::lock_guard lock(mutex_);
    auto it = models_.find(key);
    if (it != models_.end()) return it->second;
    std::shared_ptr<const T> m = make();
    models_[key] = m;
    return m;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const T>> models_;
};

class TorchClip : public ClipModel {
 public:
  TorchClip(const std::string& path, const torch::Device& device)
      : device_(device), module_(LoadModule(path, "--clip-model", device)) {
    for (const char* method : {"encode_image", "encode_text"}) {
      if (!module_.find_method(method)) {
        throw InputError("--clip-model '" + path + "' has no method " + method +
                         " (expected a CLIP TorchScript archive: OpenAI's, or one written by "
                         "scripts/export_open_clip.py)");
      }
    }
    PatchModule(module_, device_);
    module_.eval();
    std::optional<int> resolution = IntAttribute(module_, "input_resolution");
    if (!resolution || *resolution <= 0) {
      throw InputError("--clip-model '" + path + "' has no input_resolution attribute");
    }
    info_.input_resolution = *resolution;
    info_.context_length = IntAttribute(module_, "context_length").value_or(77);
    info_.vocab_size = IntAttribute(module_, "vocab_size").value_or(0);
    Probe(path);
  }

  const Info& info() const override { return info_; }

  std::vector<std::vector<float>> EncodeImages(const ImageBatch& images) const override {
    if (images.n == 0) return {};
    c10::InferenceMode guard;
    auto& m = const_cast<torch::jit::Module&>(module_);
    return Rows(Matrix(m.run_method("encode_image", ToTensor(images, device_)), images.n,
                       "encode_image"));
  }

  std::vector<std::vector<float>> EncodeTexts(
      const std::vector<std::vector<int64_t>>& tokens) const override {
    if (tokens.empty()) return {};
    c10::InferenceMode guard;
    torch::Tensor t = torch::zeros({static_cast<int64_t>(tokens.size()), info_.context_length},
                                   torch::kLong);
    for (size_t i = 0; i < tokens.size(); ++i) {
      for (size_t j = 0; j < tokens[i].size() && j < static_cast<size_t>(info_.context_length); ++j) {
        t[i][j] = tokens[i][j];
      }
    }
    auto& m = const_cast<torch::jit::Module&>(module_);
    return Rows(Matrix(m.run_method("encode_text", t.to(device_)),
                       static_cast<int64_t>(tokens.size()), "encode_text"));
  }

 private:
  // one image and one text through the model: both must give embeddings of one length
  void Probe(const std::string& path) {
    int r = info_.input_resolution;
    ImageBatch image{.n = 1, .height = r, .width = r,
                     .data = std::vector<float>(3 * static_cast<size_t>(r) * r, 0.f)};
    std::vector<int64_t> text(info_.context_length, 0);
    try {
      size_t image_dim = EncodeImages(image).at(0).size();
      size_t text_dim = EncodeTexts({text}).at(0).size();
      if (image_dim != text_dim || image_dim == 0) {
        throw InputError("encode_image gives embeddings of " + std::to_string(image_dim) +
                         " values and encode_text of " + std::to_string(text_dim));
      }
      info_.embed_dim = static_cast<int>(image_dim);
    } catch (const c10::Error& e) {
      throw InputError("--clip-model '" + path + "' does not take a [1, 3, " + std::to_string(r) +
                       ", " + std::to_string(r) + "] float image and a [1, " +
                       std::to_string(info_.context_length) + "] token tensor (" +
                       std::string(e.what_without_backtrace()).substr(0, 200) + ")");
    } catch (const InputError& e) {
      throw InputError("--clip-model '" + path + "': " + e.what());
    }
  }

  torch::Device device_;
  torch::jit::Module module_;
  Info info_;
};

class TorchEmbedding : public SamModel::Embedding {
 public:
  explicit TorchEmbedding(torch::Tensor t) : tensor(std::move(t)) {}
  torch::Tensor tensor;
};

// [prompts * per_prompt, h, w]
class TorchLowRes : public SamModel::LowResMasks {
 public:
  explicit TorchLowRes(torch::Tensor t) : planes(std::move(t)) {}
  torch::Tensor planes;
};

std::array<float, 3> Triple(const torch::jit::Module& m, const std::string& name,
                            const std::string& path) {
  if (!m.hasattr(name) || !m.attr(name).isTensor() || m.attr(name).toTensor().numel() != 3) {
    throw InputError("--sam-encoder '" + path + "' has no " + name +
                     " attribute of 3 values (expected a file written by scripts/export_sam.py)");
  }
  torch::Tensor t = m.attr(name).toTensor().to(torch::kCPU, torch::kFloat).contiguous();
  return {t[0].item<float>(), t[1].item<float>(), t[2].item<float>()};
}

class TorchSam : public SamModel {
 public:
  TorchSam(const std::string& encoder, const std::string& decoder, const torch::Device& device)
      : device_(device),
        encoder_(LoadModule(encoder, "--sam-encoder", device)),
        decoder_(LoadModule(decoder, "--sam-decoder", device)) {
    encoder_.eval();
    decoder_.eval();
    std::optional<int> size = IntAttribute(encoder_, "image_size");
    if (!size || *size <= 0 || !encoder_.hasattr("mask_threshold") ||
        !encoder_.attr("mask_threshold").isDouble()) {
      throw InputError("--sam-encoder '" + encoder +
                       "' has no image_size and mask_threshold attributes (expected a file "
                       "written by scripts/export_sam.py)");
    }
    info_.image_size = *size;
    info_.mask_threshold = static_cast<float>(encoder_.attr("mask_threshold").toDouble());
    info_.pixel_mean = Triple(encoder_, "pixel_mean", encoder);
    info_.pixel_std = Triple(encoder_, "pixel_std", encoder);
    Probe(encoder, decoder);
  }

  const Info& info() const override { return info_; }

  std::shared_ptr<const Embedding> Embed(const ImageBatch& image) const override {
    c10::InferenceMode guard;
    auto& m = const_cast<torch::jit::Module&>(encoder_);
    c10::IValue out = m.forward({ToTensor(image, device_)});
    if (!out.isTensor() || out.toTensor().dim() != 4 || out.toTensor().size(0) != 1) {
      throw InputError("the SAM encoder must return one embedding [1, C, H, W]");
    }
    return std::make_shared<TorchEmbedding>(out.toTensor());
  }

  Prediction Decode(const Embedding& embedding,
                    const std::vector<std::array<float, 2>>& points) const override {
    Prediction p;
    p.prompts = static_cast<int>(points.size());
    if (points.empty()) return p;
    c10::InferenceMode guard;
    int64_t n = static_cast<int64_t>(points.size());
    torch::Tensor coords = torch::empty({n, 1, 2}, torch::kFloat);
    for (int64_t i = 0; i < n; ++i) {
      coords[i][0][0] = points[i][0];
      coords[i][0][1] = points[i][1];
    }
    torch::Tensor labels = torch::ones({n, 1}, torch::kFloat);
    auto& m = const_cast<torch::jit::Module&>(decoder_);
    c10::IValue out = m.forward({static_cast<const TorchEmbedding&>(embedding).tensor,
                                 coords.to(device_), labels.to(device_)});
    auto [low, iou] = Outputs(out, n);
    torch::Tensor scores = iou.to(torch::kCPU, torch::kFloat).contiguous();
    p.per_prompt = static_cast<int>(low.size(1));
    p.iou.assign(scores.data_ptr<float>(), scores.data_ptr<float>() + scores.numel());
    p.masks = std::make_shared<TorchLowRes>(low.flatten(0, 1));
    return p;
  }

  Logits Upscale(const Prediction& prediction, const std::vector<int>& which, int input_rows,
                 int input_cols, int rows, int cols) const override {
    Logits out{.count = static_cast<int>(which.size()), .height = rows, .width = cols, .values = {}};
    if (which.empty()) return out;
    c10::InferenceMode guard;
    const torch::Tensor& all = static_cast<const TorchLowRes&>(*prediction.masks).planes;
    torch::Tensor index = torch::tensor(std::vector<int64_t>(which.begin(), which.end()));
    torch::Tensor masks = all.index_select(0, index.to(all.device())).unsqueeze(1);
    // SAM's postprocess_masks: up to the padded square, cut to the resized image, down to the
    // original size (bilinear, corners not aligned)
    auto bilinear = [](const torch::Tensor& t, int64_t h, int64_t w) {
      return at::upsample_bilinear2d(t, {h, w}, /*align_corners=*/false);
    };
    masks = bilinear(masks, info_.image_size, info_.image_size);
    masks = masks.index({torch::indexing::Slice(), torch::indexing::Slice(),
                         torch::indexing::Slice(0, input_rows),
                         torch::indexing::Slice(0, input_cols)});
    masks = bilinear(masks, rows, cols).to(torch::kCPU, torch::kFloat).contiguous();
    out.values.assign(masks.data_ptr<float>(), masks.data_ptr<float>() + masks.numel());
    return out;
  }

 private:
  static std::pair<torch::Tensor, torch::Tensor> Outputs(const c10::IValue& out, int64_t n) {
    if (out.isTuple() && out.toTupleRef().elements().size() >= 2) {
      const auto& e = out.toTupleRef().elements();
      if (e[0].isTensor() && e[1].isTensor()) {
        torch::Tensor masks = e[0].toTensor(), iou = e[1].toTensor();
        if (masks.dim() == 4 && masks.size(0) == n && iou.dim() == 2 && iou.size(0) == n &&
            iou.size(1) == masks.size(1)) {
          return {masks, iou};
        }
      }
    }
    throw InputError(
        "the SAM decoder must return (mask logits [B, M, h, w], predicted IoU [B, M]) for B "
        "prompts");
  }

  // an empty image encoded and one point decoded: the files must fit each other
  void Probe(const std::string& encoder, const std::string& decoder) {
    int s = info_.image_size;
    ImageBatch image{.n = 1, .height = s, .width = s,
                     .data = std::vector<float>(3 * static_cast<size_t>(s) * s, 0.f)};
    std::shared_ptr<const Embedding> e;
    try {
      e = Embed(image);
    } catch (const c10::Error& err) {
      throw InputError("--sam-encoder '" + encoder + "' does not take a [1, 3, " +
                       std::to_string(s) + ", " + std::to_string(s) + "] float image (" +
                       std::string(err.what_without_backtrace()).substr(0, 200) + ")");
    }
    try {
      Prediction p = Decode(*e, {{0.5f * s, 0.5f * s}});
      Upscale(p, {0}, s, s, 8, 8);
    } catch (const c10::Error& err) {
      throw InputError("--sam-decoder '" + decoder +
                       "' does not take the encoder's embedding, point coordinates [B, N, 2] and "
                       "labels [B, N] (" +
                       std::string(err.what_without_backtrace()).substr(0, 200) + ")");
    } catch (const InputError& err) {
      throw InputError("--sam-decoder '" + decoder + "': " + err.what());
    }
  }

  torch::Device device_;
  torch::jit::Module encoder_, decoder_;
  Info info_;
};

bool CudaAvailableHere() { return torch::cuda::is_available(); }

void CheckDeviceHere(const std::string& device) {
  if (device == "cpu") return;
  if (device != "cuda") throw InputError("unknown device '" + device + "'; accepted: cpu, cuda");
  if (!CudaAvailableHere()) {
    throw InputError(
        "--device cuda: this libtorch has no CUDA support or sees no GPU (Debian's libtorch-dev "
        "is CPU-only); use --device cpu");
  }
}

std::shared_ptr<const ClipModel> LoadClip(const std::string& path, const std::string& device) {
  static Cache<ClipModel> cache;
  torch::Device d = DeviceOf(device);
  return cache.Get(device + "\n" + path,
                   [&] { return std::make_shared<const TorchClip>(path, d); });
}

std::shared_ptr<const SamModel> LoadSam(const std::string& encoder, const std::string& decoder,
                                        const std::string& device) {
  static Cache<SamModel> cache;
  torch::Device d = DeviceOf(device);
  return cache.Get(device + "\n" + encoder + "\n" + decoder,
                   [&] { return std::make_shared<const TorchSam>(encoder, decoder, d); });
}

}  // namespace
}  // namespace i2a::perception::torchscript

extern "C" const i2a::perception::torchscript::ModuleTable* i2a_torch_models_v1() {
  namespace t = i2a::perception::torchscript;
  static const t::ModuleTable table{t::CheckDeviceHere, t::CudaAvailableHere, t::LoadClip,
                                    t::LoadSam};
  return &table;
}
