// Retrievers: how well each crop matches a query (the paper's CLIP), for a text query ("the red
// heart", "the letter R") or an image query (a prompt template or a crop of another image).
// Backends sit behind one interface and are picked by name:
//   "features"  colour, pattern and shape descriptors (the default)
//   "oracle"    the ground-truth labels, for ablations
//   "clip"      CLIP in TorchScript (clip_retriever.h), when built with libtorch
//
// The features retriever knows the textures and shapes of a vocabulary (vocabulary.h): every one
// of the catalogue's ("all"), or only L1 and L2's ("l1l2", the ablation of L3's novelty).
//
//   auto r = perception::MakeRetriever("oracle");
//   int i = perception::Retrieve(*r, crops, perception::Query::Text("red heart"), {taken});
//   auto trained = perception::MakeRetriever("features", {}, "l1l2");
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "i2a/perception/frame.h"
#include "i2a/perception/model_files.h"
#include "i2a/perception/vocabulary.h"

namespace i2a::perception {

struct Query {
  std::string text;             // a description, when the query is words
  const Crop* image = nullptr;  // a crop, when the query is an image (not owned)
  static Query Text(std::string t) { return {std::move(t), nullptr}; }
  static Query Image(const Crop& c) { return {"", &c}; }
  bool is_text() const { return image == nullptr; }
};

class Retriever {
 public:
  virtual ~Retriever() = default;
  virtual std::string name() const = 0;
  // a score per crop in [0, 1], higher is a better match; 0 means "cannot be this"
  virtual std::vector<double> Scores(const std::vector<Crop>& crops, const Query& query) const = 0;
  // Scores for many text queries of the same crops (rows texts, columns crops), as Scores gives
  // them one by one: a backend may describe the crops once for all of them
  virtual std::vector<std::vector<double>> TextScores(const std::vector<Crop>& crops,
                                                      const std::vector<std::string>& texts) const;
  // similarity of every crop of `a` to every crop of `b` (rows a, columns b), in [0, 1]
  virtual std::vector<std::vector<double>> Similarity(const std::vector<Crop>& a,
                                                      const std::vector<Crop>& b) const;
  // the texture and kind names it knows, among which CLIPClassify and the description of a
  // scene choose; the catalogue's unless it was built with fewer
  virtual const Vocabulary& vocabulary() const { return CatalogueVocabulary(); }
  // whether it reads the ground truth of a frame's crops (Crop::truth_label): an oracle does,
  // and a caller may leave the frame's truth out for a backend that does not
  virtual bool reads_truth() const { return true; }
};

// "features", "oracle" or "clip" (which loads `files`), the features retriever knowing the
// vocabulary named `vocabulary` (NamedVocabulary: "all" or "l1l2"); throws InputError listing
// the names otherwise, saying what is wrong with the files, or that a vocabulary other than
// "all" is for the features retriever only
std::unique_ptr<Retriever> MakeRetriever(const std::string& name, const ModelFiles& files = {},
                                         const std::string& vocabulary = "all");
std::vector<std::string> RetrieverNames();
std::unique_ptr<Retriever> MakeOracleRetriever();

// Why a retrieval found nothing; the API turns it into the program's error.
class NoMatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// the index of the best-scoring crop that is not in `excluded`; throws NoMatch when every
// remaining crop scores 0 (nothing fits) or there is none
int Retrieve(const Retriever& retriever, const std::vector<Crop>& crops, const Query& query,
             const std::vector<int>& excluded = {});
// the same choice among scores already computed (one per crop)
int BestMatch(const std::vector<double>& scores, const Query& query,
              const std::vector<int>& excluded = {});

}  // namespace i2a::perception
