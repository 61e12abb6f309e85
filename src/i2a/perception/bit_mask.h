// A binary mask as bits, a run of 64-bit words per row, for measures that dilate masks with
// small discs and count what they cover, over and over (the classic segmenter's split of a piece
// into objects): a dilation is shifts and ORs of whole words, a count a popcount. Dilated gives
// exactly what cv::dilate gives (pixels off the mask count as unset).
//
//   perception::BitMask near = perception::BitMask::Of(mask).Dilated(disc);
//   int covered = (near &= perception::BitMask::Of(piece)).Count();
//   Mask again = near.ToMask();  // 255 where set
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "i2a/core/image.h"

namespace i2a::perception {

class BitMask {
 public:
  BitMask(int rows, int cols)
      : rows_(rows), cols_(cols), words_((cols + 63) / 64), bits_(rows * words_, 0) {}

  // a mask for each label 0 .. n - 1 of a label image (a pixel below 0 has none), in one walk
  static std::vector<BitMask> OfClasses(const cv::Mat1i& label, int n) {
    std::vector<BitMask> out(n, BitMask(label.rows, label.cols));
    for (int r = 0; r < label.rows; ++r) {
      const int* l = label[r];
      for (int c = 0; c < label.cols; ++c) {
        if (l[c] >= 0) out[l[c]].Set(r, c);
      }
    }
    return out;
  }

  // the pixels of a CV_8UC1 mask that are not zero
  static BitMask Of(const Mask& mask) {
    BitMask out(mask.rows, mask.cols);
    for (int r = 0; r < mask.rows; ++r) {
      const uint8_t* m = mask.ptr<uint8_t>(r);
      for (int c = 0; c < mask.cols; ++c) {
        if (m[c]) out.Set(r, c);
      }
    }
    return out;
  }

  void Set(int r, int c) { bits_[r * words_ + c / 64] |= uint64_t{1} << (c % 64); }

  // the dilation by `kernel`: a structuring element of odd size under 128, symmetric about its
  // centre, each row a run of pixels centred on the middle column (a disc, a cross, a square)
  BitMask Dilated(const Mask& kernel) const {
    const int reach = kernel.rows / 2;
    std::vector<int> half(kernel.rows, -1);  // by kernel row: its run's half width, -1 if none
    int widest = 0;
    for (int k = 0; k < kernel.rows; ++k) {
      const uint8_t* row = kernel.ptr<uint8_t>(k);
      for (int c = 0; c <= kernel.cols / 2 && half[k] < 0; ++c) {
        if (row[c]) half[k] = kernel.cols / 2 - c;
      }
      widest = std::max(widest, half[k]);
    }
    // each row dilated sideways by every half width up to the widest
    std::vector<BitMask> sideways;
    sideways.reserve(widest + 1);
    sideways.push_back(*this);
    for (int w = 1; w <= widest; ++w) {
      sideways.push_back(sideways.back());
      sideways.back().OrShiftedBothWays(*this, w);
    }
    // then down and up: each kernel row ORs in its rows' sideways dilation, a run of words
    BitMask out(rows_, cols_);
    for (int k = 0; k < kernel.rows; ++k) {
      if (half[k] < 0) continue;
      const ptrdiff_t d = k - reach, shift = d * words_;
      const uint64_t* from = sideways[half[k]].bits_.data();
      const ptrdiff_t first = std::max<ptrdiff_t>(0, -d) * words_;
      const ptrdiff_t last = std::min<ptrdiff_t>(rows_, rows_ - d) * words_;
      for (ptrdiff_t i = first; i < last; ++i) out.bits_[i] |= from[i + shift];
    }
    return out;
  }

  BitMask& operator&=(const BitMask& b) {
    for (size_t i = 0; i < bits_.size(); ++i) bits_[i] &= b.bits_[i];
    return *this;
  }
  BitMask& operator|=(const BitMask& b) {
    for (size_t i = 0; i < bits_.size(); ++i) bits_[i] |= b.bits_[i];
    return *this;
  }
  BitMask operator&(const BitMask& b) const { return BitMask(*this) &= b; }
  // the box's pixels that are not set
  BitMask operator~() const {
    BitMask out(*this);
    for (uint64_t& w : out.bits_) w = ~w;
    out.ClearPastTheEnd();
    return out;
  }

  int Count() const {
    int n = 0;
    for (uint64_t w : bits_) {
      if (w) n += std::popcount(w);
    }
    return n;
  }
  bool Any() const {
    return std::any_of(bits_.begin(), bits_.end(), [](uint64_t w) { return w != 0; });
  }

  Mask ToMask() const {
    Mask out(rows_, cols_, CV_8UC1);
    for (int r = 0; r < rows_; ++r) {
      uint8_t* m = out.ptr<uint8_t>(r);
      const uint64_t* b = &bits_[r * words_];
      for (int c = 0; c < cols_; ++c) m[c] = (b[c / 64] >> (c % 64)) & 1 ? 255 : 0;
    }
    return out;
  }

 private:
  // ORs in `b` moved `by` columns (0 < by < 64) right and left; what moves off the row is lost
  void OrShiftedBothWays(const BitMask& b, int by) {
    for (int r = 0; r < rows_; ++r) {
      const uint64_t* s = &b.bits_[r * words_];
      uint64_t* o = &bits_[r * words_];
      for (int w = 0; w < words_; ++w) {
        uint64_t right = s[w] << by, left = s[w] >> by;
        if (w > 0) right |= s[w - 1] >> (64 - by);
        if (w + 1 < words_) left |= s[w + 1] << (64 - by);
        o[w] |= right | left;
      }
    }
    ClearPastTheEnd();
  }

  void ClearPastTheEnd() {
    if (cols_ % 64 == 0) return;
    const uint64_t used = (uint64_t{1} << (cols_ % 64)) - 1;
    for (int r = 0; r < rows_; ++r) bits_[r * words_ + words_ - 1] &= used;
  }

  int rows_, cols_, words_;
  std::vector<uint64_t> bits_;
};

}  // namespace i2a::perception
