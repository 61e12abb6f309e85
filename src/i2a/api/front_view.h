// What the front camera adds to the top view: how tall an object is. The top view looks straight
// down, so a tall object and a short one of one footprint and texture give the same mask there;
// the front camera looks 45 degrees down from the robot's side, where a taller object rises
// higher above the table line of its footprint. These are plain functions of masks and the two
// camera models (perception only: no ids, no scene).
//
//   std::vector<int> front_of = api::MatchFrontToTop(top_masks, front_masks, top_cam, front_cam);
//   if (front_of[k] >= 0) {
//     double h = api::HeightAboveTable(top_masks[k], front_masks[front_of[k]], top_cam, front_cam);
//   }
#pragma once

#include <vector>

#include "i2a/core/image.h"
#include "i2a/world/camera.h"

namespace i2a::api {

// for each top-view mask, the index of the front-view mask of the same object, or -1: both
// cameras' columns run across the table, so an object covers the same stretch of y in both;
// masks are paired one to one by the overlap of those stretches (largest total overlap over
// union, Hungarian), and a pair that does not overlap at all is no match
std::vector<int> MatchFrontToTop(const std::vector<Mask>& top, const std::vector<Mask>& front,
                                 const world::CameraModel& top_camera,
                                 const world::CameraModel& front_camera);

// the height in metres above the table of the object of top-view mask `top` and front-view mask
// `front`: the top view says where its footprint's far edge (from the front camera) lies, the
// front view how far above that edge's table line the object's highest pixel, within its own
// columns, rises. Exact for an upright prism (every VIMA dragged object); throws HostError
// ValueError for an empty mask or masks that share no column.
double HeightAboveTable(const Mask& top, const Mask& front, const world::CameraModel& top_camera,
                        const world::CameraModel& front_camera);

}  // namespace i2a::api
