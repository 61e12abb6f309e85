// Action resolution: what a program's pick, place or push becomes when the robot runs it. A
// program picks a mask it segmented earlier; by the time the action runs, the scene may have
// changed (an object was put into a base, the picked object was nudged), so the pick is
// corrected against what the top camera sees now, and a push is planned so that the object's
// centre ends on the place. Plain functions of masks, views and the camera: no robot, no
// interpreter, so every decision can be tested on masks drawn by hand.
//
//   const world::CameraModel cam = world::TopCamera(1);
//   // `bowl` was segmented in `then`; `now` holds the masks of the current view `view`
//   Mask object = api::PickMaskNow(bowl, &then, now, view);   // the heart put in the bowl
//   Mask material = api::MaterialSeen(object, view);   // without the table seen through it
//   world::Action a = api::ResolvePickPlace(object, material, {0.5, 0.1}, 0.0, bounds, cam);
//   // that pick held nothing: the next one comes down elsewhere on the object
//   world::Action b = api::ResolvePickPlace(object, material, {0.5, 0.1}, 0.0, bounds, cam,
//                                           {a.pose0_position});
//   std::array<double, 2> spot = api::FreeSpot(object, now, {{0.5, 0.1}}, cam);
//   world::Action p = api::ResolvePush(object, {0.5, 0.1}, bounds, cam);
//   // the centres a block passes on its way round a line's mask, past the objects to avoid
//   std::vector<std::array<double, 2>> way = api::PlanPushWay(object, {0.39, 0.0}, line, others,
//                                                            bounds, cam);
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "i2a/api/objects.h"
#include "i2a/core/image.h"
#include "i2a/world/camera.h"
#include "i2a/world/world.h"

namespace i2a::api {

// an object inside the pick mask: at least this fraction of it lies in the filled mask, and it
// is smaller than this fraction of the filled mask
inline constexpr double kInsideFraction = 0.7;
inline constexpr double kSmallerFraction = 0.6;
// a current mask overlapping the picked one at least this much (IoU) is the picked object
// itself; below kCloseIoU it is not taken for it at all
inline constexpr double kSameObjectIoU = 0.5;
inline constexpr double kCloseIoU = 0.3;
// what changed inside a base since its mask was seen, by more than this many grey levels, is
// something put there; at least this many pixels (at 128 x 256, scaled by area) make an object
inline constexpr int kChangeLevel = 30;
inline constexpr int kMinObjectPixels = 60;
// grey patches inside an object's mask larger than this many pixels (at 128 x 256, scaled by
// area) are the table showing through it; smaller ones are its texture (the segmenter's speckles
// are 4)
inline constexpr int kTexturePatchPixels = 6;
// an object moved out of the way stays at least this far (metres) from every place to keep
// clear
inline constexpr double kTargetClearance = 0.12;
// a push's blade comes down this far (metres) behind the object it pushes; a push is at least
// kMinPush long
inline constexpr double kBladeGap = 0.003;
inline constexpr double kMinPush = 0.005;
// a planned push's blade comes down this far behind the object: after its first push the object
// is where the push before left it, a few millimetres off the plan, and may be seen as one mask
// with what it stands on, and a diagonal push of a mask a pixel off leaves 3 mm no room; so that
// it never lands on the object's edge
inline constexpr double kPlannedBladeGap = 0.012;
// a planned push keeps the pushed object this far (metres) from a line's mask, and the object and
// the blade this far from every object to avoid; its way takes at most kMaxStrokes pushes
inline constexpr double kLineClearance = 0.012;
inline constexpr double kAvoidClearance = 0.004;
inline constexpr int kMaxStrokes = 6;

// The mask of what a pick of `picked` takes now, given the current view `view` and its masks
// `now`: the largest current object lying inside the picked region (a container's content),
// else, when the picked object is still where it was (a current mask of IoU >= kSameObjectIoU)
// and `picked_view` (the workspace view `picked` was segmented from; null for a mask of a goal
// scene) is given, what was put into it since (ContentPutSince), else the current mask that
// best overlaps the picked one (IoU above kCloseIoU), else `picked` itself.
Mask PickMaskNow(const Mask& picked, const Image* picked_view, const std::vector<Mask>& now,
                 const Image& view);

// An object put into a base after the base's mask was seen, found by what changed inside the
// base's filled mask `region` between `before` and `view`: the segmenter can miss an object
// inside a base that looks like the base (a yellow heart on yellow stripes). Nothing when the
// views differ in size, or the change is smaller than an object (kMinObjectPixels) or is most
// of the base (kSmallerFraction). Only for a base still where it was, so that a moved object's
// old place is never taken for new content.
std::optional<Mask> ContentPutSince(const Mask& region, const Image& before, const Image& view);

// A free table spot (robot coordinates) for the object of `mask`: away from every other object
// of `now` (a mask of IoU >= 0.5 with `mask` is the object itself), kTargetClearance from every
// point of `keep_clear`, with room for the object. Throws HostError RuntimeError when the table
// has no such spot.
std::array<double, 2> FreeSpot(const Mask& mask, const std::vector<Mask>& now,
                               const std::vector<std::array<double, 2>>& keep_clear,
                               const world::CameraModel& cam);

// The pixels of `object` but its patches of the table grey or its shadow grey larger than
// kTexturePatchPixels: a mask holds the grey islands inside its outline, but where two letters
// are stacked their holes line up and the table shows through both, and a tall letter's bowl
// shows the table in the shade of its walls; a cup let down there holds nothing. The whole mask
// when that would leave less than kMaterialFraction of it (an object of the table's own grey).
inline constexpr double kMaterialFraction = 0.5;
Mask MaterialSeen(const Mask& object, const Image& view);

// a pick comes down at least this far (metres) from every point where a pick of the episode held
// nothing: the cup's sensor said the material was not there (the ray passed between a tilted
// letter's strokes), so the next pick of that object tries elsewhere on it
inline constexpr double kMissClearance = 0.012;

// The pick-and-place that holds the object of `object` on its material (GraspPixel, on the
// pixels of `material`, a part of `object`, kMissClearance from each table point of `missed`
// where a pick held nothing) and puts its centre on `target`, turned by `turn` (radians
// counter-clockwise seen from above; the cup turns about the grasp point). Both poses are
// clamped to `bounds`.
world::Action ResolvePickPlace(const Mask& object, const Mask& material,
                               std::array<double, 2> target, double turn,
                               const ActionObject::Bounds& bounds, const world::CameraModel& cam,
                               const std::vector<std::array<double, 2>>& missed = {});

// The push that carries the object of `object` so that its centre ends on `place`: the blade
// comes down `gap` behind the object's far side from the place and stops with the object's
// back against it (the world's blade goes down kPushLead behind pose0 and stops kPushShort
// before pose1). Both poses are clamped to `bounds`. Throws HostError ValueError for a push
// shorter than kMinPush.
world::Action ResolvePush(const Mask& object, std::array<double, 2> place,
                          const ActionObject::Bounds& bounds, const world::CameraModel& cam,
                          double gap = kBladeGap);

// The way of a planned push, as a robot's motion planner finds it from what its camera sees: the
// centres (robot coordinates) where each push of the spatula leaves the object of `object`, the
// last one `place`. The object's way keeps kLineClearance from the pixels of `line` (a mask of
// what the object must not touch, such as a painted line; empty or all zero for none), and the
// object's and the blade's ways keep kAvoidClearance from the pixels of `avoid` (the objects that
// must not move, as one mask); every centre keeps the object inside `bounds`, and every push
// starts with the blade inside them. The way is the shortest on the pixel grid, cut into as few
// straight pushes as stay clear. Throws HostError ValueError when the object or the place is too
// near the line or an object to avoid, RuntimeError when no way of at most kMaxStrokes pushes
// exists; each message says how near and how far it had to be.
std::vector<std::array<double, 2>> PlanPushWay(const Mask& object, std::array<double, 2> place,
                                               const Mask& line, const Mask& avoid,
                                               const ActionObject::Bounds& bounds,
                                               const world::CameraModel& cam);

// the mask moved (whole pixels) so that its centre lies on table point `to`: where a planned
// push expects the object after a push, for the next push to find it by
Mask MaskMovedTo(const Mask& mask, std::array<double, 2> to, const world::CameraModel& cam);

}  // namespace i2a::api
