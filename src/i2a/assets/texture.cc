#include "i2a/assets/texture.h"

#include <map>
#include <mutex>

#include "i2a/core/error.h"

namespace i2a::assets {
namespace {

struct NamedColour {
  const char* name;
  cv::Vec3b rgb;
};

// VIMA's flat colours (RGB 0-255)
const NamedColour kColours[] = {
    {"blue", {78, 121, 167}},   {"red", {255, 87, 89}},    {"green", {89, 169, 79}},
    {"orange", {242, 142, 43}}, {"yellow", {237, 201, 72}}, {"purple", {176, 122, 161}},
    {"pink", {255, 157, 167}},  {"cyan", {118, 183, 178}}, {"olive", {128, 128, 0}},
};

struct Catalogue {
  std::vector<Texture> textures;
  std::map<std::string, size_t, std::less<>> index;
  std::vector<std::string> names;
  std::vector<std::string> colours;
};

void Add(Catalogue& c, Texture t) {
  c.index[t.name] = c.textures.size();
  c.names.push_back(t.name);
  c.textures.push_back(std::move(t));
}

Catalogue Build() {
  Catalogue c;
  for (const NamedColour& nc : kColours) {
    Texture t;
    t.name = nc.name;
    t.is_flat = true;
    t.rgb = nc.rgb;
    c.colours.push_back(t.name);
    Add(c, std::move(t));
  }
  return c;
}

const Catalogue& Get() {
  static const Catalogue catalogue = Build();
  return catalogue;
}

}  // namespace

const Texture& FindTexture(std::string_view name) {
  const Catalogue& c = Get();
  auto it = c.index.find(name);
  if (it == c.index.end()) {
    std::string known;
    for (const std::string& n : c.names) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown texture '" + std::string(name) + "'; known textures: " + known);
  }
  return c.textures[it->second];
}

const std::vector<std::string>& TextureNames() { return Get().names; }
const std::vector<std::string>& ColourNames() { return Get().colours; }

}  // namespace i2a::assets
