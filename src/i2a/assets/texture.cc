#include "i2a/assets/texture.h"

#include <algorithm>
#include <functional>
#include <map>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "i2a/assets/texture_patterns.h"
#include "i2a/core/error.h"

namespace i2a::assets {
namespace {

using patterns::Rgb;

struct NamedColour {
  const char* name;
  Rgb rgb;
};

// VIMA's flat colours (RGB 0-255)
const NamedColour kColours[] = {
    {"blue", {78, 121, 167}},   {"red", {255, 87, 89}},     {"green", {89, 169, 79}},
    {"orange", {242, 142, 43}}, {"yellow", {237, 201, 72}}, {"purple", {176, 122, 161}},
    {"pink", {255, 157, 167}},  {"cyan", {118, 183, 178}},  {"olive", {128, 128, 0}},
};

// the colours that stripes, polka dots, swirls and paisleys are made of, in VIMA's order
const char* const kPatternColours[] = {"red", "yellow", "green", "blue", "purple"};

Rgb ColourRgb(std::string_view name) {
  for (const NamedColour& c : kColours) {
    if (name == c.name) return c.rgb;
  }
  throw Error("no flat colour '" + std::string(name) + "'");
}

// how to make one texture: a flat colour, or a function drawing its pattern image
struct Recipe {
  std::string name;
  bool is_flat = false;
  Rgb rgb;
  std::function<Image()> draw;
};

Recipe Flat(std::string name, Rgb rgb) { return {std::move(name), true, rgb, nullptr}; }
Recipe Pattern(std::string name, std::function<Image()> draw) {
  return {std::move(name), false, {}, std::move(draw)};
}

// the same texture with its HSV value lowered by 0.3, named "dark <name>"
Recipe Dark(const Recipe& base) {
  if (base.is_flat) return Flat("dark " + base.name, patterns::Darken(base.rgb));
  return Pattern("dark " + base.name, [draw = base.draw] { return patterns::Darken(draw()); });
}

// every texture in catalogue order: VIMA's 49 regular textures, then the dark variants
std::vector<Recipe> MakeRecipes() {
  std::vector<Recipe> image_like = {
      Pattern("brick", patterns::Brick),
      Pattern("tiles", patterns::Tiles),
      Pattern("wooden", patterns::Wooden),
      Pattern("granite", patterns::Granite),
      Pattern("plastic", patterns::Plastic),
      Pattern("polka dot", patterns::ClassicPolkaDots),
      Pattern("checkerboard", patterns::Checkerboard),
      Pattern("tiger", patterns::Tiger),
      Pattern("magma", patterns::Magma),
      Pattern("rainbow", patterns::Rainbow),
  };
  std::vector<Recipe> stripes, dots, swirls, paisleys, colours;
  for (size_t i = 0; i < std::size(kPatternColours); ++i) {
    for (size_t j = i + 1; j < std::size(kPatternColours); ++j) {
      std::string pair = std::string(kPatternColours[i]) + " and " + kPatternColours[j];
      Rgb a = ColourRgb(kPatternColours[i]), b = ColourRgb(kPatternColours[j]);
      stripes.push_back(Pattern(pair + " stripe", [a, b] { return patterns::Stripes(a, b); }));
      dots.push_back(Pattern(pair + " polka dot", [a, b] { return patterns::PolkaDots(a, b); }));
    }
  }
  for (const char* name : kPatternColours) {
    Rgb c = ColourRgb(name);
    swirls.push_back(Pattern(std::string(name) + " swirl", [c] { return patterns::Swirl(c); }));
    paisleys.push_back(
        Pattern(std::string(name) + " paisley", [c] { return patterns::Paisley(c); }));
  }
  for (const NamedColour& c : kColours) colours.push_back(Flat(c.name, c.rgb));

  std::vector<Recipe> all;
  for (const auto* group : {&image_like, &stripes, &dots, &swirls, &paisleys, &colours}) {
    all.insert(all.end(), group->begin(), group->end());
  }
  // VIMA has dark variants of the colours, stripes, polka dots and swirls only
  for (const auto* group : {&colours, &stripes, &dots, &swirls}) {
    for (const Recipe& r : *group) all.push_back(Dark(r));
  }
  return all;
}

struct Recipes {
  std::vector<Recipe> list;
  std::map<std::string, size_t, std::less<>> index;
  std::vector<std::string> names;
  std::vector<std::string> colours;
};

const Recipes& GetRecipes() {
  static const Recipes recipes = [] {
    Recipes r;
    r.list = MakeRecipes();
    for (size_t i = 0; i < r.list.size(); ++i) {
      r.index[r.list[i].name] = i;
      r.names.push_back(r.list[i].name);
    }
    for (const NamedColour& c : kColours) r.colours.push_back(c.name);
    return r;
  }();
  return recipes;
}

// the catalogue position of a texture name; throws InputError listing the known names
size_t IndexOf(std::string_view name) {
  const Recipes& r = GetRecipes();
  auto it = r.index.find(name);
  if (it == r.index.end()) {
    std::string known;
    for (const std::string& n : r.names) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown texture '" + std::string(name) + "'; known textures: " + known);
  }
  return it->second;
}

Texture Make(const Recipe& recipe) {
  Texture t;
  t.name = recipe.name;
  t.is_flat = recipe.is_flat;
  if (recipe.is_flat) {
    t.rgb = recipe.rgb;
    return t;
  }
  t.image = recipe.draw();
  cv::Scalar mean = cv::mean(t.image);
  for (int k = 0; k < 3; ++k) t.rgb[k] = cv::saturate_cast<uchar>(mean[k]);
  return t;
}

// the cached catalogue, in the order of the recipes
const std::vector<Texture>& Catalogue() {
  static const std::vector<Texture> textures = [] {
    std::vector<Texture> all;
    for (const Recipe& r : GetRecipes().list) all.push_back(Make(r));
    return all;
  }();
  return textures;
}

// the sheet's layout
constexpr int kSheetColumns = 10;
constexpr int kSheetGap = 8;
constexpr int kLineHeight = 14;
constexpr double kFontScale = 0.38;
const cv::Scalar kSheetBackground(51, 51, 51);  // the table's grey
const cv::Scalar kCaptionColour(235, 235, 235);

// the texture as an image at the sheet's tile size, sampled at sample_px first
Image Tile(const Texture& t, int sample_px) {
  Image tile(kTextureSize, kTextureSize, CV_8UC3, cv::Scalar(t.rgb[0], t.rgb[1], t.rgb[2]));
  if (t.is_flat) return tile;
  if (sample_px == kTextureSize) return t.image.clone();
  Image small;
  cv::resize(t.image, small, cv::Size(sample_px, sample_px), 0, 0, cv::INTER_AREA);
  cv::resize(small, tile, tile.size(), 0, 0, cv::INTER_NEAREST);
  return tile;
}

// the name broken at spaces into lines no wider than `width` pixels
std::vector<std::string> WrapCaption(const std::string& name, int width) {
  std::vector<std::string> lines;
  std::string line;
  size_t start = 0;
  while (start <= name.size()) {
    size_t end = std::min(name.find(' ', start), name.size());
    std::string word = name.substr(start, end - start);
    std::string candidate = line.empty() ? word : line + " " + word;
    int baseline = 0;
    if (!line.empty() &&
        cv::getTextSize(candidate, cv::FONT_HERSHEY_SIMPLEX, kFontScale, 1, &baseline).width >
            width) {
      lines.push_back(line);
      candidate = word;
    }
    line = candidate;
    start = end + 1;
  }
  lines.push_back(line);
  return lines;
}

// kept apart from the recipes, so that neither the names nor the sheet list it
const Recipe& NeutralRecipe() {
  static const Recipe neutral = Flat(std::string(kNeutralTexture), {186, 176, 172});
  return neutral;
}

}  // namespace

const Texture& FindTexture(std::string_view name) {
  if (name == kNeutralTexture) {
    static const Texture neutral = Make(NeutralRecipe());
    return neutral;
  }
  return Catalogue()[IndexOf(name)];
}

Texture GenerateTexture(std::string_view name) {
  if (name == kNeutralTexture) return Make(NeutralRecipe());
  return Make(GetRecipes().list[IndexOf(name)]);
}

const std::vector<std::string>& TextureNames() { return GetRecipes().names; }
const std::vector<std::string>& ColourNames() { return GetRecipes().colours; }

Image TextureSheet(int sample_px) {
  if (sample_px < 1 || sample_px > kTextureSize) {
    throw InputError("texture sheet sample size must be 1 to " + std::to_string(kTextureSize) +
                     " pixels, got " + std::to_string(sample_px));
  }
  const std::vector<Texture>& all = Catalogue();
  std::vector<std::vector<std::string>> captions;
  size_t caption_lines = 1;
  for (const Texture& t : all) {
    captions.push_back(WrapCaption(t.name, kTextureSize));
    caption_lines = std::max(caption_lines, captions.back().size());
  }
  int cell_w = kTextureSize + kSheetGap;
  int cell_h = kTextureSize + static_cast<int>(caption_lines) * kLineHeight + kSheetGap;
  int rows = (static_cast<int>(all.size()) + kSheetColumns - 1) / kSheetColumns;
  Image sheet(rows * cell_h + kSheetGap, kSheetColumns * cell_w + kSheetGap, CV_8UC3,
              kSheetBackground);
  for (size_t i = 0; i < all.size(); ++i) {
    int left = kSheetGap + static_cast<int>(i % kSheetColumns) * cell_w;
    int top = kSheetGap + static_cast<int>(i / kSheetColumns) * cell_h;
    Tile(all[i], sample_px).copyTo(sheet(cv::Rect(left, top, kTextureSize, kTextureSize)));
    const std::vector<std::string>& lines = captions[i];
    for (size_t k = 0; k < lines.size(); ++k) {
      cv::Point origin(left, top + kTextureSize + (static_cast<int>(k) + 1) * kLineHeight - 3);
      cv::putText(sheet, lines[k], origin, cv::FONT_HERSHEY_SIMPLEX, kFontScale, kCaptionColour, 1,
                  cv::LINE_AA);
    }
  }
  return sheet;
}

}  // namespace i2a::assets
