// What the front camera adds to the top view: how tall an object is. The top view looks straight
// down, so a tall object and a short one of one footprint and texture give the same mask there;
// the front camera looks 45 degrees down from the robot's side, where a taller object rises
// higher above the table line of its footprint. A plain function of the two views, the object's
// top-view mask and the camera models (perception only: no ids, no scene).
//
//   std::optional<double> h = api::HeightAboveTable(
//       {top.rgb, top_mask}, {front.rgb, front_foreground}, top_camera, front_camera);
#pragma once

#include <optional>

#include "i2a/core/image.h"
#include "i2a/world/camera.h"

namespace i2a::api {

// an image and the pixels of interest in it
struct MaskedImage {
  const Image& rgb;
  const Mask& mask;
};

// The height in metres above the table of the object of top-view mask `top.mask`, from the
// front view `front.rgb`, whose `front.mask` is what a segmenter found there (the union of its
// masks: the objects, not the table). Each column the object covers is one column in both views
// (both cameras' columns run across the table). In each, the object's front-view pixels start at
// its footprint's near edge and rise, in its own colours (the top view's, seen darker or lighter
// on the sides), up to its top face's far edge; above that is the table or another object, which
// other colours tell apart even where the segmenter merged the two. The height is how far that
// top rises above the table line of the footprint's far edge, the median over the columns.
// Exact for an upright prism (every VIMA dragged object). Nothing when no column shows the
// object (something nearer hides it).
std::optional<double> HeightAboveTable(MaskedImage top, MaskedImage front,
                                       const world::CameraModel& top_camera,
                                       const world::CameraModel& front_camera);

}  // namespace i2a::api
