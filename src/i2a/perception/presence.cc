#include "i2a/perception/presence.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numeric>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "i2a/assets/catalogue.h"
#include "i2a/assets/texture.h"
#include "i2a/perception/descriptors.h"
#include "i2a/perception/height_split.h"
#include "i2a/perception/mask_geometry.h"
#include "i2a/perception/text_query.h"
#include "i2a/perception/vocabulary.h"

namespace i2a::perception {
namespace {

// how many of a crop's best-scoring textures and kinds the words may agree with: a small or
// thin object's texture and shape are often its second or third best names
constexpr size_t kCandidateTextures = 10, kCandidateKinds = 4;
// how many of its best textures may only share a colour with the words
constexpr size_t kColourOnlyTextures = 3;
// A crop this large (pixels in a 128-row view), this wide across its narrowest side, shows its
// texture well: it is no small block (49-64 pixels, 8 across; two swept together 119) whose
// pattern blurs into other colours, nor a line (7-10 pixels across, its texture stretched along
// it; every other crop of 200 pixels or more on seeds 0-119 is 17 or more across). Its texture
// named must score at least kTextureMargin of its best texture's score, and sharing a colour is
// not enough. On seeds 0-119 and 200-299 every named object of this size has a texture named
// within e^-2 of its best (a plastic bowl read as blue paisley: e^-1.9), and the look-alikes
// that got through were at e^-4.9 or below (a red and blue stripe letter A, taken for "the
// purple swirl letter A" as it shows purple where its colours meet, scores purple swirl ~0).
constexpr double kWellSeenPixels = 200, kWellSeenAcross = 12;
const double kTextureMargin = std::exp(-3.0);
// a texture nearly as likely as a crop's best may be its best (a blue and purple stripe letter
// scores 0.41 beside blue and purple polka dots' 0.56)
const double kNearBest = std::exp(-0.5);
// crops this close (pixels) touch
constexpr int kTouchPixels = 2;
// pixels darker than this (of 255) are black, not shaded colour: they show no colour
constexpr int kBlack = 12;
// Colour evidence. A pixel shows a colour when, its brightness taken out, it is nearer to that
// colour (flat, or mixed with white as a swirl's light arms and a paisley's ground are) than to
// any other colour of the vocabulary, and nearer than kColourReach (Lab units). A crop shows a
// colour when at least kColourShare of its pixels do: on the scenes the tasks generate (seeds
// 0-9 and 100-119), every named object's colours cover 5% or more of a crop that may be it.
constexpr double kColourReach = 15, kColourShare = 0.03;
constexpr double kTints[] = {0, 0.55, 0.72};
// crops smaller than this (pixels in a 128-row view) blur a pattern's colours into one another
// (a small red and green polka dot block looks olive): their colours are no evidence
constexpr double kBlurredPixels = 100;
// a plain colour ("red", "dark red") must cover at least this share of a crop's pixels: a
// plain-coloured object is mostly its colour (a rainbow's yellow band, a red swirl's pink arms
// are not); chosen on seeds 200-299, where no named object is refused for it
constexpr double kPlainShare = 0.4;
// a kind agrees only when its score is at least this fraction of the crop's best kind's (the
// agreeing kind is the best, or all but, for every present object of the calibration scenes)
const double kKindMargin = std::exp(-0.5);
// and, on such a close call, only when its outline is at least this fraction as like the crop's
// as the best-matching outline of the catalogue's kinds
constexpr double kOutlineMargin = 0.5;
// a crop more than this many times the footprint of the largest shape named may be several
// objects taken for one (two small blocks swept together: 119 pixels, against 56 for one and 81
// for the catalogue footprint)
constexpr double kMergedArea = 1.2;
// objects show 60% to all of their catalogue footprint from above: a crop under this share of the
// footprint of every shape named is none of them, unless part of it may be hidden
constexpr double kMinFootprintShare = 0.4;
// and a crop showing at least this share of a shape's footprint may show its whole outline
constexpr double kWholeShare = 0.6;
// Depth evidence for a base taken for an object inside it: an object stands at least this much
// (metres) above the base's profile where it lies (the flattest object stands 10 mm tall); a
// patch off the profile that is a ring (IsRing) is the base's own wall round its floor
constexpr float kStandsAbove = 0.006f;
// an object another lies on shows round it in pieces of at least this share of a footprint
constexpr double kPieceShare = 0.25;

bool Has(const std::vector<int>& indices, int i) {
  return std::find(indices.begin(), indices.end(), i) != indices.end();
}

// the colour with its brightness taken out (the brightest channel brought to 1), in Lab
cv::Vec3f Chromatic(const cv::Vec3f& rgb) {
  float top = std::max({rgb[0], rgb[1], rgb[2]});
  cv::Mat pixel(1, 1, CV_32FC3, cv::Scalar(rgb[0] / top, rgb[1] / top, rgb[2] / top)), lab;
  cv::cvtColor(pixel, lab, cv::COLOR_RGB2Lab);
  return lab.at<cv::Vec3f>(0, 0);
}

// a colour word's looks: its flat colour and its tints; or two words' blend
struct ColourLook {
  int colour;  // index into the vocabulary's colours
  cv::Vec3f lab;
  int also = -1;  // the other colour of a blend, -1 for one colour's look
};

// the blends of every two colours the words name: a pattern of two colours fine against the
// view's pixels (a thin line's polka dots, yellow and purple) shows their mean colour, and a pixel
// of it shows both
std::vector<ColourLook> BlendLooks(const Vocabulary& v, const std::vector<int>& named) {
  std::vector<ColourLook> looks;
  for (size_t i = 0; i < named.size(); ++i) {
    for (size_t j = i + 1; j < named.size(); ++j) {
      const cv::Vec3b& a = assets::FindTexture(v.colours[named[i]]).rgb;
      const cv::Vec3b& b = assets::FindTexture(v.colours[named[j]]).rgb;
      cv::Vec3f mean((a[0] + b[0]) / 2.0f, (a[1] + b[1]) / 2.0f, (a[2] + b[2]) / 2.0f);
      looks.push_back({named[i], Chromatic(mean), named[j]});
    }
  }
  return looks;
}

std::vector<ColourLook> ColourLooks(const Vocabulary& v) {
  std::vector<ColourLook> looks;
  for (size_t i = 0; i < v.colours.size(); ++i) {
    const cv::Vec3b& rgb = assets::FindTexture(v.colours[i]).rgb;
    for (double tint : kTints) {
      cv::Vec3f mixed;
      for (int k = 0; k < 3; ++k) mixed[k] = static_cast<float>(rgb[k] + (255 - rgb[k]) * tint);
      looks.push_back({static_cast<int>(i), Chromatic(mixed)});
    }
  }
  return looks;
}

// for each colour of the vocabulary, the share of the crop's pixels that show it, the blends of
// the `named` colours (indices) counted for both
std::vector<double> ColourShares(const Crop& crop, const Vocabulary& v,
                                 const std::vector<int>& named) {
  static const std::vector<ColourLook> kCatalogueLooks = ColourLooks(CatalogueVocabulary());
  std::vector<ColourLook> looks = &v == &CatalogueVocabulary() ? kCatalogueLooks : ColourLooks(v);
  std::vector<ColourLook> blends = BlendLooks(v, named);
  looks.insert(looks.end(), blends.begin(), blends.end());
  std::vector<double> shares(v.colours.size(), 0);
  // every pixel with its brightest channel brought to 1, then in Lab (one conversion for all)
  cv::Mat rgb, top(crop.image.size(), CV_32FC1), lab;
  crop.image.convertTo(rgb, CV_32FC3);
  for (int r = 0; r < rgb.rows; ++r) {
    for (int c = 0; c < rgb.cols; ++c) {
      cv::Vec3f& p = rgb.at<cv::Vec3f>(r, c);
      float level = std::max({p[0], p[1], p[2]});
      top.at<float>(r, c) = level;
      if (level > 0) p /= level;
    }
  }
  cv::cvtColor(rgb, lab, cv::COLOR_RGB2Lab);
  int pixels = 0;
  for (int r = 0; r < crop.mask.rows; ++r) {
    for (int c = 0; c < crop.mask.cols; ++c) {
      if (!crop.mask.at<uint8_t>(r, c)) continue;
      ++pixels;
      if (top.at<float>(r, c) < kBlack) continue;
      const cv::Vec3f& p = lab.at<cv::Vec3f>(r, c);
      const ColourLook* nearest = nullptr;
      float reach = kColourReach * kColourReach;  // squared distances: no root per pixel
      for (const ColourLook& look : looks) {
        cv::Vec3f d = p - look.lab;
        float squared = d.dot(d);
        if (squared < reach) reach = squared, nearest = &look;
      }
      if (!nearest) continue;
      shares[nearest->colour] += 1;
      if (nearest->also >= 0) shares[nearest->also] += 1;
    }
  }
  for (double& s : shares) s /= std::max(pixels, 1);
  return shares;
}

// the crop's mask pixels in a 128-row view
double ViewPixels(const Crop& crop) {
  double scale = crop.frame_size.height / 128.0;
  return cv::countNonZero(crop.mask) / (scale * scale);
}

// the width of the crop's mask across its narrowest side (the shorter side of the smallest
// rectangle round it, at any turn), in a 128-row view
double ViewAcross(const Crop& crop) {
  std::vector<cv::Point> points;
  cv::findNonZero(crop.mask, points);
  if (points.empty()) return 0;
  cv::RotatedRect box = cv::minAreaRect(points);
  return std::min(box.size.width, box.size.height) / (crop.frame_size.height / 128.0);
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

// a crop's textures as the classifier ranks them: its best few, best first, and every score
struct TextureRanking {
  std::vector<int> best = {0};
  std::vector<double> scores;
};

// what a candidate object looks like to the classifier: its best textures and kinds, best first,
// with every texture's and kind's score; and to the eye: the share of its pixels that show each
// colour, and its size
struct Looks {
  TextureRanking textures;
  std::vector<int> kinds = {0};
  std::vector<double> kind_scores, colours;
  // its size and its width across its narrowest side (in a 128-row view)
  double pixels = 0, across = 0;
  ShapeStats shape;       // its mask's shape, for the outline's word on a close call
  MaskGeometry geometry;  // its mask's holes and corners, to rule out a shape named
  bool cut = false;       // another object or the image's edge may hide part of it
  bool holds = false;     // another crop lies within its box (an object in a bowl, segmented apart)
  // whether its depth shows something lying in or on what the rest of it shows (an object in
  // the base it is read as, or on another object: several objects in one crop); unknown without
  // depth
  std::optional<bool> layered;
};

// each crop's scores for the names (rows crops)
std::vector<std::vector<double>> ScoresByCrop(const Retriever& retriever,
                                              const std::vector<Crop>& crops,
                                              const std::vector<std::string>& names) {
  std::vector<std::vector<double>> by_name = retriever.TextScores(crops, names);
  std::vector<std::vector<double>> scores(crops.size());
  for (const std::vector<double>& s : by_name) {
    for (size_t i = 0; i < crops.size(); ++i) scores[i].push_back(s[i]);
  }
  return scores;
}

// the indices of the `k` highest scores, best first; ties keep the order
std::vector<int> Best(const std::vector<double>& s, size_t k) {
  std::vector<int> order(s.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&s](int a, int b) { return s[a] > s[b]; });
  order.resize(std::min(k, order.size()));
  return order;
}

// the colours the words name, as indices into the vocabulary's colours
std::vector<int> NamedColours(const TextQuery& q, const Vocabulary& v) {
  std::vector<int> named;
  for (const std::string& w : q.texture_words) {
    auto colour = std::find(v.colours.begin(), v.colours.end(), w);
    if (colour != v.colours.end()) named.push_back(static_cast<int>(colour - v.colours.begin()));
  }
  return named;
}

bool IsBase(const Vocabulary& v, int kind) {
  return assets::FindKind(v.kinds[kind].name).base_type != assets::BaseType::kNone;
}

// the footprints of the objects the robot moves (pixels in a 128-row view), smallest first
std::vector<double> ObjectFootprints(const Vocabulary& v) {
  std::vector<double> areas;
  for (const KindWord& k : v.kinds) {
    if (assets::FindKind(k.name).role == assets::Role::kDragged) areas.push_back(k.shape.area);
  }
  std::sort(areas.begin(), areas.end());
  return areas;
}

double SmallestObject(const Vocabulary& v) {
  std::vector<double> areas = ObjectFootprints(v);
  return areas.empty() ? 0 : areas.front();
}

double LargestObject(const Vocabulary& v) {
  std::vector<double> areas = ObjectFootprints(v);
  return areas.empty() ? 0 : areas.back();
}

// how far each pixel of the crop stands above the base's profile (metres, nearer the camera is
// higher; 0 off the mask): flat or round, as the classic segmenter's height split reads a base
cv::Mat1f AboveProfile(const Crop& crop, Profile profile) {
  cv::Mat1f above = ProfileDepth(crop.mask, crop.depth, profile) - crop.depth;
  above.setTo(0, crop.mask == 0);
  return above;
}

// how many of the crop's pixels lie on the profile
int OnProfile(const Crop& crop, const cv::Mat1f& above) {
  return cv::countNonZero((cv::abs(above) < kStandsAbove) & crop.mask);
}

// the pixels of the patches of `off` (a mask) of at least `piece` pixels each that enclose no
// holes (a container's walls round its floor are its own)
int PatchPixels(const Mask& off, double piece) {
  cv::Mat1i labels;
  cv::Mat stats, centroids;
  int n = cv::connectedComponentsWithStats(off, labels, stats, centroids, 4, CV_32S);
  int pixels = 0;
  for (int l = 1; l < n; ++l) {
    int area = stats.at<int>(l, cv::CC_STAT_AREA);
    if (area >= piece && !IsRing(labels == l, area)) pixels += area;
  }
  return pixels;
}

// Whether the depth of a crop read as a base shows something lying in or on it: a patch of at
// least `footprint` pixels (a 128-row view) standing above the profile the crop follows best that
// is not the base's own wall (an empty bowl or zone shows none); unknown without depth.
std::optional<bool> HoldsSomething(const Crop& crop, double footprint) {
  if (crop.depth.empty()) return std::nullopt;
  if (cv::countNonZero(crop.mask) == 0) return false;
  double scale = crop.frame_size.height / 128.0, pixels = footprint * scale * scale;
  cv::Mat1f flat = AboveProfile(crop, Profile::kFlat);
  cv::Mat1f round = AboveProfile(crop, Profile::kRound);
  const cv::Mat1f& above = OnProfile(crop, flat) >= OnProfile(crop, round) ? flat : round;
  return PatchPixels((above >= kStandsAbove) & crop.mask, pixels) >= pixels;
}

// Whether the depth of a crop read as an object shows it is two, one lying on the other: a patch
// of at least `footprint` pixels standing above the rest, or pieces below it that cover a
// footprint (one lying over most of the crop leaves the other showing round it, in pieces);
// unknown without depth.
std::optional<bool> OnAnother(const Crop& crop, double footprint) {
  if (crop.depth.empty()) return std::nullopt;
  if (cv::countNonZero(crop.mask) == 0) return false;
  double scale = crop.frame_size.height / 128.0, pixels = footprint * scale * scale;
  cv::Mat1f flat = AboveProfile(crop, Profile::kFlat);
  return PatchPixels((flat >= kStandsAbove) & crop.mask, pixels) >= pixels ||
         PatchPixels((flat <= -kStandsAbove) & crop.mask, kPieceShare * pixels) >= pixels;
}

// whether the crop shows one texture well: it is large and wide enough, and it is not several
// objects, nor round another: its depth shows no object lying in or on another (a bowl with a
// letter in it shows both their textures), and no other crop lies within its box (a letter put
// into a bowl and segmented apart leaves a hole and a shadow in the bowl's look)
bool TextureSeenWell(const Looks& l) {
  return l.pixels >= kWellSeenPixels && l.across >= kWellSeenAcross && !l.layered.value_or(false) &&
         !l.holds;
}

// the looks the query's words need: textures, colours, kinds
std::vector<Looks> Classify(const Retriever& retriever, const std::vector<Crop>& crops,
                            const TextQuery& q) {
  const Vocabulary& v = retriever.vocabulary();
  std::vector<Looks> looks(crops.size());
  if (crops.empty()) return looks;
  if (!q.textures.empty()) {
    std::vector<int> named = NamedColours(q, v);
    std::vector<std::vector<double>> scores = ScoresByCrop(retriever, crops, TextureNames(v));
    for (size_t i = 0; i < crops.size(); ++i) {
      looks[i].textures = {Best(scores[i], kCandidateTextures), std::move(scores[i])};
      looks[i].pixels = ViewPixels(crops[i]);
      looks[i].across = ViewAcross(crops[i]);
      if (!named.empty() && looks[i].pixels >= kBlurredPixels) {
        looks[i].colours = ColourShares(crops[i], v, named);
      }
    }
  }
  // the kinds also for a texture named alone: a base its depth shows holding something shows the
  // textures of both
  if (!q.kinds.empty() || !q.textures.empty()) {
    std::vector<std::vector<double>> scores = ScoresByCrop(retriever, crops, KindNames(v));
    double smallest = SmallestObject(v);
    for (size_t i = 0; i < crops.size(); ++i) {
      looks[i].kinds = Best(scores[i], kCandidateKinds);
      looks[i].kind_scores = std::move(scores[i]);
      looks[i].shape = ShapeOf(crops[i].mask, crops[i].frame_size.height / 128.0);
      if (!q.kinds.empty()) {
        looks[i].geometry = ReadGeometry(crops[i].mask, crops[i].frame_size.height / 128.0);
      }
      looks[i].layered = IsBase(v, looks[i].kinds[0]) ? HoldsSomething(crops[i], smallest)
                                                      : OnAnother(crops[i], smallest);
    }
  }
  return looks;
}

// whether texture `t`, among the crop's best, may be what it wears: when the crop shows its
// texture well, it scores not far below the crop's best texture
bool CloseEnough(const Looks& l, int t) {
  if (!TextureSeenWell(l)) return true;
  const TextureRanking& r = l.textures;
  return r.scores[t] > 0 && r.scores[t] >= kTextureMargin * r.scores[r.best[0]];
}

// whether a texture among the candidate's best agrees with every colour and pattern word (on a
// crop too small to show its texture well, only `colour_only` of its very best may also just
// share a colour with them: a small object's pattern is blurred, a red and blue polka dot block
// looks red and purple)
bool TextureMayBe(const TextQuery& q, const Vocabulary& v, const Looks& l, size_t colour_only) {
  if (TextureSeenWell(l)) colour_only = 0;
  const std::vector<int>& best = l.textures.best;
  for (size_t i = 0; i < best.size(); ++i) {
    if ((TextureAgrees(q, v, best[i]) && CloseEnough(l, best[i])) ||
        (i < colour_only && SharesAColour(q, v, best[i]))) {
      return true;
    }
  }
  return false;
}

// whether the candidate's best texture, or one that scores nearly as well, is what the words say
bool BestTextureAgrees(const TextQuery& q, const Vocabulary& v, const Looks& l) {
  const TextureRanking& r = l.textures;
  return std::any_of(r.best.begin(), r.best.end(), [&](int t) {
    bool near_best = t == r.best[0] || r.scores[t] >= kNearBest * r.scores[r.best[0]];
    return near_best && TextureAgrees(q, v, t);
  });
}

// whether its pixels show every colour the words name (a texture that is not on the table
// leaves no pixels of its colours); any colours when the crop is too small to tell
bool ColoursMayBe(const TextQuery& q, const Vocabulary& v, const Looks& l) {
  if (l.colours.empty()) return true;  // no colour named, or too small to tell
  for (const std::string& word : q.texture_words) {
    auto colour = std::find(v.colours.begin(), v.colours.end(), word);
    if (colour != v.colours.end() && l.colours[colour - v.colours.begin()] < kColourShare) {
      return false;
    }
  }
  return true;
}

// the one colour the words name when every texture they allow is that colour alone, plain or dark
// ("red", "dark red"), else -1
int PlainColour(const TextQuery& q, const Vocabulary& v) {
  std::vector<int> named = NamedColours(q, v);
  if (named.size() != 1 || q.textures.empty()) return -1;
  for (int t : q.textures) {
    const std::vector<std::string>& w = v.textures[t].words;
    if (!(w.size() == 1 || (w.size() == 2 && w[0] == "dark"))) return -1;
  }
  return named[0];
}

// A plain-coloured object is mostly its colour: a pattern that merely holds it (a rainbow's
// yellow band, a red swirl's pink arms) is not it.
bool PlainMayBe(const TextQuery& q, const Vocabulary& v, const Looks& l) {
  int colour = PlainColour(q, v);
  return colour < 0 || l.colours.empty() || l.colours[colour] >= kPlainShare;
}

// Words that name no colour or pattern agree with every texture, so what a crop wears is no
// evidence for them: the leniencies below that take the texture named for the object named hold
// only when the words name one ("the star" is refused beside a heart and a bowl).
bool NamesATexture(const TextQuery& q) { return !q.textures.empty() || !q.texture_words.empty(); }

// whether the crop's outline is about as like a shape named as like any shape of the catalogue
// (the one named among the kinds its outline matches best): a second opinion on a close call
// (a ring and a letter G, a round and a hexagon score alike by their shape statistics)
bool OutlineMayBe(const TextQuery& q, const Vocabulary& v, const Looks& l) {
  if (l.shape.area <= 0) return true;
  double best = 0, named = 0;
  for (size_t k = 0; k < v.kinds.size(); ++k) {
    double s = OutlineSimilarity(l.shape, v.kinds[k].shape);
    best = std::max(best, s);
    if (KindAgrees(q, v, static_cast<int>(k))) named = std::max(named, s);
  }
  return named >= kOutlineMargin * best;
}

// whether the words name a base: a base's shape is read badly where the segmenter cuts it apart
// (a pallet's slats, a rainbow bowl's bands), so its texture speaks for it
bool NamesABase(const TextQuery& q, const Vocabulary& v) {
  return std::any_of(q.kinds.begin(), q.kinds.end(), [&v](int k) { return IsBase(v, k); });
}

// whether the crop is much larger than every shape named: several objects of the texture named
// that the segmenter took for one (two small blocks swept side by side)
bool Merged(const TextQuery& q, const Vocabulary& v, const Looks& l) {
  double largest = 0;
  for (int k : q.kinds) largest = std::max(largest, v.kinds[k].shape.area);
  return l.shape.area > kMergedArea * largest;
}

// whether the crop's shape may not be what the words name although its best texture is: another
// object or the image's edge may hide part of it (a ring half hidden looks like a letter or a
// block); it is several objects, as its depth shows one lying in or on another, or it may be, as
// it is much larger than the shape named (but not when it is a base its depth shows empty); or
// the words name a base and it is larger than any object the robot moves (a pallet's slats are
// read as a line, a rainbow bowl's bands cut apart; a whole letter wearing the texture named is
// a letter)
bool ShapeMayMislead(const TextQuery& q, const Vocabulary& v, const Looks& l) {
  bool empty_base = IsBase(v, l.kinds[0]) && !l.layered.value_or(true);
  return l.cut || l.layered.value_or(false) || (Merged(q, v, l) && !empty_base) ||
         (NamesABase(q, v) && l.shape.area > LargestObject(v));
}

// whether the crop is large enough for a shape named, or part of it may be hidden (a small block
// is not an L-shaped block, though their shapes score alike at 60 pixels)
bool SizeMayBe(const TextQuery& q, const Vocabulary& v, const Looks& l) {
  if (l.cut) return true;
  return std::any_of(q.kinds.begin(), q.kinds.end(), [&](int k) {
    return l.shape.area >= kMinFootprintShare * v.kinds[k].shape.area;
  });
}

// whether the crop shows its whole outline, and only its own, for its geometry to be read: large
// enough (kWellSeenPixels), 60% or more of the smallest footprint among `kinds` and at most 1.2
// times the largest (objects show 60% to all of theirs from above; more is several objects),
// touching no other crop nor the image's edge, its depth showing nothing lying in or on it and no
// other crop within its box
bool OutlineSeenWhole(const Looks& l, const std::vector<const MaskGeometry*>& kinds) {
  double smallest = kinds.front()->pixels, largest = smallest;
  for (const MaskGeometry* g : kinds) {
    smallest = std::min(smallest, g->pixels);
    largest = std::max(largest, g->pixels);
  }
  double pixels = l.geometry.pixels;
  return pixels >= kWellSeenPixels && pixels >= kWholeShare * smallest &&
         pixels <= kMergedArea * largest && !l.cut && !l.layered.value_or(false) && !l.holds;
}

// whether the crop's own geometry rules out every shape the words may mean (a letter named is any
// letter): each is an object the robot moves, the crop shows its whole outline and that outline
// cannot be the shape's (mask_geometry.h, Contradicts). Only a veto: geometry never lets a crop
// through.
bool GeometryRulesOut(const TextQuery& q, const Vocabulary& v, const Looks& l) {
  std::vector<const MaskGeometry*> meant;
  for (size_t k = 0; k < v.kinds.size(); ++k) {
    if (!KindAgrees(q, v, static_cast<int>(k))) continue;
    const assets::ObjectKind& kind = assets::FindKind(v.kinds[k].name);
    if (kind.role != assets::Role::kDragged) return false;
    meant.push_back(&KindGeometry(kind));
  }
  if (meant.empty() || !OutlineSeenWhole(l, meant)) return false;
  return std::all_of(meant.begin(), meant.end(),
                     [&l](const MaskGeometry* g) { return Contradicts(l.geometry, *g); });
}

// whether a kind among the candidate's best, scoring within a margin of its best, agrees with the
// shape named, its outline is like the one named, it is large enough and its geometry does not
// rule it out; or any kind when its best texture is what the words say and its shape may mislead
bool KindMayBe(const TextQuery& q, const Vocabulary& v, const Looks& l) {
  if (q.kinds.empty()) return true;
  if (ShapeMayMislead(q, v, l) && NamesATexture(q) && BestTextureAgrees(q, v, l)) return true;
  double best = l.kind_scores[l.kinds[0]];
  bool close = std::any_of(l.kinds.begin(), l.kinds.end(), [&](int k) {
    return KindAgrees(q, v, k) && l.kind_scores[k] >= kKindMargin * best;
  });
  return close && OutlineMayBe(q, v, l) && SizeMayBe(q, v, l) && !GeometryRulesOut(q, v, l);
}

// whether the words may describe a candidate that looks so. Any shape when its best kind is a
// base, since an object inside a base that looks like it is segmented with it (a swept block in
// its three-sided rectangle); but then its depth must show something standing in or on it (an
// empty bowl or zone shows none), one of its best textures must be the one named, not merely
// share a colour with it (a rainbow or granite base shares a colour with most words), and the
// words must name no base themselves (no base starts inside another).
bool MayBe(const TextQuery& q, const Vocabulary& v, const Looks& l) {
  if (!ColoursMayBe(q, v, l) || !TextureMayBe(q, v, l, kColourOnlyTextures)) return false;
  if (KindMayBe(q, v, l) && PlainMayBe(q, v, l)) return true;
  return NamesATexture(q) && !NamesABase(q, v) && IsBase(v, l.kinds[0]) &&
         l.layered.value_or(true) && TextureMayBe(q, v, l, 0);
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
  if (!a.depth.empty() && !b.depth.empty()) out.depth = cv::Mat1f::zeros(out.box.size());
  for (const Crop* c : {&a, &b}) {
    cv::Rect at = c->box - out.box.tl();
    c->image.copyTo(out.image(at), c->mask);
    c->mask.copyTo(out.mask(at), c->mask);
    if (!out.depth.empty()) c->depth.copyTo(out.depth(at));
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
      if (looks[i].textures.best[0] != looks[j].textures.best[0]) continue;
      if (Touch(crops[i], crops[j])) out.push_back(Joined(crops[i], crops[j]));
    }
  }
  return out;
}

// whether another object or the frame's edge may hide part of crop `i`: it reaches the edge or
// touches another crop
bool CutOff(const std::vector<Crop>& crops, size_t i) {
  const Crop& c = crops[i];
  cv::Rect inner(kTouchPixels, kTouchPixels, c.frame_size.width - 2 * kTouchPixels,
                 c.frame_size.height - 2 * kTouchPixels);
  if ((c.box & inner) != c.box) return true;
  for (size_t j = 0; j < crops.size(); ++j) {
    if (j != i && !crops[j].mask.empty() && Touch(c, crops[j])) return true;
  }
  return false;
}

// whether another crop lies within crop `i`'s box
bool HoldsAnother(const std::vector<Crop>& crops, size_t i) {
  for (size_t j = 0; j < crops.size(); ++j) {
    if (j == i || crops[j].mask.empty()) continue;
    if ((crops[j].box & crops[i].box) == crops[j].box) return true;
  }
  return false;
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
  std::vector<std::vector<int>> out;
  for (const std::vector<double>& s : ScoresByCrop(retriever, crops, names)) {
    out.push_back(Best(s, k));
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
  std::vector<Looks> looks = Classify(retriever, candidates, q);
  for (size_t i = 0, c = 0; i < crops.size(); ++i) {
    if (Has(excluded, static_cast<int>(i))) continue;
    looks[c].cut = CutOff(crops, i);
    looks[c++].holds = HoldsAnother(crops, i);
  }
  std::vector<Crop> joined = JoinedPieces(candidates, looks);
  std::vector<Looks> joined_looks = Classify(retriever, joined, q);
  for (Looks& l : joined_looks) l.cut = true;  // pieces the segmenter cut apart
  looks.insert(looks.end(), joined_looks.begin(), joined_looks.end());
  for (const Looks& l : looks) {
    if (MayBe(q, v, l)) return std::nullopt;
  }
  return "no object on the table looks like '" + WithoutArticle(text) + "'";
}

}  // namespace i2a::perception
