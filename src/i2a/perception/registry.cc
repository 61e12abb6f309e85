// Backends by name. The weight-backed ones (sam, clip) are compiled when libtorch is found
// (I2A_HAVE_TORCH); a build without it names them and says how to get them.
#include "i2a/core/error.h"
#include "i2a/perception/classic_segmenter.h"
#include "i2a/perception/features_retriever.h"
#include "i2a/perception/retriever.h"
#include "i2a/perception/segmenter.h"
#ifdef I2A_HAVE_TORCH
#include "i2a/perception/clip_retriever.h"
#include "i2a/perception/sam_segmenter.h"
#endif

namespace i2a::perception {
namespace {

std::string Joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

#ifndef I2A_HAVE_TORCH
[[noreturn]] void NoTorch(const std::string& name) {
  throw InputError("'" + name +
                   "' needs libtorch, which this build was made without: install libtorch-dev "
                   "(scripts/install-deps.sh) and build again");
}
#endif

// model files given to a backend that reads none are a mistake worth saying, not ignoring
void RefuseUnusedFiles(bool used, const std::string& a, const std::string& b,
                       const std::string& options, const std::string& backend) {
  if (!used && (!a.empty() || !b.empty())) {
    throw InputError(options + " are for " + backend + " only");
  }
}

}  // namespace

std::vector<std::string> SegmenterNames() { return {"classic", "oracle", "sam"}; }
std::vector<std::string> RetrieverNames() { return {"features", "oracle", "clip"}; }

std::unique_ptr<Segmenter> MakeSegmenter(const std::string& name, const ModelFiles& files) {
  RefuseUnusedFiles(name == "sam", files.sam_encoder, files.sam_decoder,
                    "--sam-encoder and --sam-decoder", "--segmenter sam");
  if (name == "classic") return MakeClassicSegmenter();
  if (name == "oracle") return MakeOracleSegmenter();
#ifdef I2A_HAVE_TORCH
  if (name == "sam") return MakeSamSegmenter(files);
#else
  if (name == "sam") NoTorch(name);
#endif
  throw InputError("unknown segmenter '" + name + "'; accepted: " + Joined(SegmenterNames()));
}

std::unique_ptr<Retriever> MakeRetriever(const std::string& name, const ModelFiles& files,
                                         const std::string& vocabulary) {
  RefuseUnusedFiles(name == "clip", files.clip_model, files.clip_vocab,
                    "--clip-model and --clip-vocab", "--retriever clip");
  const Vocabulary& known = NamedVocabulary(vocabulary);
  if (name == "features") return MakeFeaturesRetriever(known);
  // the other backends do not score against a vocabulary's looks: restricting one is refused
  if (vocabulary != "all" && (name == "oracle" || name == "clip")) {
    throw InputError("--retriever-vocabulary " + vocabulary + " is for --retriever features only");
  }
  if (name == "oracle") return MakeOracleRetriever();
#ifdef I2A_HAVE_TORCH
  if (name == "clip") return MakeClipRetriever(files);
#else
  if (name == "clip") NoTorch(name);
#endif
  throw InputError("unknown retriever '" + name + "'; accepted: " + Joined(RetrieverNames()));
}

}  // namespace i2a::perception
