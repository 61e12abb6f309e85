// The simulated tabletop: a MuJoCo model built from a SceneSpec, a floating suction cup that
// does VIMA's pick-and-place primitive, settling, top and front cameras rendered offscreen,
// ground-truth segmentation, and snapshots of the full state.
//
//   world::World w(scene);                       // builds the model, settles the objects
//   const world::Observation& obs = w.Observe();  // top/front RGB + object ids, cached
//   const world::View& top = w.Observe(world::ViewName::kTop);  // only the view needed
//   const Image& rgb = w.ObserveRgb(world::ViewName::kTop);  // without the segmentation pass
//   world::ActionResult r = w.Execute(world::Action::Simple({0.5, 0.1}, 0, {0.6, -0.2}, 0));
//   world::Snapshot s = w.Save();  ...  w.Restore(s);
//
// A World is used from one thread at a time; many worlds may run on many threads.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "i2a/core/image.h"
#include "i2a/core/pose.h"
#include "i2a/world/camera.h"
#include "i2a/world/model_builder.h"
#include "i2a/world/scene.h"
#include "i2a/world/workspace.h"

struct mjModel_;
struct mjData_;

namespace i2a::world {

// one VIMA action (positions world xy, quaternions xyzw): with the suction cup, pick at pose0
// and release at pose1; with the spatula, push from pose0 towards pose1 (the quaternions are
// ignored, as VIMA ignores them)
struct Action {
  std::array<double, 2> pose0_position{};
  std::array<double, 4> pose0_rotation{0, 0, 0, 1};
  std::array<double, 2> pose1_position{};
  std::array<double, 4> pose1_rotation{0, 0, 0, 1};

  // pick at (x, y) with the cup at yaw0, place at (x, y) with the cup at yaw1 (radians)
  static Action Simple(std::array<double, 2> pick, double yaw0, std::array<double, 2> place,
                       double yaw1);
  // positions clamped to the workspace, quaternion components to [-1, 1]
  Action Clamped() const;
};

struct ActionResult {
  EndEffector tool = EndEffector::kSuction;
  int picked = 0;        // object id that was attached, 0 if the cup touched nothing movable
  bool pushed = false;   // the blade met a movable object on its way (spatula)
  Vec3 pick_point;       // where the cup touched down (the blade went down)
  Vec3 place_point;      // where the cup released (the blade stopped)
  int settle_steps = 0;  // physics steps until everything rested
  bool settled = false;  // false when the step limit ran out first
};

struct ObjectState {
  Pose pose;         // position of the body frame (footprint centre, bottom) and orientation
  double yaw = 0;    // about world z
  double speed = 0;  // linear speed, m/s
};

struct View {
  Image rgb;             // CV_8UC3 RGB
  cv::Mat segmentation;  // CV_8UC1 object ids, 0 = no object
};

struct Observation {
  View top, front;
};

// What an action looks like while it runs, for people (an episode's animation): `frame` gets
// the RGB image of `view` at the moments worth seeing (the cup down on the pick point, the object
// carried at travel height, set down, released) and every `settle_every` physics steps while
// everything comes to rest. The frames are drawn from a copy of the state, so an action runs
// bit for bit the same with or without them.
struct MotionHook {
  std::function<void(const Image&)> frame;
  ViewName view = ViewName::kTop;
  int carry_frames = 6;  // frames along the carry from above the pick to above the place
  int settle_every = 10;
};

// the full simulation state, restorable bit for bit
struct Snapshot {
  double time = 0;
  std::vector<double> qpos, qvel, act, qacc_warmstart, mocap_pos, mocap_quat;
};

class World {
 public:
  explicit World(SceneSpec scene, WorldOptions options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const SceneSpec& scene() const { return scene_; }
  const WorldOptions& options() const { return options_; }
  int num_objects() const { return static_cast<int>(scene_.objects.size()); }
  // the object of id `id` (1-based); throws InputError for an unknown id
  ObjectState Object(int id) const;

  // one view (RGB + segmentation), rendered unless the state is unchanged since it last was
  const View& Observe(ViewName view);
  // one view's RGB image, rendered unless the state is unchanged since it last was (the top
  // view's depth image comes with it); its segmentation is drawn only when Observe asks for it,
  // so a look that reads no ground truth costs one pass
  const Image& ObserveRgb(ViewName view);
  // both views, each rendered unless the state is unchanged since it last was
  const Observation& Observe();
  // one view, rendered now, with its segmentation unless `segmentation` is false (a picture whose
  // ground truth nobody reads: the segmentation is a second drawing); for prompt assets and tests
  View Render(ViewName view, bool segmentation = true);
  // the depth image of one view, rendered now: metres (CV_32FC1) from the camera along its
  // axis, between the cameras' near and far planes (kDepthNear, kDepthFar)
  cv::Mat RenderDepth(ViewName view);
  // the top view's depth image (as RenderDepth), rendered unless the state is unchanged since it
  // last was: what a depth camera beside the top camera measures
  const cv::Mat& ObserveTopDepth();
  const CameraModel& camera(ViewName view) const {
    return view == ViewName::kTop ? top_camera_ : front_camera_;
  }

  // runs the primitive of the scene's end effector (the suction pick-and-place, or the
  // spatula's push: the blade goes down behind pose0 until it meets something or nearly the
  // table, drives straight towards pose1 stepped by physics so that what it meets slides and
  // collides, and rises), then settles
  ActionResult Execute(const Action& action);
  // shows the actions that follow to `hook`; an empty `frame` (the default) for none
  void set_motion_hook(MotionHook hook) { motion_ = std::move(hook); }
  // calls `watch` after every physics step of the actions that follow (their motion and their
  // settling), so that a rule about what happens on the way is checked on the way; an empty
  // function (the default) for none
  void set_step_watch(std::function<void(const World&)> watch) { watch_ = std::move(watch); }
  // steps physics until every movable body has been slower than kRestSpeed for 5 steps in a
  // row (with the spatula: at least 20 steps, then until one step is), at most kMaxSettleSteps;
  // returns the steps taken (negative when the limit ran out, 0 when nothing is movable)
  int Settle();

  // the object whose material is hit by a ray straight down at (x, y), 0 for none/table
  int ObjectBelow(double x, double y) const;

  Snapshot Save() const;
  void Restore(const Snapshot& snapshot);

  // the number of physics steps since the world was built (for timing reports)
  long physics_steps() const { return physics_steps_; }
  // contacts in the current state, and the most the model has room for now (the room grows
  // when a step needs more, up to the scene's most)
  int num_contacts() const;
  int contact_capacity() const;

 private:
  void Compile();
  void Forward();
  void Step();
  void CheckWarnings() const;
  // whether the last physics call on data_ found more contacts than there was room for
  bool RanOutOfRoom() const;
  // moves the state to an mjData with twice the contact room (at most the scene's most; past it
  // the scene has more contacts than it may, an error)
  void GrowContactRoom();
  // the state of data_ into `s`, reusing its vectors; and back, without recomputing anything
  void SaveInto(Snapshot* s) const;
  void Paste(const Snapshot& s);
  double MaxMovableSpeed() const;
  // the world point where a ray straight down from the travel height first hits, and its geom
  int RayDown(double x, double y, double* hit_z) const;
  void SetBodyPose(int object, const Vec3& position, const Quat& orientation) {
    SetBodyPose(data_, object, position, orientation);
  }
  void SetBodyPose(mjData_* data, int object, const Vec3& position, const Quat& orientation) const;
  bool HeldTouches(int object);
  // how many kLowerStep steps a held object can be lowered from its pose in data_ before it
  // could touch anything: boxes around its geoms stay clear of the boxes around every other geom
  // under them and of the table plane
  int StepsClearOfEverything(int object) const;
  // an axis-aligned box: centre and half sizes
  struct Box {
    std::array<double, 3> centre{}, half{};
  };
  static Box LocalBox(const mjModel_* m, int geom);
  // the box around geom `geom` as it is in data_, aligned with the world's axes
  Box WorldBox(int geom) const;
  // lowers a held object from the cup height `cup_top` until it touches anything; `offset` is
  // its body position with the cup at height 0; returns the last cup height free of contact
  double LowerUntilTouch(int object, const Vec3& offset, const Quat& orientation, double cup_top);
  ActionResult PickAndPlace(const Action& action);
  ActionResult Push(const Action& action);
  // whether the blade, where it is in data_, touches anything (movable objects only when
  // `movable_only`) in the contacts of data_
  bool BladeTouches(bool movable_only) const;
  // lowers the blade at `at` (xy), turned to `yaw`, from the travel height until it touches
  // anything, at most down to kBladeLow; returns the last height free of contact
  double LowerBladeUntilTouch(const Vec3& at, double yaw);
  void MoveBlade(const Vec3& position, double yaw);
  void MoveCup(const Vec3& position, double yaw) { MoveCup(data_, position, yaw); }
  void MoveCup(mjData_* data, const Vec3& position, double yaw) const;
  // the motion hook's frame of the state as it is now, with the cup moved to `cup` at `yaw` when
  // given (and the object `held`, if any, carried with it at `local` from the cup)
  struct Carried {
    Vec3 cup;
    double yaw = 0;
    int held = 0;
    Vec3 local = {};
    Quat local_orientation = {};
  };
  void ShowMotion(const Carried* carried = nullptr);
  // frames of the carry of a held object from above the pick to above the place
  void ShowCarry(Carried from, const Vec3& to, double yaw1);
  // renders the state in `data` through camera `camera` (the renderer is made on first use)
  void Draw(const mjData_* data, int camera, Image* rgb, cv::Mat* segmentation,
            cv::Mat* depth = nullptr);
  // the renderer, made on first use
  class Renderer& renderer();
  void Invalidate() { top_fresh_ = front_fresh_ = {}; }

  SceneSpec scene_;
  WorldOptions options_;
  CameraModel top_camera_, front_camera_;
  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  std::vector<int> object_body_;      // object index -> MuJoCo body id
  std::vector<int> object_qpos_;      // object index -> qpos address, -1 when fixed
  std::vector<int> object_dof_;       // object index -> dof address, -1 when fixed
  std::vector<uint8_t> geom_object_;  // geom id -> object id (0 for table and cup)
  std::vector<Box> geom_box_;         // geom id -> a box around it in its own frame
  int suction_mocap_ = -1;
  int spatula_mocap_ = -1, blade_geom_ = -1;  // -1 unless the robot holds the spatula
  int top_camera_id_ = -1, front_camera_id_ = -1;
  std::unique_ptr<class Renderer> renderer_;
  Observation observation_;
  // which images of an observation_ view show the current state
  struct Fresh {
    bool rgb = false, segmentation = false;
  };
  Fresh top_fresh_, front_fresh_;
  cv::Mat top_depth_;  // drawn with the top view's colour pass, fresh when it is
  long physics_steps_ = 0;
  int most_contacts_ = 0;  // the contact room may grow to this
  Snapshot step_start_;    // the state before the step or pass running now, to run it again
  MotionHook motion_;
  std::function<void(const World&)> watch_;
  mjData_* motion_data_ = nullptr;  // the copy of the state the motion frames are drawn from
};

}  // namespace i2a::world
