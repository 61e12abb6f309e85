// What perception works on and produces: a frame (an RGB image, plus the ground truth that only
// oracle backends and metrics may read), masks, and crops.
//
// A frame is either a workspace observation (objects on the dark grey table) or a prompt asset
// (one object alone on black, or a scene with the table). A workspace observation may carry the
// depth camera's image too (metres from the camera, nearer is higher), which the classic
// segmenter reads to tell an object from the base it rests in; crops carry it in their box. The
// ground truth is the renderer's object-id image and a label per id ("red and blue stripe heart");
// the classic backends never look at it, so the same code runs on images from anywhere.
//
//   perception::Frame f{.rgb = obs.top.rgb, .truth = obs.top.segmentation, .labels = labels};
//   std::vector<perception::Crop> crops = perception::MakeCrops(f, masks);
#pragma once

#include <string>
#include <vector>

#include "i2a/core/image.h"

namespace i2a::perception {

struct Frame {
  Image rgb = {};                        // CV_8UC3 RGB
  cv::Mat truth = {};                    // CV_8UC1 object ids, 0 = none; may be empty
  std::vector<std::string> labels = {};  // labels[id] describes object id (labels[0] unused)
  cv::Mat depth = {};                    // CV_32FC1, metres from the camera; may be empty
};

// a pixel the user clicked (pointing mode)
struct Point {
  int row = 0, col = 0;
};

// one object cut out of a frame: the masked pixels on black, cut to the mask's box
struct Crop {
  Image image;              // CV_8UC3, black outside the mask
  Mask mask;                // CV_8UC1, the mask inside the box
  cv::Mat depth;            // CV_32FC1, the frame's depth in the whole box; empty when it has none
  cv::Rect box;             // where the box sits in the frame
  cv::Size frame_size;      // the size of the frame it was cut from (its scale: 128 rows is 1)
  int truth_id = 0;         // the ground-truth object most of the mask covers (0: none or unknown)
  std::string truth_label;  // that object's label, "" when unknown
};

// the ground-truth object id most pixels of `mask` show, 0 when the frame has no truth
int MajorityTruth(const Frame& frame, const Mask& mask);

// one crop per mask (the paper's ImageCrop); an empty mask gives an empty crop
std::vector<Crop> MakeCrops(const Frame& frame, const std::vector<Mask>& masks);

// the frame's ground-truth masks, one per object id present, in id order
std::vector<Mask> TruthMasks(const Frame& frame);

// an image's identity for the model backends' caches: its shape and pixels
std::string ContentKey(const cv::Mat& image);

}  // namespace i2a::perception
