#include "i2a/trace/gif.h"

#include <gif_lib.h>

#include <cstring>
#include <memory>

#include "i2a/core/error.h"

namespace i2a::trace {
namespace {

struct GifCloser {
  void operator()(GifFileType* gif) const { EGifCloseFile(gif, nullptr); }
};

void Check(int status, const std::string& path, const char* what) {
  if (status == GIF_ERROR) throw Error("cannot write " + path + ": " + what);
}

// the loop-forever block browsers read (NETSCAPE2.0, zero repetitions)
void PutLoop(GifFileType* gif, const std::string& path) {
  const unsigned char app[] = "NETSCAPE2.0";
  const unsigned char loop[] = {1, 0, 0};
  Check(EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE), path, "loop block");
  Check(EGifPutExtensionBlock(gif, 11, app), path, "loop block");
  Check(EGifPutExtensionBlock(gif, 3, loop), path, "loop block");
  Check(EGifPutExtensionTrailer(gif), path, "loop block");
}

void PutFrame(GifFileType* gif, const Image& rgb, int delay_cs, const std::string& path) {
  int w = rgb.cols, h = rgb.rows;
  size_t n = static_cast<size_t>(w) * h;
  std::vector<GifByteType> r(n), g(n), b(n), indices(n);
  for (int y = 0; y < h; ++y) {
    const cv::Vec3b* row = rgb.ptr<cv::Vec3b>(y);
    for (int x = 0; x < w; ++x) {
      size_t i = static_cast<size_t>(y) * w + x;
      r[i] = row[x][0];
      g[i] = row[x][1];
      b[i] = row[x][2];
    }
  }
  // median cut to the frame's own palette
  int colours = 256;
  GifColorType palette[256];
  Check(GifQuantizeBuffer(w, h, &colours, r.data(), g.data(), b.data(), indices.data(), palette),
        path, "colour reduction");
  std::unique_ptr<ColorMapObject, decltype(&GifFreeMapObject)> map(GifMakeMapObject(256, palette),
                                                                   GifFreeMapObject);
  if (!map) throw Error("cannot write " + path + ": out of memory");
  GraphicsControlBlock gcb{};
  gcb.DisposalMode = DISPOSE_DO_NOT;
  gcb.DelayTime = delay_cs;
  gcb.TransparentColor = NO_TRANSPARENT_COLOR;
  GifByteType ext[4];
  EGifGCBToExtension(&gcb, ext);
  Check(EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, ext), path, "frame delay");
  Check(EGifPutImageDesc(gif, 0, 0, w, h, false, map.get()), path, "frame");
  for (int y = 0; y < h; ++y) {
    Check(EGifPutLine(gif, indices.data() + static_cast<size_t>(y) * w, w), path, "frame");
  }
}

}  // namespace

void WriteGif(const std::string& path, const std::vector<Image>& frames, int delay_cs,
              int last_delay_cs) {
  if (frames.empty()) throw Error("cannot write " + path + ": no frames");
  int error = 0;
  std::unique_ptr<GifFileType, GifCloser> gif(EGifOpenFileName(path.c_str(), false, &error));
  if (!gif) throw Error("cannot write " + path + ": " + GifErrorString(error));
  EGifSetGifVersion(gif.get(), true);
  const cv::Size size = frames[0].size();
  Check(EGifPutScreenDesc(gif.get(), size.width, size.height, 8, 0, nullptr), path, "header");
  PutLoop(gif.get(), path);
  for (size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].size() != size || frames[i].type() != CV_8UC3) {
      throw Error("cannot write " + path + ": frame " + std::to_string(i) +
                  " differs in size or type from the first");
    }
    PutFrame(gif.get(), frames[i], i + 1 == frames.size() ? last_delay_cs : delay_cs, path);
  }
  GifFileType* raw = gif.release();
  if (EGifCloseFile(raw, &error) == GIF_ERROR) {
    throw Error("cannot write " + path + ": " + GifErrorString(error));
  }
}

int CountGifFrames(const std::string& path) {
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  if (!gif) throw InputError("cannot read GIF " + path + ": " + GifErrorString(error));
  int status = DGifSlurp(gif);
  int frames = gif->ImageCount;
  DGifCloseFile(gif, &error);
  if (status == GIF_ERROR) throw InputError("cannot read GIF " + path + ": not a complete GIF");
  return frames;
}

}  // namespace i2a::trace
