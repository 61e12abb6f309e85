// The sam and clip backends against reference.py's Python transcriptions of openai/CLIP and
// segment_anything, on tiny random models the script builds (their outputs mean nothing; only
// their agreement does).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "i2a/core/error.h"
#include "i2a/core/image.h"
#include "i2a/core/json.h"
#include "i2a/perception/clip_retriever.h"
#include "i2a/perception/clip_tokenizer.h"
#include "i2a/perception/mask_generator.h"
#include "i2a/perception/retriever.h"
#include "i2a/perception/sam_segmenter.h"
#include "i2a/perception/segmenter.h"
#include "i2a/perception/torch/models.h"
#include "i2a/perception/torch/module.h"

namespace i2a::perception {
namespace {

namespace fs = std::filesystem;

constexpr double kTolerance = 1e-4;

// within 1e-4, relative beyond 1 (a float's step at 1000 is 6e-5)
double Tolerance(double want) { return kTolerance * std::max(1.0, std::abs(want)); }

class TorchBackends : public ::testing::Test {
 protected:
  // the reference data, made once (ctest's fixture makes it before the tests; a test binary run
  // alone makes it itself)
  static void SetUpTestSuite() {
    if (!fs::exists(Path("done"))) {
      std::string command = std::string(I2A_SYSTEM_PYTHON) + " " + I2A_TORCH_REFERENCE + " " +
                            I2A_TORCH_REFERENCE_DIR + " > /dev/null";
      ASSERT_EQ(std::system(command.c_str()), 0) << command;
    }
    std::ifstream in(Path("reference.json"));
    reference_ = new Json(Json::parse(in));
  }
  static void TearDownTestSuite() {
    delete reference_;
    reference_ = nullptr;
  }

  static std::string Path(const std::string& name) {
    return (fs::path(I2A_TORCH_REFERENCE_DIR) / name).string();
  }
  static const Json& Ref() { return *reference_; }

  static std::vector<float> Floats(const std::string& name) {
    std::ifstream in(Path(name), std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
    std::vector<float> out(bytes.size() / sizeof(float));
    std::memcpy(out.data(), bytes.data(), out.size() * sizeof(float));
    return out;
  }
  // `count` masks of rows x cols, stored as 0/1 bytes
  static std::vector<Mask> Masks(const std::string& name, int count, int rows, int cols) {
    std::ifstream in(Path(name), std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(bytes.size(), static_cast<size_t>(count) * rows * cols) << name;
    std::vector<Mask> out;
    for (int i = 0; i < count; ++i) {
      Mask m(rows, cols, CV_8UC1);
      for (int p = 0; p < rows * cols; ++p) m.data[p] = bytes[i * rows * cols + p] ? 255 : 0;
      out.push_back(m);
    }
    return out;
  }
  static Image Rgb(const std::string& name) { return ReadImage(Path(name)); }
  static ModelFiles Files() {
    return {.clip_model = Path("clip.pt"),
            .clip_vocab = Path("vocab.txt.gz"),
            .sam_encoder = Path("sam_encoder.pt"),
            .sam_decoder = Path("sam_decoder.pt"),
            .device = "cpu"};
  }
  static std::vector<Crop> Crops() {
    std::vector<Crop> crops;
    for (int i = 0; i < Ref()["clip"]["crops"].get<int>(); ++i) {
      Crop c;
      c.image = Rgb("crop" + std::to_string(i) + ".png");
      crops.push_back(c);
    }
    return crops;
  }
  static MaskGeneratorParams Params(const Json& j) {
    MaskGeneratorParams p;
    p.points_per_side = j.value("points_per_side", p.points_per_side);
    p.points_per_batch = j.value("points_per_batch", p.points_per_batch);
    p.pred_iou_thresh = j["pred_iou_thresh"].get<float>();
    p.stability_score_thresh = j["stability_score_thresh"].get<float>();
    p.stability_score_offset = j["stability_score_offset"].get<float>();
    p.box_nms_thresh = j["box_nms_thresh"].get<float>();
    p.min_mask_region_area = j["min_mask_region_area"].get<int>();
    return p;
  }
  static void ExpectSameMasks(const std::vector<Mask>& got, const std::vector<Mask>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(cv::countNonZero(got[i] != want[i]), 0) << "mask " << i;
    }
  }

  static Json* reference_;
};

Json* TorchBackends::reference_ = nullptr;

std::string ExpectInputError(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST_F(TorchBackends, TokenizerGivesClipIdsForUnicodePunctuationAndLongText) {
  ClipTokenizer plain = ClipTokenizer::Load(Path("vocab.txt"));
  ClipTokenizer gz = ClipTokenizer::Load(Path("vocab.txt.gz"));
  EXPECT_EQ(gz.vocab_size(), Ref()["tokenizer"]["vocab_size"].get<int>());
  EXPECT_EQ(plain.vocab_size(), gz.vocab_size());
  for (const Json& c : Ref()["tokenizer"]["cases"]) {
    std::string text = c["text"].get<std::string>();
    EXPECT_EQ(gz.Encode(text, 77), c["ids"].get<std::vector<int64_t>>()) << text;
    EXPECT_EQ(plain.Encode(text, 77), gz.Encode(text, 77)) << text;
  }
  // the longest text does not fit: cut to the context, ending on <|endoftext|>
  std::vector<int64_t> cut = gz.Encode(Ref()["tokenizer"]["cases"].back()["text"], 77);
  EXPECT_EQ(cut.back(), gz.vocab_size() - 1);
}

TEST_F(TorchBackends, ClipPreprocessingMatchesPillowAndTorchvision) {
  std::vector<float> want = Floats("crop0_preprocessed.bin");
  std::vector<float> got = ClipPreprocess(Rgb("crop0.png"), 32);
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) ASSERT_NEAR(got[i], want[i], 1e-5) << i;
}

// each crop's embedding by the archive at `path`, against the reference's `key`
void ExpectEmbeddings(const std::string& path, const Json& want, const std::vector<Crop>& crops) {
  auto model = torchscript::ClipModel::Load(path, "cpu");
  torchscript::ImageBatch batch{.n = 0, .height = 32, .width = 32, .data = {}};
  for (const Crop& c : crops) {
    std::vector<float> p = ClipPreprocess(c.image, 32);
    batch.data.insert(batch.data.end(), p.begin(), p.end());
    ++batch.n;
  }
  std::vector<std::vector<float>> got = model->EncodeImages(batch);
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].size(), want[i].size());
    for (size_t j = 0; j < got[i].size(); ++j) {
      EXPECT_NEAR(got[i][j], want[i][j].get<float>(), kTolerance) << path;
    }
  }
}

TEST_F(TorchBackends, ClipEmbeddingsMatchTheReference) {
  // the archive casts images to half, as OpenAI's do: it runs only once the cast is patched
  auto model = torchscript::ClipModel::Load(Path("clip.pt"), "cpu");
  EXPECT_EQ(model->info().input_resolution, 32);
  EXPECT_EQ(model->info().context_length, 77);
  EXPECT_EQ(model->info().vocab_size, Ref()["clip"]["vocab_size"].get<int>());
  EXPECT_EQ(model->info().embed_dim, 16);
  ExpectEmbeddings(Path("clip.pt"), Ref()["clip"]["embeddings"], Crops());
  // one load per process: the same model again
  EXPECT_EQ(model.get(), torchscript::ClipModel::Load(Path("clip.pt"), "cpu").get());
  // a model through scripts/export_open_clip.py (its attributes are tensors)
  auto open = torchscript::ClipModel::Load(Path("clip_open.pt"), "cpu");
  EXPECT_EQ(open->info().vocab_size, Ref()["clip"]["vocab_size"].get<int>());
  ExpectEmbeddings(Path("clip_open.pt"), Ref()["clip"]["open_embeddings"], Crops());
}

TEST_F(TorchBackends, ClipScoresTextAndImageQueriesAsThePaper) {
  auto retriever = MakeRetriever("clip", Files());
  std::vector<Crop> crops = Crops();
  for (const Json& q : Ref()["clip"]["text_queries"]) {
    std::vector<double> got = retriever->Scores(crops, Query::Text(q["text"].get<std::string>()));
    std::vector<double> want = q["scores"].get<std::vector<double>>();
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], kTolerance) << q["text"];
  }
  const Crop& query = crops[Ref()["clip"]["image_query"].get<int>()];
  std::vector<double> got = retriever->Scores(crops, Query::Image(query));
  std::vector<double> want = Ref()["clip"]["image_scores"].get<std::vector<double>>();
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], kTolerance) << i;
  // cached embeddings give the same scores
  EXPECT_EQ(retriever->Scores(crops, Query::Image(query)), got);
  // an empty crop scores 0 and takes no share
  std::vector<Crop> with_empty = crops;
  with_empty.insert(with_empty.begin(), Crop{});
  std::vector<double> shifted = retriever->Scores(with_empty, Query::Image(query));
  EXPECT_EQ(shifted[0], 0);
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(shifted[i + 1], got[i], 1e-12);
}

TEST_F(TorchBackends, SamPointPromptsMatchTheReference) {
  const Json& s = Ref()["sam"];
  int rows = s["image_rows"], cols = s["image_cols"];
  auto model = torchscript::SamModel::Load(Path("sam_encoder.pt"), Path("sam_decoder.pt"), "cpu");
  EXPECT_EQ(model->info().image_size, 64);
  // the preprocessed input, and the logits decoded from it
  std::vector<float> input = Floats("sam_input.bin");
  Image image = Rgb("sam_image.png");
  torchscript::ImageBatch mine = SamPreprocess(image, model->info());
  ASSERT_EQ(mine.data.size(), input.size());
  for (size_t i = 0; i < input.size(); ++i) ASSERT_NEAR(mine.data[i], input[i], 1e-5) << i;
  std::vector<std::array<float, 2>> points;
  std::vector<Point> clicks;
  int input_rows = s["input_size"][0], input_cols = s["input_size"][1];
  for (const Json& c : s["clicks"]) {
    clicks.push_back({.row = c[0], .col = c[1]});
    points.push_back({static_cast<float>(c[1].get<int>() * static_cast<double>(input_cols) / cols),
                      static_cast<float>(c[0].get<int>() * static_cast<double>(input_rows) / rows)});
  }
  std::vector<float> want = Floats("sam_point_logits.bin");
  // every mask of every prompt, upscaled to the image
  auto all_logits = [&](const torchscript::SamModel& m) {
    torchscript::SamModel::Prediction p = m.Decode(*m.Embed(mine), points);
    std::vector<int> every(p.prompts * p.per_prompt);
    std::iota(every.begin(), every.end(), 0);
    return std::pair(p.iou, m.Upscale(p, every, input_rows, input_cols, rows, cols).values);
  };
  auto [iou, logits] = all_logits(*model);
  ASSERT_EQ(logits.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) ASSERT_NEAR(logits[i], want[i], Tolerance(want[i])) << i;
  // the export script's other form of the decoder, one prompt at a time, gives the same
  auto looped = torchscript::SamModel::Load(Path("sam_encoder.pt"), Path("sam_decoder_loop.pt"), "cpu");
  auto [looped_iou, looped_logits] = all_logits(*looped);
  ASSERT_EQ(looped_logits.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    ASSERT_NEAR(looped_logits[i], want[i], Tolerance(want[i])) << i;
  }
  for (size_t i = 0; i < iou.size(); ++i) EXPECT_NEAR(looped_iou[i], iou[i], kTolerance);
  // through the segmenter: the best of SAM's three masks for each click
  auto seg = MakeSegmenter("sam", Files());
  Frame frame{.rgb = image, .truth = {}, .labels = {}};
  std::vector<Mask> got = seg->SegmentAt(frame, clicks, {.preprocess = false, .postprocess = false});
  ExpectSameMasks(got, Masks("sam_point_masks.bin", static_cast<int>(clicks.size()), rows, cols));
}

TEST_F(TorchBackends, SamAutomaticMasksMatchTheReference) {
  const Json& s = Ref()["sam"];
  int rows = s["image_rows"], cols = s["image_cols"];
  auto seg = MakeSamSegmenter(Files(), Params(s["amg_params"]));
  Frame frame{.rgb = Rgb("sam_image.png"), .truth = {}, .labels = {}};
  std::vector<Mask> got = seg->Segment(frame, {.preprocess = false, .postprocess = false});
  EXPECT_GT(got.size(), 0u);
  ExpectSameMasks(got, Masks("sam_amg_masks.bin", s["amg_masks"], rows, cols));
}

TEST_F(TorchBackends, MaskSelectionMatchesSamOnFixedLogits) {
  const Json& f = Ref()["sam"]["fixed"];
  int n = f["n"], rows = f["rows"], cols = f["cols"];
  std::vector<float> logits = Floats("amg_logits.bin");
  std::vector<float> iou = Floats("amg_iou.bin");
  std::vector<cv::Mat1f> planes;
  for (int i = 0; i < n; ++i) {
    planes.push_back(cv::Mat1f(rows, cols, logits.data() + static_cast<size_t>(i) * rows * cols));
  }
  MaskGeneratorParams params = Params(f["params"]);
  std::vector<MaskCandidate> candidates = FilterCandidates(planes, iou, 0, params);
  std::vector<Mask> got = SelectMasks(std::move(candidates), params);
  ExpectSameMasks(got, Masks("amg_masks.bin", f["kept"], rows, cols));
  EXPECT_LT(got.size(), static_cast<size_t>(n));  // some did not pass
}

TEST_F(TorchBackends, BadFilesAndDevicesAreClearErrors) {
  ModelFiles f = Files();
  f.clip_model = Path("missing.pt");
  EXPECT_NE(ExpectInputError([&] { MakeRetriever("clip", f); }).find("cannot be read"),
            std::string::npos);
  f.clip_model = Path("not_torchscript.pt");
  EXPECT_NE(ExpectInputError([&] { MakeRetriever("clip", f); }).find("not a TorchScript"),
            std::string::npos);
  f.clip_model = Path("sam_decoder.pt");
  EXPECT_NE(ExpectInputError([&] { MakeRetriever("clip", f); }).find("encode_image"),
            std::string::npos);
  f.clip_model = Path("clip_wrong_vocab.pt");
  EXPECT_NE(ExpectInputError([&] { MakeRetriever("clip", f); }).find("vocabulary of"),
            std::string::npos);
  f = Files();
  f.clip_vocab = Path("not_merges.txt");
  EXPECT_NE(ExpectInputError([&] { MakeRetriever("clip", f); }).find("not a CLIP merges file"),
            std::string::npos);
  f = Files();
  f.sam_encoder = Path("sam_encoder_bare.pt");
  EXPECT_NE(ExpectInputError([&] { MakeSegmenter("sam", f); }).find("image_size"),
            std::string::npos);
  f = Files();
  f.sam_decoder = Path("clip.pt");
  EXPECT_NE(ExpectInputError([&] { MakeSegmenter("sam", f); }).find("--sam-decoder"),
            std::string::npos);
  f = Files();
  f.sam_decoder = "";
  EXPECT_NE(ExpectInputError([&] { MakeSegmenter("sam", f); }).find("needs --sam-encoder"),
            std::string::npos);
  EXPECT_NE(ExpectInputError([&] { MakeRetriever("features", Files()); }).find("--retriever clip"),
            std::string::npos);
  EXPECT_NE(ExpectInputError([&] { MakeSegmenter("classic", Files()); }).find("--segmenter sam"),
            std::string::npos);
  f = Files();
  f.device = "tpu";
  EXPECT_NE(ExpectInputError([&] { MakeSegmenter("sam", f); }).find("accepted: cpu, cuda"),
            std::string::npos);
  if (!torchscript::CudaAvailable()) {
    f.device = "cuda";
    EXPECT_NE(ExpectInputError([&] { MakeRetriever("clip", f); }).find("--device cuda"),
              std::string::npos);
  }
}

// whether the process has libtorch mapped (/proc/self/maps lists every mapped file)
bool LibtorchMapped() {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    if (line.find("libtorch_cpu") != std::string::npos) return true;
  }
  return false;
}

// the classic backends leave libtorch unmapped; the first model loaded opens the module
TEST_F(TorchBackends, LibtorchIsMappedOnlyOnceAModelIsLoaded) {
  if (!LibtorchMapped()) {
    MakeSegmenter("classic");
    MakeRetriever("features");
    EXPECT_FALSE(LibtorchMapped());
  }
  MakeRetriever("clip", Files());
  EXPECT_TRUE(LibtorchMapped());
}

TEST_F(TorchBackends, AMissingModuleIsAClearError) {
  std::string missing = Path("no_such_module.so");
  std::string what = ExpectInputError([&] { torchscript::LoadModule(missing); });
  EXPECT_NE(what.find("the sam and clip backends need the libtorch module '" + missing + "'"),
            std::string::npos);
  std::string not_module = ExpectInputError([&] { torchscript::LoadModule("libz.so.1"); });
  EXPECT_NE(not_module.find("is not the libtorch module"), std::string::npos);
  EXPECT_NE(torchscript::ModulePath().find("libi2a_torch_models.so"), std::string::npos);
}

}  // namespace
}  // namespace i2a::perception
