#include "i2a/core/image.h"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <fstream>
#include <opencv2/imgproc.hpp>

#include "i2a/core/error.h"

// PNG through libpng itself rather than OpenCV's imgcodecs, whose Debian build links GDAL, GDCM,
// OpenEXR, TIFF and WebP: about 140 shared libraries every process would map and relocate at
// start for the one format the project writes and reads.
namespace i2a {
namespace {

// zlib level 1, as OpenCV's PNG writer uses: these images are small and written often
constexpr int kPngCompression = 1;

void AppendBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

// libpng reports errors by longjmp; the message is kept to throw once out of it
void KeepError(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}

int PngColourType(const cv::Mat& image) {
  if (image.depth() == CV_8U && image.channels() == 1) return PNG_COLOR_TYPE_GRAY;
  if (image.depth() == CV_8U && image.channels() == 3) return PNG_COLOR_TYPE_RGB;
  throw Error("cannot encode an image of " + std::to_string(image.channels()) +
              " channels of depth " + std::to_string(image.depth()) +
              " as PNG (8-bit RGB or single-channel expected)");
}

// the PNG of `image`, or false with `error` set
bool Encode(const cv::Mat& image, std::vector<uint8_t>& out, std::string& error) {
  int colour = PngColourType(image);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, KeepError, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    error = "out of memory";
    return false;
  }
  std::vector<png_const_bytep> rows(image.rows);
  for (int r = 0; r < image.rows; ++r) rows[r] = image.ptr<uint8_t>(r);
  if (setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &out, AppendBytes, nullptr);
  png_set_compression_level(png, kPngCompression);
  png_set_IHDR(png, info, image.cols, image.rows, 8, colour, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_rows(png, info, const_cast<png_bytepp>(rows.data()));
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void WritePng(const std::string& path, const cv::Mat& image) {
  std::vector<uint8_t> bytes;
  std::string error;
  if (!Encode(image, bytes, error)) throw Error("cannot write image '" + path + "': " + error);
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw Error("cannot write image '" + path + "'");
}

Image ReadImage(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    throw InputError("cannot read image '" + path + "' as a PNG (" + png.message + ")");
  }
  png.format = PNG_FORMAT_RGB;
  Image rgb(static_cast<int>(png.height), static_cast<int>(png.width), CV_8UC3);
  if (!png_image_finish_read(&png, nullptr, rgb.data, static_cast<png_int_32>(rgb.step[0]),
                             nullptr)) {
    std::string reason = png.message;
    png_image_free(&png);
    throw InputError("cannot read image '" + path + "' as a PNG (" + reason + ")");
  }
  return rgb;
}

std::vector<uint8_t> EncodePng(const cv::Mat& image) {
  std::vector<uint8_t> bytes;
  std::string error;
  if (!Encode(image, bytes, error)) throw Error("cannot encode PNG: " + error);
  return bytes;
}

// eight pixels at a time: the rows are OR-ed together (the columns in use) and each row's
// words (whether the row is in use), loops the compiler vectorises over masks mostly zero
cv::Rect MaskBox(const Mask& mask) {
  const int words = mask.cols / 8, tail = words * 8;
  std::vector<uint64_t> used(words, 0);
  std::vector<uint8_t> column(mask.cols, 0);
  int top = -1, bottom = -1;
  for (int r = 0; r < mask.rows; ++r) {
    const uint8_t* row = mask.ptr<uint8_t>(r);
    uint64_t any = 0;
    for (int w = 0; w < words; ++w) {
      uint64_t v;
      std::memcpy(&v, row + 8 * w, 8);
      used[w] |= v;
      any |= v;
    }
    for (int c = tail; c < mask.cols; ++c) {
      column[c] |= row[c];
      any |= row[c];
    }
    if (!any) continue;
    if (top < 0) top = r;
    bottom = r;
  }
  if (top < 0) return {};
  if (tail) std::memcpy(column.data(), used.data(), tail);
  int left = 0, right = mask.cols - 1;
  while (!column[left]) ++left;
  while (!column[right]) --right;
  return {left, top, right - left + 1, bottom - top + 1};
}

double MaskIoU(const Mask& a, const Mask& b) {
  int inter = cv::countNonZero(a & b);
  int uni = cv::countNonZero(a | b);
  return uni == 0 ? 0.0 : static_cast<double>(inter) / uni;
}

Image HConcat(const std::vector<Image>& images, int gap) {
  std::vector<cv::Mat> parts;
  for (size_t i = 0; i < images.size(); ++i) {
    if (i > 0 && gap > 0) parts.push_back(cv::Mat::zeros(images[i].rows, gap, images[i].type()));
    parts.push_back(images[i]);
  }
  cv::Mat out;
  cv::hconcat(parts, out);
  return out;
}

Image VConcat(const std::vector<Image>& images, int gap) {
  std::vector<cv::Mat> parts;
  for (size_t i = 0; i < images.size(); ++i) {
    if (i > 0 && gap > 0) parts.push_back(cv::Mat::zeros(gap, images[i].cols, images[i].type()));
    parts.push_back(images[i]);
  }
  cv::Mat out;
  cv::vconcat(parts, out);
  return out;
}

}  // namespace i2a
