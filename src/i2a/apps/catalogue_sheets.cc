#include "i2a/apps/catalogue_sheets.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "i2a/assets/catalogue.h"
#include "i2a/assets/texture.h"
#include "i2a/core/error.h"
#include "i2a/tasks/sampling.h"
#include "i2a/world/world.h"

namespace i2a::apps {
namespace {

// 0.65 mm per pixel: a dragged object's window fills its tile without being enlarged
constexpr int kRenderScale = 6;
// every dragged kind is shown in a window this wide, so their sizes compare; larger kinds get
// a window a little wider than their footprint
constexpr double kMinObjectWindow = 0.14;
constexpr double kWindowMargin = 1.15;
// a block is 7 cm across: its window leaves a rim of black around it
constexpr double kTextureWindow = 0.10;
constexpr int kObjectTilePx = 192;
constexpr int kTextureTilePx = 128;
constexpr int kObjectColumns = 4;
constexpr int kTextureColumns = 6;

constexpr int kGap = 6;
constexpr int kLineHeight = 18;
constexpr double kFontScale = 0.45;
const cv::Scalar kBackground(64, 64, 64);
const cv::Scalar kCaptionColour(240, 240, 240);

// the textures object kinds cycle through: a flat colour, a stripe, a polka dot, an image
const std::vector<std::string>& ObjectTextures() {
  static const std::vector<std::string> textures = {"red", "yellow and blue stripe",
                                                    "green and purple polka dot", "brick"};
  return textures;
}

struct Views {
  Image top, front;
};

// the square of `side` pixels centred on the object's pixels in `view`, black where it leaves
// the image, resized to `tile_px`
Image CropAround(const world::View& view, int side, int tile_px, const std::string& what) {
  cv::Rect box = cv::boundingRect(view.segmentation);
  if (box.empty()) throw Error("the " + what + " renders no pixels");
  cv::Rect window(box.x + box.width / 2 - side / 2, box.y + box.height / 2 - side / 2, side, side);
  Image crop(side, side, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::Rect inside = window & cv::Rect(0, 0, view.rgb.cols, view.rgb.rows);
  view.rgb(inside).copyTo(crop(inside - window.tl()));
  Image tile;
  cv::resize(crop, tile, {tile_px, tile_px}, 0, 0, cv::INTER_AREA);
  return tile;
}

// the object alone in its own world, as a prompt image shows it, both views cropped to a
// window `window_m` metres wide around it
Views RenderAlone(const world::ObjectSpec& object, double window_m, int tile_px) {
  world::World w(tasks::ObjectAssetScene(object), {.scale = kRenderScale});
  double metres_per_pixel = w.camera(world::ViewName::kTop).metres_per_pixel;
  int side = static_cast<int>(std::lround(window_m / metres_per_pixel));
  std::string what = object.texture + " " + object.kind;
  return {CropAround(w.Render(world::ViewName::kTop), side, tile_px, what),
          CropAround(w.Render(world::ViewName::kFront), side, tile_px, what)};
}

// one sheet cell: the top and front views side by side over a caption of one or more lines
Image Cell(const Views& views, const std::vector<std::string>& caption) {
  int tile = views.top.cols;
  int height = tile + static_cast<int>(caption.size()) * kLineHeight + kGap;
  Image cell(height, 2 * tile + kGap, CV_8UC3, kBackground);
  views.top.copyTo(cell(cv::Rect(0, 0, tile, tile)));
  views.front.copyTo(cell(cv::Rect(tile + kGap, 0, tile, tile)));
  for (size_t i = 0; i < caption.size(); ++i) {
    cv::Point origin(2, tile + (static_cast<int>(i) + 1) * kLineHeight - 4);
    cv::putText(cell, caption[i], origin, cv::FONT_HERSHEY_SIMPLEX, kFontScale, kCaptionColour, 1,
                cv::LINE_AA);
  }
  return cell;
}

// cells of one size in rows of `columns`, on the sheet background
Image Grid(const std::vector<Image>& cells, int columns) {
  int cell_w = cells.front().cols + kGap, cell_h = cells.front().rows + kGap;
  int rows = (static_cast<int>(cells.size()) + columns - 1) / columns;
  Image sheet(rows * cell_h + kGap, columns * cell_w + kGap, CV_8UC3, kBackground);
  for (size_t i = 0; i < cells.size(); ++i) {
    int left = kGap + static_cast<int>(i) % columns * cell_w;
    int top = kGap + static_cast<int>(i) / columns * cell_h;
    cells[i].copyTo(sheet(cv::Rect(left, top, cells[i].cols, cells[i].rows)));
  }
  return sheet;
}

double ObjectWindow(const assets::ObjectKind& kind) {
  assets::Vec2 extent = kind.footprint_max - kind.footprint_min;
  return std::max(kMinObjectWindow, kWindowMargin * std::max(extent.x, extent.y));
}

std::string WindowCaption(const std::string& texture, double window_m) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s, %.0f cm across", texture.c_str(), window_m * 100);
  return buf;
}

}  // namespace

Image ObjectSheet() {
  const std::vector<assets::ObjectKind>& kinds = assets::Kinds();
  std::vector<Image> cells;
  for (size_t i = 0; i < kinds.size(); ++i) {
    const assets::ObjectKind& kind = kinds[i];
    const std::string& texture = ObjectTextures()[i % ObjectTextures().size()];
    double window = ObjectWindow(kind);
    world::ObjectSpec object = tasks::MakeObject(kind.name, kind.name, texture, {}, 0, true);
    cells.push_back(Cell(RenderAlone(object, window, kObjectTilePx),
                         {kind.name, WindowCaption(texture, window)}));
  }
  return Grid(cells, kObjectColumns);
}

Image TextureBlockSheet() {
  std::vector<Image> cells;
  for (const std::string& texture : assets::TextureNames()) {
    world::ObjectSpec block = tasks::MakeObject(texture, "block", texture, {}, 0, true);
    cells.push_back(Cell(RenderAlone(block, kTextureWindow, kTextureTilePx), {texture}));
  }
  return Grid(cells, kTextureColumns);
}

}  // namespace i2a::apps
