#include "arrays.h"

#include <vector>

#include "i2a/core/error.h"

namespace i2a::python {
namespace {

// the array over `image`'s pixels, owning a reference to them
py::array Over(const cv::Mat& image, py::dtype dtype, std::vector<py::ssize_t> shape,
               std::vector<py::ssize_t> strides) {
  auto* kept = new cv::Mat(image);
  py::capsule owner(kept, [](void* p) { delete static_cast<cv::Mat*>(p); });
  py::array out(dtype, std::move(shape), std::move(strides), image.data, owner);
  out.attr("setflags")(py::arg("write") = false);
  return out;
}

py::dtype DtypeOf(const cv::Mat& image) {
  switch (image.depth()) {
    case CV_8U:
      return py::dtype::of<uint8_t>();
    case CV_32F:
      return py::dtype::of<float>();
    default:
      throw Error("no numpy type for an image of OpenCV depth " + std::to_string(image.depth()));
  }
}

}  // namespace

py::array ChannelsFirst(const cv::Mat& image) {
  const py::ssize_t h = image.rows, w = image.cols, step = static_cast<py::ssize_t>(image.step);
  return Over(image, py::dtype::of<uint8_t>(), {3, h, w}, {1, step, 3});
}

py::array ChannelsLast(const cv::Mat& image) {
  const py::ssize_t h = image.rows, w = image.cols, step = static_cast<py::ssize_t>(image.step);
  return Over(image, py::dtype::of<uint8_t>(), {h, w, 3}, {step, 3, 1});
}

py::array Plain(const cv::Mat& image, bool leading_one) {
  const py::ssize_t h = image.rows, w = image.cols, step = static_cast<py::ssize_t>(image.step);
  const py::ssize_t item = static_cast<py::ssize_t>(image.elemSize1());
  if (leading_one) return Over(image, DtypeOf(image), {1, h, w}, {h * step, step, item});
  return Over(image, DtypeOf(image), {h, w}, {step, item});
}

cv::Mat ImageFromArray(const py::array& array, const std::string& what) {
  if (!py::isinstance<py::array_t<uint8_t>>(array) || array.ndim() != 3 || array.shape(2) != 3) {
    std::string shape;
    for (py::ssize_t i = 0; i < array.ndim(); ++i) {
      shape += (i ? ", " : "") + std::to_string(array.shape(i));
    }
    throw InputError(what + " must be an (H, W, 3) uint8 RGB array, got shape (" + shape + ") of " +
                     py::str(array.dtype()).cast<std::string>());
  }
  auto contiguous = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>::ensure(array);
  cv::Mat view(static_cast<int>(array.shape(0)), static_cast<int>(array.shape(1)), CV_8UC3,
               const_cast<uint8_t*>(contiguous.data()));
  // a temporary contiguous copy dies with `contiguous`: the image then needs its own pixels
  return contiguous.ptr() == array.ptr() ? view : view.clone();
}

}  // namespace i2a::python
