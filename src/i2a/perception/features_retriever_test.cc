// The features retriever: reading text queries, descriptors unchanged by turning an object,
// image and text queries on drawn catalogue footprints, many text queries at once, exclusions and
// NoMatch, and the training vocabulary (L1 and L2's textures and shapes only).
#include "i2a/perception/features_retriever.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "i2a/assets/catalogue.h"
#include "i2a/assets/partitions.h"
#include "i2a/assets/texture.h"
#include "i2a/core/error.h"
#include "i2a/perception/descriptors.h"
#include "i2a/perception/text_query.h"

namespace i2a::perception {
namespace {

const Vocabulary& V() { return CatalogueVocabulary(); }

std::vector<std::string> TextureNames(const TextQuery& q, const Vocabulary& v = V()) {
  std::vector<std::string> names;
  for (int i : q.textures) names.push_back(v.textures[i].name);
  return names;
}

std::vector<std::string> KindNames(const TextQuery& q, const Vocabulary& v = V()) {
  std::vector<std::string> names;
  for (int i : q.kinds) names.push_back(v.kinds[i].name);
  return names;
}

using Names = std::vector<std::string>;

TEST(TextQuery, ReadsCatalogueNamesLongestFirst) {
  TextQuery q = ParseTextQuery("the red and blue stripe heart", V());
  EXPECT_EQ(TextureNames(q), Names{"red and blue stripe"});
  EXPECT_EQ(KindNames(q), Names{"heart"});
  q = ParseTextQuery("Green bowl", V());
  EXPECT_EQ(TextureNames(q), Names{"green"});
  EXPECT_EQ(KindNames(q), Names{"bowl"});
  q = ParseTextQuery("the letter R", V());
  EXPECT_TRUE(q.textures.empty());
  EXPECT_EQ(KindNames(q), Names{"letter R"});
  q = ParseTextQuery("the rainbow object", V());
  EXPECT_EQ(TextureNames(q), Names{"rainbow"});
  EXPECT_TRUE(q.kinds.empty());
  EXPECT_EQ(KindNames(ParseTextQuery("a shorter block", V())), Names{"shorter block"});
  EXPECT_EQ(KindNames(ParseTextQuery("the L-shaped block", V())), Names{"L-shaped block"});
  EXPECT_EQ(TextureNames(ParseTextQuery("the polka dot block", V())), Names{"polka dot"});
  EXPECT_EQ(TextureNames(ParseTextQuery("the yellow and purple polka dot pan", V())),
            Names{"yellow and purple polka dot"});
}

int TextureIndex(const std::string& name) {
  for (size_t i = 0; i < V().textures.size(); ++i) {
    if (V().textures[i].name == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no texture " << name;
  return 0;
}

int KindIndex(const std::string& name) {
  for (size_t i = 0; i < V().kinds.size(); ++i) {
    if (V().kinds[i].name == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no kind " << name;
  return 0;
}

bool Agrees(const std::string& text, const std::string& texture, const std::string& kind) {
  return AgreesWith(ParseTextQuery(text, V()), V(), TextureIndex(texture), KindIndex(kind));
}

TEST(TextQuery, AgreesAtTheGranularityTheWordsName) {
  EXPECT_TRUE(Agrees("the red heart", "red", "heart"));
  // a colour allows every texture with it, a pattern every texture of that pattern
  EXPECT_TRUE(Agrees("the red heart", "red swirl", "heart"));
  EXPECT_TRUE(Agrees("the red heart", "dark red", "heart"));
  EXPECT_TRUE(Agrees("a blue stripe block", "red and blue stripe", "block"));
  EXPECT_FALSE(Agrees("a red stripe block", "red and blue polka dot", "block"));
  // letters are one family, blocks another
  EXPECT_TRUE(Agrees("the letter R", "granite", "letter G"));
  EXPECT_TRUE(Agrees("the green block", "green", "shorter block"));
  EXPECT_FALSE(Agrees("the green block", "green", "letter T"));
  // every attribute named must agree, on one object
  EXPECT_FALSE(Agrees("the purple star", "purple", "pentagon"));
  EXPECT_FALSE(Agrees("the purple star", "red", "star"));
  EXPECT_TRUE(Agrees("the rainbow object", "rainbow", "bowl"));
  EXPECT_FALSE(Agrees("the rainbow object", "tiger", "bowl"));
}

TEST(TextQuery, SharesAColourWithABlurredPatternAndKeepsKindsApart) {
  TextQuery q = ParseTextQuery("the red and blue polka dot small block", V());
  EXPECT_TRUE(SharesAColour(q, V(), TextureIndex("dark red swirl")));
  EXPECT_TRUE(SharesAColour(q, V(), TextureIndex("blue")));
  EXPECT_FALSE(SharesAColour(q, V(), TextureIndex("green and purple stripe")));
  EXPECT_FALSE(SharesAColour(q, V(), TextureIndex("granite")));
  EXPECT_FALSE(TextureAgrees(q, V(), TextureIndex("dark red swirl")));
  EXPECT_TRUE(KindAgrees(q, V(), KindIndex("block")));
  EXPECT_FALSE(KindAgrees(q, V(), KindIndex("heart")));
  // a pattern alone names no colour to share
  EXPECT_FALSE(SharesAColour(ParseTextQuery("the striped heart", V()), V(), TextureIndex("red")));
}

TEST(TextQuery, ReadsPartialDescriptions) {
  EXPECT_EQ(TextureNames(ParseTextQuery("blue and yellow stripes", V())),
            Names{"yellow and blue stripe"});
  EXPECT_EQ(TextureNames(ParseTextQuery("a striped red and green block", V())),
            Names{"red and green stripe"});
  // two colours, no pattern: both patterns of that pair
  EXPECT_EQ(TextureNames(ParseTextQuery("the red and yellow thing", V())),
            (Names{"red and yellow stripe", "red and yellow polka dot"}));
  EXPECT_TRUE(ParseTextQuery("a purple elephant", V()).kinds.empty());
  EXPECT_TRUE(ParseTextQuery("something shiny", V()).Empty());
}

// a kind's footprint drawn in a flat colour on the table, turned by `yaw`, at (row, col)
Crop Drawn(const std::string& kind, const std::string& texture, double yaw, int row, int col) {
  constexpr int kShift = 4;                                // vertices with 4 fractional bits
  constexpr double kPixelsPerMetre = 256 * (1 << kShift);  // the top view's scale
  Image rgb(128, 256, CV_8UC3, cv::Scalar(50, 50, 50));
  Mask mask = Mask::zeros(128, 256, CV_8UC1);
  for (const assets::Polygon& part : assets::KindOutline(assets::FindKind(kind), 1.0)) {
    std::vector<cv::Point> points;
    for (const assets::Vec2& v : assets::Transformed(part, yaw)) {
      points.push_back({(col << kShift) + static_cast<int>(std::lround(v.y * kPixelsPerMetre)),
                        (row << kShift) + static_cast<int>(std::lround(v.x * kPixelsPerMetre))});
    }
    cv::fillConvexPoly(mask, points, 255, cv::LINE_8, kShift);
  }
  cv::Vec3b c = assets::FindTexture(texture).rgb;
  rgb.setTo(cv::Scalar(c[0], c[1], c[2]), mask);
  return MakeCrops(Frame{.rgb = rgb}, {mask})[0];
}

TEST(Descriptors, AlikeWhenTheObjectTurns) {
  for (const char* kind : {"heart", "letter R", "cross", "L-shaped block"}) {
    Crop a = Drawn(kind, "red", 0, 64, 64), b = Drawn(kind, "red", 1.1, 64, 128);
    Descriptor da = Describe(a), db = Describe(b);
    EXPECT_GT(ColourSimilarity(da.colour, db.colour), 0.95) << kind;
    EXPECT_GT(ShapeSimilarity(da.shape, db.shape, true), 0.4) << kind;
    Descriptor other = Describe(Drawn("pentagon", "red", 0.3, 64, 190));
    EXPECT_GT(ShapeSimilarity(da.shape, db.shape, true),
              ShapeSimilarity(da.shape, other.shape, true))
        << kind;
  }
}

TEST(FeaturesRetriever, ImageAndTextQueries) {
  std::vector<Crop> crops = {
      Drawn("heart", "green", 0.4, 40, 40), Drawn("heart", "red", 2.0, 40, 120),
      Drawn("pentagon", "red", 0.9, 90, 200), Drawn("bowl", "blue", 0, 64, 128)};
  auto r = MakeFeaturesRetriever();
  Crop query = Drawn("heart", "red", 0, 64, 64);
  EXPECT_EQ(Retrieve(*r, crops, Query::Image(query)), 1);
  EXPECT_EQ(Retrieve(*r, crops, Query::Text("the red heart")), 1);
  EXPECT_EQ(Retrieve(*r, crops, Query::Text("the red pentagon")), 2);
  EXPECT_EQ(Retrieve(*r, crops, Query::Text("the green object")), 0);
  EXPECT_EQ(Retrieve(*r, crops, Query::Text("blue bowl")), 3);
}

// descriptors are kept by crop content: a crop described before scores as it did, and a crop
// whose pixels changed in place (same buffer, same box) is described anew, never answered from
// what it showed before
TEST(FeaturesRetriever, KeptDescriptorsFollowTheCropsPixels) {
  auto r = MakeFeaturesRetriever();
  std::vector<Crop> crops = {Drawn("heart", "red", 0.7, 64, 64),
                             Drawn("pentagon", "blue", 0.2, 64, 180)};
  std::vector<double> first = r->Scores(crops, Query::Text("the red heart"));
  EXPECT_EQ(r->Scores(crops, Query::Text("the red heart")), first);
  EXPECT_GT(first[0], first[1]);
  cv::Vec3b green = assets::FindTexture("green").rgb;
  crops[0].image.setTo(cv::Scalar(green[0], green[1], green[2]), crops[0].mask);
  EXPECT_LT(r->Scores(crops, Query::Text("the red heart"))[0], first[0]);
  EXPECT_EQ(Retrieve(*r, crops, Query::Text("the green heart")), 0);
  // it scores as a heart drawn green from the start does
  Crop drawn_green = Drawn("heart", "green", 0.7, 64, 64);
  EXPECT_EQ(r->Scores({crops[0]}, Query::Text("the green heart")),
            r->Scores({drawn_green}, Query::Text("the green heart")));
  EXPECT_EQ(r->Scores({crops[1]}, Query::Image(crops[0])),
            r->Scores({crops[1]}, Query::Image(drawn_green)));
}

// many text queries at once score as each does alone, whatever they ask of the same crops
TEST(FeaturesRetriever, TextQueriesTogetherScoreAsEachAlone) {
  std::vector<Crop> crops = {Drawn("heart", "green", 0.4, 40, 40),
                             Drawn("pentagon", "red", 0.9, 90, 200),
                             Drawn("bowl", "blue", 0, 64, 128)};
  auto r = MakeFeaturesRetriever();
  Names texts = {"red", "the green heart", "bowl", "polka dot", "blue pentagon", "red"};
  std::vector<std::vector<double>> together = r->TextScores(crops, texts);
  ASSERT_EQ(together.size(), texts.size());
  for (size_t i = 0; i < texts.size(); ++i) {
    EXPECT_EQ(together[i], r->Scores(crops, Query::Text(texts[i]))) << texts[i];
  }
  EXPECT_THROW(r->TextScores(crops, {"red", "xyzzy"}), NoMatch);
}

// a neutral-grey image shows a shape: the crop of that shape wins whatever it wears, while a
// coloured query of the same shape still goes by its colours
TEST(FeaturesRetriever, AnUntexturedImageQueryMeansItsShape) {
  std::vector<Crop> crops = {Drawn("pentagon", "red", 0.9, 40, 40),
                             Drawn("heart", "blue", 2.0, 40, 120),
                             Drawn("cross", "red", 0.3, 90, 200)};
  auto r = MakeFeaturesRetriever();
  std::string grey(assets::kNeutralTexture);
  EXPECT_EQ(Retrieve(*r, crops, Query::Image(Drawn("heart", grey, 0, 64, 64))), 1);
  EXPECT_EQ(Retrieve(*r, crops, Query::Image(Drawn("cross", grey, 1.0, 64, 64))), 2);
  EXPECT_EQ(Retrieve(*r, crops, Query::Image(Drawn("pentagon", grey, 0.4, 64, 64))), 0);
  // a red heart is more like the red shapes than like the blue heart
  EXPECT_NE(Retrieve(*r, crops, Query::Image(Drawn("heart", "red", 0, 64, 64))), 1);
}

// `crop` with a hole of a pixel every `step` pixels inside its mask, as a texture's speckle or a
// pallet's slats leave the segmenter's mask of an object seen from above
Crop Speckled(Crop crop, int step) {
  for (int r = step / 2; r < crop.mask.rows; r += step) {
    for (int c = step / 2; c < crop.mask.cols; c += step) {
      bool inside = crop.mask.at<uint8_t>(r - 1, c) && crop.mask.at<uint8_t>(r + 1, c) &&
                    crop.mask.at<uint8_t>(r, c - 1) && crop.mask.at<uint8_t>(r, c + 1);
      if (inside) crop.mask.at<uint8_t>(r, c) = 0;
    }
  }
  return crop;
}

// every kind of the catalogue, L3's novel ones among them, is found by its neutral-grey image
// among all the kinds turned and speckled with holes: the outline needs no model of the shape,
// and the holes a texture punches in a mask do not count (the shorter block, a block's footprint
// lower, looks the same from above; the line is a sweeping prop)
TEST(FeaturesRetriever, AnUntexturedImageFindsEveryKindByItsOutlineWhateverItsHoles) {
  std::vector<std::string> kinds;
  for (const assets::ObjectKind& k : assets::Kinds()) {
    if (k.name != "line" && k.name != "shorter block") kinds.push_back(k.name);
  }
  std::vector<Crop> crops;
  for (size_t i = 0; i < kinds.size(); ++i) {
    crops.push_back(Speckled(Drawn(kinds[i], "red", 0.3 + 0.7 * i, 64, 128), 4));
  }
  auto r = MakeFeaturesRetriever();
  std::string grey(assets::kNeutralTexture);
  for (size_t i = 0; i < kinds.size(); ++i) {
    int found = Retrieve(*r, crops, Query::Image(Drawn(kinds[i], grey, 0, 64, 64)));
    EXPECT_EQ(kinds[found], kinds[i]);
  }
}

TEST(FeaturesRetriever, NeverReturnsAnExcludedCropEvenWhenScoresAreClose) {
  // two copies of the query: equal scores
  std::vector<Crop> crops = {Drawn("cross", "yellow", 0.2, 40, 40),
                             Drawn("cross", "yellow", 0.2, 90, 200),
                             Drawn("cross", "orange", 0.2, 64, 128)};
  auto r = MakeFeaturesRetriever();
  Crop query = Drawn("cross", "yellow", 0.2, 64, 64);
  int first = Retrieve(*r, crops, Query::Image(query));
  int second = Retrieve(*r, crops, Query::Image(query), {first});
  EXPECT_NE(first, second);
  EXPECT_NE(second, 2);
  EXPECT_NE(Retrieve(*r, crops, Query::Text("the yellow cross"), {first}), first);
  // with both taken, the orange cross is no yellow one: nothing fits
  EXPECT_THROW(Retrieve(*r, crops, Query::Image(query), {0, 1}), NoMatch);
  EXPECT_THROW(Retrieve(*r, crops, Query::Text("the yellow cross"), {0, 1}), NoMatch);
  EXPECT_EQ(Retrieve(*r, crops, Query::Text("the orange cross"), {0, 1}), 2);
}

// `crop` squeezed across to `factor` of its width, as an object tilted steeply away from the
// top camera is foreshortened
Crop Foreshortened(Crop crop, double factor) {
  cv::Size size(std::max(1, static_cast<int>(crop.mask.cols * factor)), crop.mask.rows);
  cv::resize(crop.image, crop.image, size, 0, 0, cv::INTER_NEAREST);
  cv::resize(crop.mask, crop.mask, size, 0, 0, cv::INTER_NEAREST);
  crop.box.width = size.width;
  return crop;
}

// a letter tilted so steeply that its outline is unlike its upright image is found by its hues
// when no other object's hues come near, and refused when another object shares them
TEST(FeaturesRetriever, FindsASteeplyTiltedObjectByItsHuesOnlyWhenTheyAreUnambiguous) {
  Crop query = Drawn("letter A", "red", 0, 64, 64);
  std::vector<Crop> crops = {Drawn("bowl", "blue", 0, 40, 40), Drawn("bowl", "green", 0, 40, 120),
                             Drawn("block", "yellow", 0.5, 90, 200),
                             Foreshortened(Drawn("letter A", "red", 1.2, 90, 60), 0.25)};
  auto r = MakeFeaturesRetriever();
  EXPECT_EQ(Retrieve(*r, crops, Query::Image(query)), 3);
  // its outline alone matches no crop: the hues chose it
  Descriptor q = Describe(query), tilted = Describe(crops[3]);
  EXPECT_LT(ShapeSimilarity(q.shape, tilted.shape, true), 0.01);
  // another tilted object of the letter's hues: refused, not guessed between
  crops.push_back(Foreshortened(Drawn("letter V", "red", 0.4, 40, 200), 0.3));
  EXPECT_THROW(Retrieve(*r, crops, Query::Image(query)), NoMatch);
  // a red bowl, many times the letter's size, is another object: the tilted letter is taken
  crops.back() = Drawn("bowl", "red", 0, 90, 140);
  EXPECT_EQ(Retrieve(*r, crops, Query::Image(query)), 3);
}

TEST(FeaturesRetriever, SaysWhenNothingMatches) {
  std::vector<Crop> crops = {Drawn("heart", "red", 0, 40, 40), Drawn("block", "red", 0, 64, 128)};
  auto r = MakeFeaturesRetriever();
  try {
    Retrieve(*r, crops, Query::Image(Drawn("heart", "blue", 0, 64, 64)));
    FAIL() << "a blue heart is not here";
  } catch (const NoMatch& e) {
    EXPECT_STREQ(e.what(), "no object matches the query image");
  }
  try {
    Retrieve(*r, crops, Query::Text("something shiny"));
    FAIL() << "the words name nothing";
  } catch (const NoMatch& e) {
    EXPECT_STREQ(e.what(),
                 "'something shiny' names no colour, texture or shape the retriever knows");
  }
  EXPECT_THROW(Retrieve(*r, crops, Query::Text("the cyan ring")), NoMatch);
}

TEST(FeaturesRetriever, MatchesScenesByHungarianOnSimilarity) {
  std::vector<Crop> scene = {Drawn("heart", "red", 0.5, 40, 40),
                             Drawn("cross", "green", 0, 90, 200)};
  std::vector<Crop> workspace = {Drawn("cross", "green", 1.0, 40, 60),
                                 Drawn("round", "blue", 0, 64, 128),
                                 Drawn("heart", "red", 2.5, 90, 190)};
  auto r = MakeFeaturesRetriever();
  std::vector<std::vector<double>> s = r->Similarity(scene, workspace);
  ASSERT_EQ(s.size(), 2u);
  ASSERT_EQ(s[0].size(), 3u);
  EXPECT_GT(s[0][2], s[0][0]);
  EXPECT_GT(s[1][0], s[1][2]);
  EXPECT_EQ(s[0][1], 0);  // red and blue share nothing
}

}  // namespace

namespace {

template <typename Entry>
bool Knows(const std::vector<Entry>& entries, const std::string& name) {
  return std::any_of(entries.begin(), entries.end(),
                     [&](const Entry& e) { return e.name == name; });
}

// the kinds and textures a level's sets draw from
std::vector<std::string> KindsOf(assets::Level level) {
  const assets::LevelSets& s = assets::LevelPartition(level);
  std::vector<std::string> out = s.dragged_objects;
  out.insert(out.end(), s.base_objects.begin(), s.base_objects.end());
  return out;
}
std::vector<std::string> TexturesOf(assets::Level level) {
  const assets::LevelSets& s = assets::LevelPartition(level);
  std::vector<std::string> out = s.dragged_textures;
  out.insert(out.end(), s.base_textures.begin(), s.base_textures.end());
  return out;
}

}  // namespace

// --retriever-vocabulary l1l2: every texture and kind L1 and L2 draw, none that only L3 does
TEST(Vocabulary, TheTrainingVocabularyKnowsNoTextureOrShapeOnlyL3Shows) {
  const Vocabulary& t = TrainingVocabulary();
  ASSERT_EQ(assets::NovelTextures().size(), 10u);
  for (const std::string& novel : assets::NovelTextures()) {
    EXPECT_TRUE(Knows(V().textures, novel)) << novel;
    EXPECT_FALSE(Knows(t.textures, novel)) << novel;
    EXPECT_FALSE(Knows(t.textures, "dark " + novel)) << novel;
  }
  // L3's objects are all novel ones
  for (const std::string& kind : KindsOf(assets::Level::kL3)) {
    EXPECT_FALSE(Knows(t.kinds, kind)) << kind;
  }
  for (assets::Level level : {assets::Level::kL1, assets::Level::kL2}) {
    for (const std::string& texture : TexturesOf(level)) {
      EXPECT_TRUE(Knows(t.textures, texture)) << texture;
      // novel_adj's darker one, where the catalogue has it
      std::string dark = "dark " + texture;
      EXPECT_EQ(Knows(t.textures, dark), Knows(V().textures, dark)) << texture;
    }
    for (const std::string& kind : KindsOf(level)) EXPECT_TRUE(Knows(t.kinds, kind)) << kind;
  }
  // the kinds tasks bring themselves at L1 and L2 (sweeps, same_shape's shorter block)
  for (const char* kind : {"small block", "shorter block", "three-sided rectangle", "line"}) {
    EXPECT_TRUE(Knows(t.kinds, kind)) << kind;
  }
  // colour words that name no known texture any more are not read
  EXPECT_EQ(std::count(t.colours.begin(), t.colours.end(), "orange"), 0);
  EXPECT_EQ(std::count(t.colours.begin(), t.colours.end(), "pink"), 0);
  EXPECT_EQ(std::count(t.colours.begin(), t.colours.end(), "red"), 1);
}

// words outside the vocabulary are passed over; a text of none the retriever knows is NoMatch
TEST(FeaturesRetriever, TheTrainingVocabularyReadsOnlyTheWordsItKnows) {
  const Vocabulary& t = TrainingVocabulary();
  TextQuery q = ParseTextQuery("the red and green stripe heart", t);
  EXPECT_EQ(TextureNames(q, t), Names{"red"});  // the first known name
  EXPECT_EQ(KindNames(q, t), Names{"heart"});
  q = ParseTextQuery("the magma heart", t);
  EXPECT_TRUE(q.textures.empty());  // any texture
  EXPECT_EQ(KindNames(q, t), Names{"heart"});
  EXPECT_TRUE(ParseTextQuery("the letter R", t).Empty());  // L3's letter
  EXPECT_FALSE(ParseTextQuery("the letter R", V()).Empty());

  std::vector<Crop> crops = {Drawn("heart", "magma", 0.4, 40, 40),
                             Drawn("heart", "red", 2.0, 40, 120),
                             Drawn("cross", "red", 0.3, 90, 200)};
  auto trained = MakeRetriever("features", {}, "l1l2");
  EXPECT_EQ(&trained->vocabulary(), &t);
  // what it knows it finds as before
  EXPECT_EQ(Retrieve(*trained, crops, Query::Text("the red heart")), 1);
  EXPECT_EQ(Retrieve(*trained, crops, Query::Text("the red cross")), 2);
  // "magma" is a texture to the whole catalogue, a word passed over to L1 and L2's
  EXPECT_FALSE(ParseTextQuery("the magma object", V()).textures.empty());
  EXPECT_NE(Retrieve(*trained, crops, Query::Text("the magma heart")), 2);  // a heart
  try {
    Retrieve(*trained, crops, Query::Text("the magma star"));
    FAIL() << "neither magma nor star is known";
  } catch (const NoMatch& e) {
    EXPECT_STREQ(e.what(),
                 "'the magma star' names no colour, texture or shape the retriever knows");
  }
}

TEST(FeaturesRetriever, AVocabularyIsAllOrL1l2AndForTheFeaturesRetrieverOnly) {
  EXPECT_EQ(&MakeRetriever("features")->vocabulary(), &CatalogueVocabulary());
  EXPECT_EQ(&MakeRetriever("oracle")->vocabulary(), &CatalogueVocabulary());
  EXPECT_EQ(&MakeRetriever("features", {}, "all")->vocabulary(), &CatalogueVocabulary());
  auto refused = [](const std::string& retriever, const std::string& vocabulary) {
    try {
      MakeRetriever(retriever, {}, vocabulary);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("not refused");
  };
  EXPECT_EQ(refused("features", "L1L2"),
            "unknown retriever vocabulary 'L1L2'; accepted: all, l1l2");
  EXPECT_EQ(refused("features", ""), "unknown retriever vocabulary ''; accepted: all, l1l2");
  EXPECT_EQ(refused("oracle", "l1l2"),
            "--retriever-vocabulary l1l2 is for --retriever features only");
}

}  // namespace i2a::perception
