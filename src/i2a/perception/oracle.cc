// The ground-truth backends: masks from the renderer's object ids, matches from object labels.
// They bound what perception can add to an episode, for the paper's ablations.
#include <algorithm>
#include <cctype>

#include <opencv2/core.hpp>

#include "i2a/assets/catalogue.h"
#include "i2a/assets/texture.h"
#include "i2a/perception/retriever.h"
#include "i2a/perception/segmenter.h"

namespace i2a::perception {
namespace {

class OracleSegmenter : public Segmenter {
 public:
  std::string name() const override { return "oracle"; }

  std::vector<Mask> Segment(const Frame& frame, const SegmentOptions&) const override {
    std::vector<Mask> masks = TruthMasks(frame);
    std::stable_sort(masks.begin(), masks.end(), [](const Mask& a, const Mask& b) {
      return cv::countNonZero(a) > cv::countNonZero(b);
    });
    return masks;
  }

  std::vector<Mask> SegmentAt(const Frame& frame, const std::vector<Point>& points,
                              const SegmentOptions&) const override {
    std::vector<Mask> masks;
    for (const Point& p : points) {
      bool inside = !frame.truth.empty() && p.row >= 0 && p.col >= 0 &&
                    p.row < frame.truth.rows && p.col < frame.truth.cols;
      int id = inside ? frame.truth.at<uint8_t>(p.row, p.col) : 0;
      masks.push_back(id ? Mask(frame.truth == id) : Mask::zeros(frame.rgb.size(), CV_8UC1));
    }
    return masks;
  }
};

// the words of a text, lower case, letters and digits only; "and" joins colours and says
// nothing about an object
std::vector<std::string> Words(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  auto flush = [&] {
    if (!word.empty() && word != "and") words.push_back(word);
    word.clear();
  };
  for (char ch : text) {
    unsigned char c = static_cast<unsigned char>(ch);
    if (std::isalnum(c)) {
      word += static_cast<char>(std::tolower(c));
    } else {
      flush();
    }
  }
  flush();
  return words;
}

// the share of the label's words the query says: 1 when it names the object in full
double LabelScore(const std::vector<std::string>& label, const std::vector<std::string>& query) {
  if (label.empty()) return 0;
  int said = 0;
  for (const std::string& w : label) {
    said += std::find(query.begin(), query.end(), w) != query.end();
  }
  return static_cast<double>(said) / label.size();
}

using Name = std::vector<std::string>;  // a catalogue name as Words() reads it

std::vector<Name> NamesAsWords(const std::vector<std::string>& names) {
  std::vector<Name> out;
  for (const std::string& n : names) out.push_back(Words(n));
  return out;
}

const std::vector<Name>& TextureNameWords() {
  static const std::vector<Name> names = NamesAsWords(assets::TextureNames());
  return names;
}

const std::vector<Name>& KindNameWords() {
  static const std::vector<Name> names = NamesAsWords(assets::KindNames());
  return names;
}

// the longest of `names` that `words` holds as a run of words; empty when it holds none
Name LongestNamed(const std::vector<std::string>& words, const std::vector<Name>& names) {
  Name best;
  for (const Name& n : names) {
    if (n.size() <= best.size()) continue;
    if (std::search(words.begin(), words.end(), n.begin(), n.end()) != words.end()) best = n;
  }
  return best;
}

// the longest of `names` that `words` begins with; empty when none
Name LongestPrefix(const std::vector<std::string>& words, const std::vector<Name>& names) {
  Name best;
  for (const Name& n : names) {
    if (n.size() > best.size() && n.size() <= words.size() &&
        std::equal(n.begin(), n.end(), words.begin())) {
      best = n;
    }
  }
  return best;
}

// A label is "texture kind" (tasks::Describe). A query naming a texture or a kind means exactly
// that one: "red" is not "red swirl", which word overlap alone would score alike. The score is
// the share of the named attributes the object has; a query naming neither falls back to the
// share of the label's words it says.
double TextScore(const std::string& label, const std::vector<std::string>& query) {
  std::vector<std::string> words = Words(label);
  Name texture = LongestNamed(query, TextureNameWords());
  Name kind = LongestNamed(query, KindNameWords());
  if (texture.empty() && kind.empty()) return LabelScore(words, query);
  Name label_texture = LongestPrefix(words, TextureNameWords());
  Name label_kind(words.begin() + label_texture.size(), words.end());
  int named = !texture.empty() + !kind.empty();
  int held = (!texture.empty() && texture == label_texture) + (!kind.empty() && kind == label_kind);
  return static_cast<double>(held) / named;
}

class OracleRetriever : public Retriever {
 public:
  std::string name() const override { return "oracle"; }

  std::vector<double> Scores(const std::vector<Crop>& crops, const Query& q) const override {
    std::vector<double> scores;
    std::vector<std::string> query = q.is_text() ? Words(q.text) : std::vector<std::string>{};
    for (const Crop& c : crops) {
      if (c.truth_label.empty()) {
        scores.push_back(0);
      } else if (!q.is_text()) {
        scores.push_back(c.truth_label == q.image->truth_label ? 1.0 : 0.0);
      } else {
        scores.push_back(TextScore(c.truth_label, query));
      }
    }
    return scores;
  }
};

}  // namespace

std::unique_ptr<Segmenter> MakeOracleSegmenter() { return std::make_unique<OracleSegmenter>(); }
std::unique_ptr<Retriever> MakeOracleRetriever() { return std::make_unique<OracleRetriever>(); }

}  // namespace i2a::perception
