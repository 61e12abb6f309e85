// Backends by name.
#include "i2a/core/error.h"
#include "i2a/perception/classic_segmenter.h"
#include "i2a/perception/features_retriever.h"
#include "i2a/perception/retriever.h"
#include "i2a/perception/segmenter.h"

namespace i2a::perception {
namespace {

std::string Joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

std::vector<std::string> SegmenterNames() { return {"classic", "oracle"}; }
std::vector<std::string> RetrieverNames() { return {"features", "oracle"}; }

std::unique_ptr<Segmenter> MakeSegmenter(const std::string& name) {
  if (name == "classic") return MakeClassicSegmenter();
  if (name == "oracle") return MakeOracleSegmenter();
  throw InputError("unknown segmenter '" + name + "'; accepted: " + Joined(SegmenterNames()));
}

std::unique_ptr<Retriever> MakeRetriever(const std::string& name) {
  if (name == "features") return MakeFeaturesRetriever();
  if (name == "oracle") return MakeOracleRetriever();
  throw InputError("unknown retriever '" + name + "'; accepted: " + Joined(RetrieverNames()));
}

}  // namespace i2a::perception
