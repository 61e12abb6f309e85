#include "i2a/perception/presence.h"

#include <algorithm>
#include <cctype>
#include <numeric>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "i2a/assets/catalogue.h"
#include "i2a/perception/text_query.h"
#include "i2a/perception/vocabulary.h"

namespace i2a::perception {
namespace {

// how many of a crop's best-scoring textures and kinds the words may agree with: a small or
// thin object's texture and shape are often its second or third best names
constexpr size_t kCandidateTextures = 10, kCandidateKinds = 4;
// how many of its best textures may only share a colour with the words
constexpr size_t kColourOnlyTextures = 3;
// crops this close (pixels) touch
constexpr int kTouchPixels = 2;
// the brightness (of the brightest channel) a crop's lit pixels have: the share of its pixels
// at or below it
constexpr double kLitQuantile = 0.95;
// pixels darker than this (of 255) are black, not shaded colour, and are left alone
constexpr int kBlack = 12;

bool Has(const std::vector<int>& indices, int i) {
  return std::find(indices.begin(), indices.end(), i) != indices.end();
}

// the brightness most lit pixels of the crop reach (of the brightest channel)
int LitLevel(const Crop& crop) {
  std::vector<int> levels;
  for (int r = 0; r < crop.mask.rows; ++r) {
    for (int c = 0; c < crop.mask.cols; ++c) {
      if (!crop.mask.at<uint8_t>(r, c)) continue;
      const cv::Vec3b& p = crop.image.at<cv::Vec3b>(r, c);
      levels.push_back(std::max({p[0], p[1], p[2]}));
    }
  }
  if (levels.empty()) return 0;
  auto at = levels.begin() + static_cast<std::ptrdiff_t>(kLitQuantile * (levels.size() - 1));
  std::nth_element(levels.begin(), at, levels.end());
  return *at;
}

// the crop with its shading taken out: every pixel brightened to the lit pixels' level, hue and
// saturation kept. A bowl's inside faces away from the light; its texture's colours are there,
// darker, and a classifier of lit textures does not know them.
Crop Unshaded(const Crop& crop) {
  Crop out = crop;
  out.image = crop.image.clone();
  int lit = LitLevel(crop);
  for (int r = 0; r < out.mask.rows; ++r) {
    for (int c = 0; c < out.mask.cols; ++c) {
      if (!out.mask.at<uint8_t>(r, c)) continue;
      cv::Vec3b& p = out.image.at<cv::Vec3b>(r, c);
      int level = std::max({p[0], p[1], p[2]});
      if (level < kBlack || level >= lit) continue;
      for (int k = 0; k < 3; ++k) p[k] = cv::saturate_cast<uint8_t>(p[k] * lit / level);
    }
  }
  return out;
}

// "the purple star" as "purple star", for a message that quotes what the words describe
std::string WithoutArticle(const std::string& text) {
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (std::string article : {"the ", "a ", "an "}) {
    if (lower.size() > article.size() && lower.rfind(article, 0) == 0) {
      return text.substr(article.size());
    }
  }
  return text;
}

// what a candidate object looks like to the classifier: its best textures as seen and with its
// shading taken out, and its best kinds, each best first
struct Looks {
  std::vector<int> textures, unshaded, kinds;
};

std::vector<Looks> Classify(const Retriever& retriever, const std::vector<Crop>& crops,
                            bool textures, bool kinds) {
  std::vector<Looks> looks(crops.size(), {{0}, {0}, {0}});
  if (crops.empty()) return looks;
  if (textures) {
    std::vector<Crop> without_shade;
    for (const Crop& c : crops) without_shade.push_back(Unshaded(c));
    std::vector<std::string> names = TextureNames(retriever.vocabulary());
    std::vector<std::vector<int>> seen = RankNames(retriever, crops, names, kCandidateTextures),
                                  unshaded = RankNames(retriever, without_shade, names,
                                                       kCandidateTextures);
    for (size_t i = 0; i < crops.size(); ++i) {
      looks[i].textures = seen[i];
      looks[i].unshaded = unshaded[i];
    }
  }
  if (kinds) {
    std::vector<std::vector<int>> best =
        RankNames(retriever, crops, KindNames(retriever.vocabulary()), kCandidateKinds);
    for (size_t i = 0; i < crops.size(); ++i) looks[i].kinds = best[i];
  }
  return looks;
}

bool IsBase(const Vocabulary& v, int kind) {
  return assets::FindKind(v.kinds[kind].name).base_type != assets::BaseType::kNone;
}

// whether a texture among the candidate's best agrees with every colour and pattern word, or one
// among its very best shares a colour with them (a small object's pattern is blurred: a red and
// blue polka dot block looks red and purple); as seen, or with its shading taken out
bool TextureMayBe(const TextQuery& q, const Vocabulary& v, const Looks& l) {
  for (const std::vector<int>* seen : {&l.textures, &l.unshaded}) {
    for (size_t i = 0; i < seen->size(); ++i) {
      int t = (*seen)[i];
      if (TextureAgrees(q, v, t) || (i < kColourOnlyTextures && SharesAColour(q, v, t))) {
        return true;
      }
    }
  }
  return false;
}

// whether a kind among the candidate's best agrees with the shape named; or any kind when its best
// texture is what the words say (a ring half hidden looks like a letter or a block) or its best
// kind is a base, since an object inside a base that looks like it is segmented with it
bool KindMayBe(const TextQuery& q, const Vocabulary& v, const Looks& l) {
  if (q.kinds.empty()) return true;
  if (TextureAgrees(q, v, l.textures[0]) || TextureAgrees(q, v, l.unshaded[0])) return true;
  return IsBase(v, l.kinds[0]) ||
         std::any_of(l.kinds.begin(), l.kinds.end(), [&](int k) { return KindAgrees(q, v, k); });
}

// whether the words may describe a candidate that looks so
bool MayBe(const TextQuery& q, const Vocabulary& v, const Looks& l) {
  return KindMayBe(q, v, l) && TextureMayBe(q, v, l);
}

// the crop's mask in frame coordinates
Mask InFrame(const Crop& c) {
  Mask m = Mask::zeros(c.frame_size, CV_8UC1);
  c.mask.copyTo(m(c.box));
  return m;
}

bool Touch(const Crop& a, const Crop& b) {
  cv::Rect near =
      a.box + cv::Size(2 * kTouchPixels, 2 * kTouchPixels) - cv::Point(kTouchPixels, kTouchPixels);
  if ((near & b.box).empty()) return false;
  Mask grown;
  cv::dilate(InFrame(a), grown, cv::Mat(), {-1, -1}, kTouchPixels);
  return cv::countNonZero(grown & InFrame(b)) > 0;
}

// one crop of two
Crop Joined(const Crop& a, const Crop& b) {
  Crop out;
  out.frame_size = a.frame_size;
  out.box = a.box | b.box;
  out.image = Image::zeros(out.box.size(), CV_8UC3);
  out.mask = Mask::zeros(out.box.size(), CV_8UC1);
  for (const Crop* c : {&a, &b}) {
    cv::Rect at = c->box - out.box.tl();
    c->image.copyTo(out.image(at), c->mask);
    c->mask.copyTo(out.mask(at), c->mask);
  }
  return out;
}

// Pieces of one object the segmenter cut apart (a rainbow bowl's bands of colour): two crops that
// touch and wear the same best texture, as one crop, so that its shape is the whole object's.
std::vector<Crop> JoinedPieces(const std::vector<Crop>& crops, const std::vector<Looks>& looks) {
  std::vector<Crop> out;
  for (size_t i = 0; i < crops.size(); ++i) {
    for (size_t j = i + 1; j < crops.size(); ++j) {
      if (crops[i].mask.empty() || crops[j].mask.empty()) continue;
      if (looks[i].textures[0] != looks[j].textures[0]) continue;
      if (Touch(crops[i], crops[j])) out.push_back(Joined(crops[i], crops[j]));
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> TextureNames(const Vocabulary& v) {
  std::vector<std::string> names;
  for (const TextureWord& t : v.textures) names.push_back(t.name);
  return names;
}

std::vector<std::string> KindNames(const Vocabulary& v) {
  std::vector<std::string> names;
  for (const KindWord& k : v.kinds) names.push_back(k.name);
  return names;
}

std::vector<std::vector<int>> RankNames(const Retriever& retriever, const std::vector<Crop>& crops,
                                        const std::vector<std::string>& names, size_t k) {
  if (crops.empty()) return {};
  std::vector<std::vector<double>> by_name = retriever.TextScores(crops, names);
  std::vector<std::vector<double>> scores(crops.size());
  for (const std::vector<double>& s : by_name) {
    for (size_t i = 0; i < crops.size(); ++i) scores[i].push_back(s[i]);
  }
  std::vector<std::vector<int>> out;
  for (const std::vector<double>& s : scores) {
    std::vector<int> order(s.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&s](int a, int b) { return s[a] > s[b]; });
    order.resize(std::min(k, order.size()));
    out.push_back(std::move(order));
  }
  return out;
}

std::optional<std::string> WhyAbsent(const Retriever& retriever, const std::vector<Crop>& crops,
                                     const std::string& text, const std::vector<int>& excluded) {
  const Vocabulary& v = retriever.vocabulary();
  TextQuery q = ParseTextQuery(text, v);
  if (q.Empty() || crops.empty()) return std::nullopt;
  std::vector<Crop> candidates;
  for (size_t i = 0; i < crops.size(); ++i) {
    if (!Has(excluded, static_cast<int>(i))) candidates.push_back(crops[i]);
  }
  std::vector<Looks> looks = Classify(retriever, candidates, !q.textures.empty(), !q.kinds.empty());
  std::vector<Crop> joined = JoinedPieces(candidates, looks);
  std::vector<Looks> joined_looks =
      Classify(retriever, joined, !q.textures.empty(), !q.kinds.empty());
  looks.insert(looks.end(), joined_looks.begin(), joined_looks.end());
  for (const Looks& l : looks) {
    if (MayBe(q, v, l)) return std::nullopt;
  }
  return "no object on the table looks like '" + WithoutArticle(text) + "'";
}

}  // namespace i2a::perception
