// Segmenters: every object in a frame as one mask (the paper's SAM), or the objects under
// clicked points. Backends sit behind one interface and are picked by name:
//   "classic"  colour and geometry on the RGB image alone (the default)
//   "oracle"   the renderer's ground truth, for ablations
//   "sam"      SAM in TorchScript (sam_segmenter.h), when built with libtorch
//
//   std::unique_ptr<perception::Segmenter> seg = perception::MakeSegmenter("oracle");
//   std::vector<Mask> masks = seg->Segment(frame, {.preprocess = true, .postprocess = true});
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "i2a/perception/frame.h"
#include "i2a/perception/model_files.h"

namespace i2a::perception {

// the paper's two processing stages, switchable for its ablation
struct SegmentOptions {
  bool preprocess = true;   // grey threshold + closing: drops shadows before segmenting
  bool postprocess = true;  // size filter, opening, NMS on the masks
};

class Segmenter {
 public:
  virtual ~Segmenter() = default;
  virtual std::string name() const = 0;
  // every object in the frame, one mask each (CV_8UC1, the frame's size), largest first
  virtual std::vector<Mask> Segment(const Frame& frame, const SegmentOptions& options) const = 0;
  // the mask of the object under each point, in point order; an empty mask where there is none
  virtual std::vector<Mask> SegmentAt(const Frame& frame, const std::vector<Point>& points,
                                      const SegmentOptions& options) const;
  // whether it reads a frame's ground truth (Frame::truth): an oracle does, and a caller may
  // leave the truth out (not draw it) for a backend that does not
  virtual bool reads_truth() const { return true; }
};

// "classic", "oracle" or "sam" (which loads `files`); throws InputError listing the names
// otherwise, or saying what is wrong with the files
std::unique_ptr<Segmenter> MakeSegmenter(const std::string& name, const ModelFiles& files = {});
std::vector<std::string> SegmenterNames();

// the ground-truth segmenter (also what MakeSegmenter("oracle") returns)
std::unique_ptr<Segmenter> MakeOracleSegmenter();

}  // namespace i2a::perception
