#include "i2a/perception/features_retriever.h"

#include <algorithm>
#include <cmath>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>

#include "i2a/perception/descriptors.h"
#include "i2a/perception/text_query.h"

namespace i2a::perception {
namespace {

// views are 128 rows at scale 1
constexpr double kBaseRows = 128;
// texture logits are this times the colour similarity, plus the log pattern similarity
constexpr double kColourSharpness = 20;
// kind logits are minus the shape distance over this
constexpr double kShapeTemperature = 1;
// scores below these mean "cannot be this": an image that shares next to nothing with the
// query, a text whose every attribute is all but ruled out
constexpr double kImageFloor = 0.01, kTextFloor = 1e-4;

// how alike two crops look: colours, pattern and shape (sizes too: same cameras)
double ImageSimilarity(const Descriptor& a, const Descriptor& b) {
  if (a.empty || b.empty) return 0;
  double colour = ColourSimilarity(a.colour, b.colour);
  double s =
      colour * colour *
      std::sqrt(PatternSimilarity(a.pattern, b.pattern) * ShapeSimilarity(a.shape, b.shape, true));
  return s < kImageFloor ? 0 : s;
}

// how alike two crops' shapes are, for a query that shows a shape only (no texture to compare):
// by their outlines, which a texture's speckle holes, a pallet's slats or a pan's inner piece
// cut off by the segmenter leave alone, where a count of holes does not
double ShapeOnlySimilarity(const Descriptor& query, const Descriptor& d) {
  if (d.empty) return 0;
  double s = OutlineSimilarity(query.shape, d.shape);
  return s < kImageFloor ? 0 : s;
}

// A steeply tilted object seen from above is foreshortened, shows its sides, or is seen only in
// part where it leans against a bowl's wall: its outline is unlike the upright image and no crop
// scores. Its hues stay (lightness changes with the tilt's shading, hue and saturation do not):
// when no crop scores, the crop whose hues alone are clearly the query's is taken, and only
// when no other crop's hues come near (a look-alike is refused, not guessed between). It shows
// from a sixth of its upright area (its top foreshortened, or the part of it not merged with
// the wall it leans on) to three times it (with its side faces): a crop of another size is another
// object (a small block of a line's colours, when the line is out of sight).
constexpr double kTiltedHueFloor = 0.7, kTiltedHueMargin = 0.1;
constexpr double kTiltedMinArea = 0.15, kTiltedMaxArea = 3;

// the scores with the one crop whose hues clearly are the query's given the lowest score that
// still matches; unchanged when any crop scores, or when no crop's hues stand out
void MatchTiltedByHue(const Descriptor& query, const std::vector<Descriptor>& crops,
                      std::vector<double>& scores) {
  if (std::any_of(scores.begin(), scores.end(), [](double s) { return s > 0; })) return;
  int best = -1;
  double best_hue = 0, second_hue = 0;
  for (int i = 0; i < static_cast<int>(crops.size()); ++i) {
    if (crops[i].empty) continue;
    double area = crops[i].shape.area / query.shape.area;
    if (area < kTiltedMinArea || area > kTiltedMaxArea) continue;
    double hue = ChromaSimilarity(query.colour, crops[i].colour);
    if (hue > best_hue) {
      second_hue = best_hue;
      best_hue = hue;
      best = i;
    } else {
      second_hue = std::max(second_hue, hue);
    }
  }
  if (best >= 0 && best_hue >= kTiltedHueFloor && best_hue - second_hue >= kTiltedHueMargin) {
    scores[best] = kImageFloor;
  }
}

// the look of a texture nearest in size to an object of `area` pixels (scale 1)
const TextureLook& NearestLook(const TextureWord& t, double area) {
  // a footprint's side is about the square root of the area a solid shape covers
  double side = std::sqrt(area) * 1.2;
  const TextureLook* best = &t.looks.front();
  for (const TextureLook& look : t.looks) {
    if (std::abs(std::log(look.size / side)) < std::abs(std::log(best->size / side))) {
      best = &look;
    }
  }
  return *best;
}

// how strongly a crop's colours and pattern say it wears texture `t` (a softmax logit)
double TextureLogit(const Descriptor& d, const TextureWord& t) {
  const TextureLook& look = NearestLook(t, d.shape.area);
  return kColourSharpness * ColourSimilarity(d.colour, look.colour) +
         std::log(PatternSimilarity(d.pattern, look.pattern));
}

// the softmax share of the chosen entries among all logits
double Share(const std::vector<double>& logits, const std::vector<int>& chosen) {
  if (chosen.empty()) return 1;
  double top = *std::max_element(logits.begin(), logits.end());
  double all = 0, picked = 0;
  for (double l : logits) all += std::exp(l - top);
  for (int i : chosen) picked += std::exp(logits[i] - top);
  return picked / all;
}

// The process's descriptors of the crops it has described, by crop content. A crop is described
// for every query about its image (each CLIPRetrieval of a program scores every crop of the view
// again), and a prompt's template crops recur from episode to episode with the same pixels; a
// descriptor is a function of the crop's pixels, mask and scale alone, so a kept one is the same
// answer. Keyed by those bytes in full (no hash to collide); past kBytes the least recently used
// goes first.
class KeptDescriptors {
 public:
  static constexpr size_t kBytes = 4 << 20;

  Descriptor Find(const Crop& crop) {
    std::string key = ContentKey(crop.image) + ContentKey(crop.mask) + "@" +
                      std::to_string(crop.frame_size.height);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = index_.find(std::string_view(key));
      if (it != index_.end()) {
        entries_.splice(entries_.begin(), entries_, it->second);
        return it->second->descriptor;
      }
    }
    Descriptor d = Describe(crop);
    Add(std::move(key), d);
    return d;
  }

 private:
  struct Entry {
    std::string key;
    Descriptor descriptor;
    // its key and descriptor, and about what the list's and the index's nodes take
    size_t bytes() const { return key.size() + sizeof(Entry) + 64; }
  };

  void Add(std::string key, const Descriptor& d) {
    std::lock_guard<std::mutex> lock(mutex_);
    // another thread may have described the same crop meanwhile
    if (index_.count(std::string_view(key))) return;
    entries_.push_front({std::move(key), d});
    index_[std::string_view(entries_.front().key)] = entries_.begin();
    bytes_ += entries_.front().bytes();
    while (bytes_ > kBytes && entries_.size() > 1) {
      bytes_ -= entries_.back().bytes();
      index_.erase(std::string_view(entries_.back().key));
      entries_.pop_back();
    }
  }

  std::mutex mutex_;
  std::list<Entry> entries_;  // most recently used first
  // by the entries' own keys, which a list's node keeps in place
  std::unordered_map<std::string_view, std::list<Entry>::iterator> index_;
  size_t bytes_ = 0;
};

// the crop's descriptor, from the process's kept ones or described now (and kept)
Descriptor DescribeKept(const Crop& crop) {
  static auto* kept = new KeptDescriptors;  // never destroyed: threads may still describe
  return kept->Find(crop);
}

// Texts read against one vocabulary, each parsed once: a classification asks every name of the
// vocabulary at each call. At most kTexts are kept.
class ParsedTexts {
 public:
  static constexpr size_t kTexts = 1024;

  explicit ParsedTexts(const Vocabulary& v) : vocabulary_(v) {}

  TextQuery Get(const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = parsed_.find(text);
    if (it != parsed_.end()) return it->second;
    if (parsed_.size() >= kTexts) parsed_.clear();
    return parsed_[text] = ParseTextQuery(text, vocabulary_);
  }

 private:
  const Vocabulary& vocabulary_;
  std::mutex mutex_;
  std::unordered_map<std::string, TextQuery> parsed_;
};

// the readings for `v`: the process's own for the catalogue's vocabulary, which lives as long as
// the process (every episode's retriever reads with it), else the retriever's own
std::shared_ptr<ParsedTexts> ParsedTextsFor(const Vocabulary& v) {
  // never destroyed: threads may still read
  static auto* catalogue =
      new std::shared_ptr<ParsedTexts>(std::make_shared<ParsedTexts>(CatalogueVocabulary()));
  return &v == &CatalogueVocabulary() ? *catalogue : std::make_shared<ParsedTexts>(v);
}

class FeaturesRetriever : public Retriever {
 public:
  explicit FeaturesRetriever(const Vocabulary& v) : vocabulary_(v) {}
  std::string name() const override { return "features"; }
  bool reads_truth() const override { return false; }
  const Vocabulary& vocabulary() const override { return vocabulary_; }

  std::vector<double> Scores(const std::vector<Crop>& crops, const Query& query) const override {
    if (query.is_text()) return TextScores(crops, {query.text}).front();
    std::vector<Descriptor> described = DescribeAll(crops);
    std::vector<double> scores;
    Descriptor q = DescribeKept(*query.image);
    bool shape_only = ShowsShapeOnly(q);
    for (const Descriptor& d : described) {
      scores.push_back(shape_only ? ShapeOnlySimilarity(q, d) : ImageSimilarity(q, d));
    }
    // a shape-only query has no hues to go by
    if (!shape_only) MatchTiltedByHue(q, described, scores);
    return scores;
  }

  std::vector<std::vector<double>> TextScores(
      const std::vector<Crop>& crops, const std::vector<std::string>& texts) const override {
    std::vector<Described> described;
    described.reserve(crops.size());
    for (const Crop& c : crops) described.push_back({DescribeKept(c), {}, {}});
    std::vector<std::vector<double>> scores;
    for (const std::string& text : texts) {
      TextQuery q = parsed_->Get(text);
      if (q.Empty()) {
        throw NoMatch("'" + text + "' names no colour, texture or shape the retriever knows");
      }
      std::vector<double>& row = scores.emplace_back();
      for (Described& d : described) row.push_back(TextScore(d, q));
    }
    return scores;
  }

  std::vector<std::vector<double>> Similarity(const std::vector<Crop>& a,
                                              const std::vector<Crop>& b) const override {
    std::vector<Descriptor> da = DescribeAll(a), db = DescribeAll(b);
    std::vector<std::vector<double>> s(a.size(), std::vector<double>(b.size()));
    for (size_t i = 0; i < a.size(); ++i) {
      for (size_t j = 0; j < b.size(); ++j) s[i][j] = ImageSimilarity(da[i], db[j]);
    }
    return s;
  }

 private:
  static std::vector<Descriptor> DescribeAll(const std::vector<Crop>& crops) {
    std::vector<Descriptor> d;
    d.reserve(crops.size());
    for (const Crop& c : crops) d.push_back(DescribeKept(c));
    return d;
  }

  // a crop's descriptor with its logits over the vocabulary's textures and kinds, each list
  // computed when a query first needs it: they do not depend on the query
  struct Described {
    Descriptor d;
    std::vector<double> texture_logits, kind_logits;
  };

  double TextScore(Described& c, const TextQuery& q) const {
    const Descriptor& d = c.d;
    if (d.empty) return 0;
    double score = 1;
    if (!q.textures.empty()) {
      if (c.texture_logits.empty()) {
        for (const TextureWord& t : vocabulary_.textures) {
          c.texture_logits.push_back(TextureLogit(d, t));
        }
      }
      score *= Share(c.texture_logits, q.textures);
    }
    if (!q.kinds.empty()) {
      if (c.kind_logits.empty()) {
        for (const KindWord& k : vocabulary_.kinds) {
          double similarity = ShapeSimilarity(d.shape, k.shape, true);
          c.kind_logits.push_back(std::log(std::max(similarity, 1e-300)) / kShapeTemperature);
        }
      }
      score *= Share(c.kind_logits, q.kinds);
    }
    return score < kTextFloor ? 0 : score;
  }

  // whether an image shows an object without its texture (VIMA's neutral grey): its hues and
  // pattern are more like the untextured look than like any texture of the vocabulary. Hues
  // alone, because an untextured object is one colour in light and shade (a grey bowl's shaded
  // inside spans the greys of granite, but not its speckle)
  bool ShowsShapeOnly(const Descriptor& d) const {
    if (d.empty || vocabulary_.untextured.looks.empty()) return false;
    auto logit = [&d](const TextureWord& t) {
      const TextureLook& look = NearestLook(t, d.shape.area);
      return kColourSharpness * ChromaSimilarity(d.colour, look.colour) +
             std::log(PatternSimilarity(d.pattern, look.pattern));
    };
    double untextured = logit(vocabulary_.untextured);
    for (const TextureWord& t : vocabulary_.textures) {
      if (logit(t) >= untextured) return false;
    }
    return true;
  }

  const Vocabulary& vocabulary_;
  std::shared_ptr<ParsedTexts> parsed_ = ParsedTextsFor(vocabulary_);
};

}  // namespace

std::unique_ptr<Retriever> MakeFeaturesRetriever() {
  return MakeFeaturesRetriever(CatalogueVocabulary());
}

std::unique_ptr<Retriever> MakeFeaturesRetriever(const Vocabulary& vocabulary) {
  return std::make_unique<FeaturesRetriever>(vocabulary);
}

}  // namespace i2a::perception
