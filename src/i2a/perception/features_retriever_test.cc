// The features retriever: reading text queries, descriptors unchanged by turning an object,
// image and text queries on drawn catalogue footprints, exclusions and NoMatch.
#include "i2a/perception/features_retriever.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "i2a/assets/catalogue.h"
#include "i2a/assets/texture.h"
#include "i2a/perception/descriptors.h"
#include "i2a/perception/text_query.h"

namespace i2a::perception {
namespace {

const Vocabulary& V() { return CatalogueVocabulary(); }

std::vector<std::string> TextureNames(const TextQuery& q) {
  std::vector<std::string> names;
  for (int i : q.textures) names.push_back(V().textures[i].name);
  return names;
}

std::vector<std::string> KindNames(const TextQuery& q) {
  std::vector<std::string> names;
  for (int i : q.kinds) names.push_back(V().kinds[i].name);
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
}  // namespace i2a::perception
