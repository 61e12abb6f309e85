#include "i2a/world/world.h"

#include <malloc.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>

#include "i2a/core/error.h"
#include "i2a/world/renderer.h"

namespace i2a::world {
namespace {

// puts mocap body `mocap` (a tool: the cup or the blade) at `position`, turned `yaw` about z
void SetMocapPose(mjData* data, int mocap, const Vec3& position, double yaw) {
  double* p = data->mocap_pos + 3 * mocap;
  double* q = data->mocap_quat + 4 * mocap;
  p[0] = position.x;
  p[1] = position.y;
  p[2] = position.z;
  Quat r = Quat::FromYaw(yaw);
  q[0] = r.w;
  q[1] = r.x;
  q[2] = r.y;
  q[3] = r.z;
}

// the held object is lowered in steps of this size, then the contact height is bisected
constexpr double kLowerStep = 0.002;
constexpr int kBisections = 7;
// Settling stops once every movable body has been slower than kRestSpeed for this many steps in
// a row. A body let go in free air is faster than that after one 2 ms step (g dt = 20 mm/s), so
// a quiet run means everything is held up and has stopped bouncing on what holds it: over the
// protocol's 24487 settles, speeds 10 steps after a place were still 2.3 mm/s at the median and
// 5.2 at the 90th percentile, and a run of 5 quiet steps came at 8 steps at the median. A fixed
// 20 steps before the first check was 84% more steps.
constexpr int kQuietSteps = 5;
// A scene with the spatula keeps the rule before that: settling at least this many steps, then
// until one step is quiet. Its pushes leave a chaotic state, where the shorter settles changed
// 126 of the grid's 300 sweeping records (seeds 0-99) and lost an episode (sweep_without_touching
// L4 seed 78) while gaining none, and a sweeping episode's cost is the blade's drive, not its
// settling.
constexpr int kMinSettleStepsAfterPush = 20;
// the boxes around geoms are this much larger on every side (a mesh's vertices are floats)
constexpr double kBoxSlack = 1e-3;

// MuJoCo's VFS is a 2 MB struct: keep it on the heap, freed on every path
// MuJoCo 2.2's virtual file system is a fixed table of 2000 names of 1000 bytes each: making one
// clears 2 MB, which was a tenth of building a world. So each thread keeps one, and a model's
// files are taken out of it again (last first, so nothing shifts) once the model is loaded.
class VfsFiles {
 public:
  VfsFiles() : vfs_(ThreadVfs()) {}
  ~VfsFiles() {
    for (auto it = names_.rbegin(); it != names_.rend(); ++it) mj_deleteFileVFS(&vfs_, it->c_str());
  }
  VfsFiles(const VfsFiles&) = delete;
  VfsFiles& operator=(const VfsFiles&) = delete;

  void Add(const std::string& name, const void* bytes, size_t size) {
    if (mj_makeEmptyFileVFS(&vfs_, name.c_str(), static_cast<int>(size)) != 0) {
      throw Error("cannot add '" + name + "' to the model's virtual file system");
    }
    names_.push_back(name);
    std::memcpy(vfs_.filedata[mj_findFileVFS(&vfs_, name.c_str())], bytes, size);
  }
  const mjVFS* vfs() const { return &vfs_; }

 private:
  struct Table {
    Table() { mj_defaultVFS(&vfs); }
    ~Table() { mj_deleteVFS(&vfs); }
    mjVFS vfs;
  };
  static mjVFS& ThreadVfs() {
    thread_local std::unique_ptr<Table> table = std::make_unique<Table>();
    return table->vfs;
  }
  mjVFS& vfs_;
  std::vector<std::string> names_;
};

// MuJoCo reports trouble through a global callback that by default writes MUJOCO_LOG.TXT into
// the working folder; the world checks the warning counters itself after each step instead
void IgnoreMujocoWarning(const char*) {}

// MuJoCo's default error handler prints "Press Enter to exit" and ends the process; an error is
// an exception here, so one bad model or renderer state never takes a benchmark down
[[noreturn]] void ThrowMujocoError(const char* message) {
  throw Error(std::string("mujoco: ") + message);
}

// Every world allocates and frees megabytes (MuJoCo's model and data arrays, the renderer's
// uploads, images), and by default glibc hands freed memory at the top of a heap back to the
// kernel and maps each block over a threshold afresh, so the next world pays a page fault for
// every 4 KB it touches: 6000 faults a visual_manipulation episode, a third of its time on a
// virtual machine where faults are dear (200 with this). Freed memory is kept for reuse instead
// (blocks up to 32 MB come from the heap, which is trimmed only past 256 MB free): the process
// holds its peak working set, which is what it peaks at anyway.
void KeepFreedMemory() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

void InstallProcessSettings() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = IgnoreMujocoWarning;
    mju_user_error = ThrowMujocoError;
    KeepFreedMemory();
  });
}

// Sets the room for contacts and constraint rows that the model was compiled without (see
// ModelFiles), and the stack MuJoCo 2.2's compiler would have sized for that room (its heuristic
// when <size nstack> is not given), so the mjData made from the model is the one a model compiled
// with the room would have made.
void GiveContactRoom(mjModel* m, int contacts) {
  m->nconmax = contacts;
  m->njmax = ConstraintRows(contacts);
  long square = static_cast<long>(m->njmax + m->neq + m->nv) * (m->njmax + m->neq + m->nv);
  long counts = m->nq + m->nv + m->nu + m->na + m->nbody + m->njnt + m->ngeom + m->nsite + m->neq +
                m->ntendon + m->nwrap;
  m->nstack = static_cast<int>(std::max(1000L, 5 * square + 20 * counts));
}

// While a held object (or the blade) is lowered, each height is checked by running collision
// detection, and only its own contacts are read: the pairs of everything else resting on the
// table (most of the pairs, and with multiccd the dearest) were detected again at every height
// for nothing. This keeps, while it lives, only the pairs of `body`'s geoms with the others' by
// their collision masks. The builder gives every geom that collides contype = conaffinity = 1 and
// every other 0, so a pair of `body` with another geom is kept exactly when it was before, and
// its contacts are computed as before (each pair's contacts do not depend on the other pairs).
class OnlyPairsWith {
 public:
  OnlyPairsWith(mjModel* m, int body)
      : m_(m),
        contype_(m->geom_contype, m->geom_contype + m->ngeom),
        conaffinity_(m->geom_conaffinity, m->geom_conaffinity + m->ngeom) {
    for (int g = 0; g < m->ngeom; ++g) {
      int collides = (contype_[g] | conaffinity_[g]) != 0 ? 1 : 0;
      bool mine = m->geom_bodyid[g] == body;
      m->geom_contype[g] = mine ? collides : 0;
      m->geom_conaffinity[g] = mine ? 0 : collides;
    }
  }
  ~OnlyPairsWith() {
    std::copy(contype_.begin(), contype_.end(), m_->geom_contype);
    std::copy(conaffinity_.begin(), conaffinity_.end(), m_->geom_conaffinity);
  }
  OnlyPairsWith(const OnlyPairsWith&) = delete;
  OnlyPairsWith& operator=(const OnlyPairsWith&) = delete;

 private:
  mjModel* m_;
  std::vector<int> contype_, conaffinity_;
};

// the error of a scene with more contacts than its most room
std::string RoomFull(int contacts, int objects) {
  return "physics: more than " + std::to_string(contacts) + " contacts in a scene of " +
         std::to_string(objects) + " objects";
}

Quat Yawed(double yaw, const Quat& q) { return (Quat::FromYaw(yaw) * q).Normalized(); }

std::array<double, 2> ClampXY(std::array<double, 2> p) {
  return {std::clamp(p[0], kBounds.x_min, kBounds.x_max),
          std::clamp(p[1], kBounds.y_min, kBounds.y_max)};
}

std::array<double, 4> ClampQuat(std::array<double, 4> q) {
  for (double& v : q) v = std::clamp(v, -1.0, 1.0);
  return q;
}

// yaw of an xyzw quaternion; a zero quaternion means no turn
double YawOf(const std::array<double, 4>& xyzw) {
  Quat q = Quat::FromXyzw(xyzw);
  if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) return 0;
  return q.Normalized().Yaw();
}

}  // namespace

Action Action::Simple(std::array<double, 2> pick, double yaw0, std::array<double, 2> place,
                      double yaw1) {
  Action a;
  a.pose0_position = pick;
  a.pose0_rotation = Quat::FromYaw(yaw0).ToXyzw();
  a.pose1_position = place;
  a.pose1_rotation = Quat::FromYaw(yaw1).ToXyzw();
  return a;
}

Action Action::Clamped() const {
  Action a = *this;
  a.pose0_position = ClampXY(a.pose0_position);
  a.pose1_position = ClampXY(a.pose1_position);
  a.pose0_rotation = ClampQuat(a.pose0_rotation);
  a.pose1_rotation = ClampQuat(a.pose1_rotation);
  return a;
}

World::World(SceneSpec scene, WorldOptions options)
    : scene_(std::move(scene)),
      options_(options),
      top_camera_(TopCamera(options.scale)),
      front_camera_(FrontCamera(options.scale)) {
  if (scene_.objects.size() > 250) {
    throw InputError("a scene holds at most 250 objects, got " +
                     std::to_string(scene_.objects.size()));
  }
  InstallProcessSettings();
  Compile();
  Settle();
}

World::~World() {
  renderer_.reset();
  if (data_) mj_deleteData(data_);
  if (motion_data_) mj_deleteData(motion_data_);
  if (model_) mj_deleteModel(model_);
}

void World::Compile() {
  ModelFiles files = BuildModelFiles(scene_, options_);
  VfsFiles vfs;
  vfs.Add("scene.xml", files.xml.data(), files.xml.size());
  for (const auto& [name, bytes] : files.files) vfs.Add(name, bytes.data(), bytes.size());
  char error[1024] = "";
  model_ = mj_loadXML("scene.xml", vfs.vfs(), error, sizeof error);
  if (!model_) throw Error(std::string("cannot build the MuJoCo model: ") + error);
  most_contacts_ = files.contacts;
  GiveContactRoom(model_, files.first_contacts);
  data_ = mj_makeData(model_);

  geom_object_.assign(model_->ngeom, 0);
  geom_box_.clear();
  for (int g = 0; g < model_->ngeom; ++g) geom_box_.push_back(LocalBox(model_, g));
  for (size_t i = 0; i < scene_.objects.size(); ++i) {
    int body = mj_name2id(model_, mjOBJ_BODY, ObjectBodyName(i).c_str());
    object_body_.push_back(body);
    int jnt = model_->body_jntnum[body] > 0 ? model_->body_jntadr[body] : -1;
    object_qpos_.push_back(jnt >= 0 ? model_->jnt_qposadr[jnt] : -1);
    object_dof_.push_back(jnt >= 0 ? model_->jnt_dofadr[jnt] : -1);
    for (int g = 0; g < model_->ngeom; ++g) {
      if (model_->geom_bodyid[g] == body) geom_object_[g] = static_cast<uint8_t>(ObjectId(i));
    }
  }
  suction_mocap_ = model_->body_mocapid[mj_name2id(model_, mjOBJ_BODY, kSuctionBody)];
  if (int spatula = mj_name2id(model_, mjOBJ_BODY, kSpatulaBody); spatula >= 0) {
    spatula_mocap_ = model_->body_mocapid[spatula];
    blade_geom_ = model_->body_geomadr[spatula];
  }
  top_camera_id_ = mj_name2id(model_, mjOBJ_CAMERA, "top");
  front_camera_id_ = mj_name2id(model_, mjOBJ_CAMERA, "front");
  Forward();
}

// A call that ran out of contact room runs again from the same state with more: MuJoCo's results
// do not depend on the room, only whether they fit, so a world computes what it would have with
// the most room from the start. A forward pass changes the state too: MuJoCo 2.2 keeps its
// solution as the next solve's warm start (which is why no forward pass before a step can be
// left out without changing what the step computes).
void World::Forward() {
  SaveInto(&step_start_);
  mj_forward(model_, data_);
  while (RanOutOfRoom()) {
    GrowContactRoom();
    Paste(step_start_);
    mj_forward(model_, data_);
  }
  Invalidate();
}

void World::Step() {
  SaveInto(&step_start_);
  mj_step(model_, data_);
  while (RanOutOfRoom()) {
    GrowContactRoom();
    Paste(step_start_);
    mj_step(model_, data_);
  }
  ++physics_steps_;
  Invalidate();
  CheckWarnings();
  if (watch_) watch_(*this);
}

bool World::RanOutOfRoom() const {
  return data_->warning[mjWARN_CONTACTFULL].number > 0 ||
         data_->warning[mjWARN_CNSTRFULL].number > 0;
}

void World::GrowContactRoom() {
  if (model_->nconmax >= most_contacts_) throw Error(RoomFull(model_->nconmax, num_objects()));
  Snapshot state;
  SaveInto(&state);
  GiveContactRoom(model_, std::min(most_contacts_, 2 * model_->nconmax));
  mjData* roomier = mj_makeData(model_);
  mj_deleteData(data_);
  data_ = roomier;
  Paste(state);
  // the frames' copy is made again with the new sizes when next needed
  if (motion_data_) mj_deleteData(motion_data_);
  motion_data_ = nullptr;
}

void World::CheckWarnings() const {
  // a full buffer silently drops contacts and objects fall through the table: never go on
  if (data_->warning[mjWARN_CONTACTFULL].number > 0 ||
      data_->warning[mjWARN_CNSTRFULL].number > 0) {
    throw Error(RoomFull(model_->nconmax, num_objects()));
  }
  if (data_->warning[mjWARN_BADQACC].number > 0) {
    throw Error("physics: the simulation became unstable");
  }
}

ObjectState World::Object(int id) const {
  if (id < 1 || id > num_objects()) {
    throw InputError("no object with id " + std::to_string(id) + "; ids run from 1 to " +
                     std::to_string(num_objects()));
  }
  int body = object_body_[id - 1];
  ObjectState s;
  const double* p = data_->xpos + 3 * body;
  const double* q = data_->xquat + 4 * body;
  s.pose.position = {p[0], p[1], p[2]};
  s.pose.orientation = {q[0], q[1], q[2], q[3]};
  s.yaw = s.pose.orientation.Yaw();
  int dof = object_dof_[id - 1];
  if (dof >= 0) s.speed = std::sqrt(mju_dot3(data_->qvel + dof, data_->qvel + dof));
  return s;
}

double World::MaxMovableSpeed() const {
  double fastest = 0;
  for (int dof : object_dof_) {
    if (dof < 0) continue;
    fastest = std::max(fastest, std::sqrt(mju_dot3(data_->qvel + dof, data_->qvel + dof)));
  }
  return fastest;
}

int World::Settle() {
  // nothing can move (a prompt asset's picture): there is nothing to settle
  if (model_->nv == 0) return 0;
  bool spatula = scene_.end_effector == EndEffector::kSpatula;
  int first = spatula ? kMinSettleStepsAfterPush : 1, quiet_needed = spatula ? 1 : kQuietSteps;
  int quiet = 0;
  for (int step = 1; step <= kMaxSettleSteps; ++step) {
    Step();
    if (motion_.frame && step % motion_.settle_every == 0) ShowMotion();
    quiet = MaxMovableSpeed() < kRestSpeed ? quiet + 1 : 0;
    if (step >= first && quiet >= quiet_needed) return step;
  }
  return -kMaxSettleSteps;
}

int World::RayDown(double x, double y, double* hit_z) const {
  mjtNum from[3] = {x, y, kTravelHeight};
  mjtNum down[3] = {0, 0, -1};
  mjtByte groups[mjNGROUP];
  for (int g = 0; g < mjNGROUP; ++g) groups[g] = g != kHiddenGroup;
  int geom = -1;
  mjtNum dist = mj_ray(model_, data_, from, down, groups, 1, -1, &geom);
  if (geom < 0 || dist < 0) return -1;
  *hit_z = kTravelHeight - dist;
  return geom;
}

int World::ObjectBelow(double x, double y) const {
  double z = 0;
  int geom = RayDown(x, y, &z);
  return geom < 0 ? 0 : geom_object_[geom];
}

void World::SetBodyPose(mjData* data, int object, const Vec3& position,
                        const Quat& orientation) const {
  int adr = object_qpos_[object - 1];
  double* q = data->qpos + adr;
  q[0] = position.x;
  q[1] = position.y;
  q[2] = position.z;
  q[3] = orientation.w;
  q[4] = orientation.x;
  q[5] = orientation.y;
  q[6] = orientation.z;
  mju_zero(data->qvel + object_dof_[object - 1], 6);
}

bool World::HeldTouches(int object) {
  mj_kinematics(model_, data_);
  mj_collision(model_, data_);
  while (RanOutOfRoom()) {
    GrowContactRoom();
    mj_kinematics(model_, data_);
    mj_collision(model_, data_);
  }
  int body = object_body_[object - 1];
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    bool mine = model_->geom_bodyid[c.geom1] == body || model_->geom_bodyid[c.geom2] == body;
    if (mine && c.dist < 0) return true;
  }
  return false;
}

// a box around geom `g` in its own frame: its vertices' for a mesh, its size for a box or a
// cylinder, and its bounding sphere's for anything else
World::Box World::LocalBox(const mjModel* m, int g) {
  const double* size = m->geom_size + 3 * g;
  World::Box box;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX:
      box.half = {size[0], size[1], size[2]};
      return box;
    case mjGEOM_CYLINDER:
      box.half = {size[0], size[0], size[1]};
      return box;
    case mjGEOM_MESH: {
      int mesh = m->geom_dataid[g];
      const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
      std::array<double, 3> lo, hi;
      lo.fill(HUGE_VAL);
      hi.fill(-HUGE_VAL);
      for (int k = 0; k < m->mesh_vertnum[mesh]; ++k) {
        for (int i = 0; i < 3; ++i) {
          lo[i] = std::min(lo[i], static_cast<double>(v[3 * k + i]));
          hi[i] = std::max(hi[i], static_cast<double>(v[3 * k + i]));
        }
      }
      for (int i = 0; i < 3; ++i) {
        box.centre[i] = (lo[i] + hi[i]) / 2;
        box.half[i] = (hi[i] - lo[i]) / 2;
      }
      return box;
    }
    default:
      box.half.fill(m->geom_rbound[g]);
      return box;
  }
}

int World::StepsClearOfEverything(int object) const {
  int body = object_body_[object - 1];
  const mjModel* m = model_;
  auto collide = [m](int a, int b) {
    return (m->geom_contype[a] & m->geom_conaffinity[b]) ||
           (m->geom_contype[b] & m->geom_conaffinity[a]);
  };
  // how far the object can drop straight down with no box around one of its geoms meeting a box
  // around another geom (or the table plane): boxes apart in xy stay apart
  double clear = 2 * kTravelHeight;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body) continue;
    Box held = WorldBox(g);
    for (int o = 0; o < m->ngeom; ++o) {
      if (m->geom_bodyid[o] == body || !collide(g, o)) continue;
      double bottom = held.centre[2] - held.half[2];
      if (m->geom_type[o] == mjGEOM_PLANE) {
        clear = std::min(clear, bottom - data_->geom_xpos[3 * o + 2]);
        continue;
      }
      Box other = WorldBox(o);
      bool apart = false;
      for (int axis = 0; axis < 2; ++axis) {
        apart = apart || std::abs(held.centre[axis] - other.centre[axis]) >
                             held.half[axis] + other.half[axis];
      }
      if (!apart) clear = std::min(clear, bottom - (other.centre[2] + other.half[2]));
    }
  }
  // one step of slack for rounding
  return std::max(0, static_cast<int>(std::floor(clear / kLowerStep)) - 1);
}

World::Box World::WorldBox(int geom) const {
  const Box& local = geom_box_[geom];
  const double* p = data_->geom_xpos + 3 * geom;
  const double* r = data_->geom_xmat + 9 * geom;
  Box box;
  for (int i = 0; i < 3; ++i) {
    box.centre[i] = p[i];
    box.half[i] = kBoxSlack;
    for (int j = 0; j < 3; ++j) {
      box.centre[i] += r[3 * i + j] * local.centre[j];
      box.half[i] += std::abs(r[3 * i + j]) * local.half[j];
    }
  }
  return box;
}

double World::LowerUntilTouch(int object, const Vec3& offset, const Quat& orientation,
                              double cup_top) {
  // the cup at height h carries the object's body frame to (cup xy + offset xy, h + offset.z)
  auto touches_at = [&](double h) {
    SetBodyPose(object, {offset.x, offset.y, h + offset.z}, orientation);
    return HeldTouches(object);
  };
  OnlyPairsWith only_held(model_, object_body_[object - 1]);
  double free_h = cup_top;
  if (touches_at(free_h)) return free_h;
  double floor_h = -kTravelHeight;  // far below anything: the table stops it first
  double hit_h = free_h;
  // the first steps cannot touch anything: take them without collision checks, on the same
  // grid of heights, so the object stops where checking every step would stop it
  for (int skip = StepsClearOfEverything(object); skip > 0; --skip) {
    hit_h = free_h - kLowerStep;
    if (hit_h < floor_h) break;
    free_h = hit_h;
  }
  while (true) {
    hit_h = free_h - kLowerStep;
    if (hit_h < floor_h || touches_at(hit_h)) break;
    free_h = hit_h;
  }
  for (int i = 0; i < kBisections; ++i) {
    double mid = (free_h + hit_h) / 2;
    (touches_at(mid) ? hit_h : free_h) = mid;
  }
  touches_at(free_h);
  return free_h;
}

void World::ShowMotion(const Carried* carried) {
  if (!motion_data_) motion_data_ = mj_makeData(model_);
  mj_copyData(motion_data_, model_, data_);
  if (carried) {
    MoveCup(motion_data_, carried->cup, carried->yaw);
    if (carried->held) {
      SetBodyPose(motion_data_, carried->held,
                  carried->cup + Quat::FromYaw(carried->yaw).Rotate(carried->local),
                  Yawed(carried->yaw, carried->local_orientation));
    }
  }
  // positions only: what the renderer reads
  mj_kinematics(model_, motion_data_);
  Image rgb;
  Draw(motion_data_, motion_.view == ViewName::kTop ? top_camera_id_ : front_camera_id_, &rgb,
       nullptr);
  motion_.frame(rgb);
}

Renderer& World::renderer() {
  if (!renderer_) {
    renderer_ =
        std::make_unique<Renderer>(model_, geom_object_, top_camera_.width, top_camera_.height);
  }
  return *renderer_;
}

void World::Draw(const mjData* data, int camera, Image* rgb, cv::Mat* segmentation,
                 cv::Mat* depth) {
  renderer().Render(data, camera, rgb, segmentation, depth);
}

void World::ShowCarry(Carried from, const Vec3& to, double yaw1) {
  int n = std::max(1, motion_.carry_frames);
  Vec3 start = from.cup;
  double yaw0 = from.yaw;
  for (int i = 0; i <= n; ++i) {
    double t = static_cast<double>(i) / n;
    from.cup = start + (to - start) * t;
    from.yaw = yaw0 + AngleDiff(yaw1, yaw0) * t;
    ShowMotion(&from);
  }
}

void World::MoveCup(mjData* data, const Vec3& position, double yaw) const {
  SetMocapPose(data, suction_mocap_, position, yaw);
}

ActionResult World::Execute(const Action& raw) {
  Action a = raw.Clamped();
  return scene_.end_effector == EndEffector::kSpatula ? Push(a) : PickAndPlace(a);
}

ActionResult World::PickAndPlace(const Action& a) {
  double yaw0 = YawOf(a.pose0_rotation), yaw1 = YawOf(a.pose1_rotation);
  Vec3 pick{a.pose0_position[0], a.pose0_position[1], kTravelHeight};
  Vec3 place{a.pose1_position[0], a.pose1_position[1], kTravelHeight};
  ActionResult result;

  // approach above pose0, then descend until the cup touches something
  MoveCup(pick, yaw0);
  double touch_z = 0;
  int geom = RayDown(pick.x, pick.y, &touch_z);
  result.pick_point = {pick.x, pick.y, geom >= 0 ? touch_z : 0.0};
  int object = geom >= 0 ? geom_object_[geom] : 0;
  if (motion_.frame) {
    Carried down{.cup = result.pick_point, .yaw = yaw0};
    ShowMotion(&down);
  }
  if (object == 0 || object_qpos_[object - 1] < 0) {
    // nothing movable under the cup: it rises again holding nothing
    MoveCup(pick, yaw0);
    Forward();
    return result;
  }
  result.picked = object;

  // attach: keep the object's pose relative to the cup while the cup moves and turns
  ObjectState held = Object(object);
  Vec3 cup_at_pick = result.pick_point;
  Quat unturn = Quat::FromYaw(-yaw0);
  Vec3 local = unturn.Rotate(held.pose.position - cup_at_pick);
  Quat local_orientation = (unturn * held.pose.orientation).Normalized();

  // lift, move above pose1 turning to yaw1, descend until the held object touches
  Quat turn = Quat::FromYaw(yaw1);
  Vec3 offset = turn.Rotate(local);
  Vec3 offset_xy{place.x + offset.x, place.y + offset.y, offset.z};
  Quat orientation = Yawed(yaw1, local_orientation);
  // the carry is shown, not simulated: the primitive sets the object down from above the place
  if (motion_.frame) ShowCarry({pick, yaw0, object, local, local_orientation}, place, yaw1);
  double release_h = LowerUntilTouch(object, offset_xy, orientation, kTravelHeight);
  result.place_point = {place.x, place.y, release_h};
  MoveCup({place.x, place.y, release_h}, yaw1);
  if (motion_.frame) ShowMotion();

  // release, rise, and let everything come to rest
  MoveCup(place, yaw1);
  Forward();
  if (motion_.frame) ShowMotion();
  int steps = Settle();
  result.settled = steps > 0;
  result.settle_steps = std::abs(steps);
  return result;
}

void World::MoveBlade(const Vec3& position, double yaw) {
  SetMocapPose(data_, spatula_mocap_, position, yaw);
}

bool World::BladeTouches(bool movable_only) const {
  for (int i = 0; i < data_->ncon; ++i) {
    const mjContact& c = data_->contact[i];
    if (c.dist >= 0 || (c.geom1 != blade_geom_ && c.geom2 != blade_geom_)) continue;
    int object = geom_object_[c.geom1 == blade_geom_ ? c.geom2 : c.geom1];
    if (!movable_only || (object > 0 && object_qpos_[object - 1] >= 0)) return true;
  }
  return false;
}

double World::LowerBladeUntilTouch(const Vec3& at, double yaw) {
  auto touches_at = [&](double h) {
    MoveBlade({at.x, at.y, h}, yaw);
    mj_kinematics(model_, data_);
    mj_collision(model_, data_);
    CheckWarnings();
    return BladeTouches(false);
  };
  OnlyPairsWith only_blade(model_, model_->geom_bodyid[blade_geom_]);
  double free_h = kTravelHeight;
  if (touches_at(free_h)) return free_h;
  double hit_h = free_h;
  while (free_h > kBladeLow) {
    hit_h = std::max(kBladeLow, free_h - kLowerStep);
    if (touches_at(hit_h)) break;
    free_h = hit_h;
  }
  if (free_h > kBladeLow) {
    for (int i = 0; i < kBisections; ++i) {
      double mid = (free_h + hit_h) / 2;
      (touches_at(mid) ? hit_h : free_h) = mid;
    }
  }
  touches_at(free_h);
  return free_h;
}

ActionResult World::Push(const Action& a) {
  ActionResult result;
  result.tool = EndEffector::kSpatula;
  Vec3 from{a.pose0_position[0], a.pose0_position[1], 0};
  Vec3 to{a.pose1_position[0], a.pose1_position[1], 0};
  double length = (to - from).Norm();
  // no direction to push in: the blade stays up
  if (length < 1e-9) return result;
  Vec3 d = (to - from) * (1 / length);
  double yaw = std::atan2(d.y, d.x);
  Vec3 start = from - d * kPushLead, end = to - d * kPushShort;

  // go down behind pose0 until the blade meets something (or nearly the table)
  start.z = end.z = LowerBladeUntilTouch(start, yaw);
  result.pick_point = start;
  Forward();
  if (motion_.frame) ShowMotion();

  // drive straight, a physics step at a time: what the blade meets slides and collides
  Vec3 path = end - start;
  int steps =
      std::max(1, static_cast<int>(std::ceil(path.Norm() / (kBladeSpeed * model_->opt.timestep))));
  int every = std::max(1, steps / std::max(1, motion_.carry_frames));
  for (int i = 1; i <= steps; ++i) {
    MoveBlade(start + path * (static_cast<double>(i) / steps), yaw);
    Step();
    result.pushed = result.pushed || BladeTouches(true);
    if (motion_.frame && i % every == 0) ShowMotion();
  }
  result.place_point = end;

  // rise, and let everything come to rest
  MoveBlade({end.x, end.y, kTravelHeight}, yaw);
  Forward();
  int settle = Settle();
  result.settled = settle > 0;
  result.settle_steps = std::abs(settle);
  return result;
}

const View& World::Observe(ViewName view) {
  ObserveRgb(view);
  bool top = view == ViewName::kTop;
  Fresh& fresh = top ? top_fresh_ : front_fresh_;
  View& v = top ? observation_.top : observation_.front;
  if (!fresh.segmentation) {
    // a fresh image, since earlier views may still be held and read
    cv::Mat segmentation;
    Draw(data_, top ? top_camera_id_ : front_camera_id_, nullptr, &segmentation);
    v.segmentation = segmentation;
    fresh.segmentation = true;
  }
  return v;
}

const Image& World::ObserveRgb(ViewName view) {
  bool top = view == ViewName::kTop;
  Fresh& fresh = top ? top_fresh_ : front_fresh_;
  View& v = top ? observation_.top : observation_.front;
  if (!fresh.rgb) {
    // the depth image comes with the top view's colour pass: a robot's look reads both. Fresh
    // images, since earlier views may still be held and read
    Image rgb;
    cv::Mat depth;
    Draw(data_, top ? top_camera_id_ : front_camera_id_, &rgb, nullptr, top ? &depth : nullptr);
    v = View{rgb, cv::Mat()};
    if (top) top_depth_ = depth;
    fresh = {.rgb = true, .segmentation = false};
  }
  return v.rgb;
}

const Observation& World::Observe() {
  Observe(ViewName::kTop);
  Observe(ViewName::kFront);
  return observation_;
}

View World::Render(ViewName view, bool segmentation) {
  View v;
  int camera = view == ViewName::kTop ? top_camera_id_ : front_camera_id_;
  Draw(data_, camera, &v.rgb, segmentation ? &v.segmentation : nullptr);
  return v;
}

cv::Mat World::RenderDepth(ViewName view) {
  cv::Mat depth;
  int camera = view == ViewName::kTop ? top_camera_id_ : front_camera_id_;
  renderer().RenderDepth(data_, camera, &depth);
  return depth;
}

const cv::Mat& World::ObserveTopDepth() {
  // the top view's colour pass draws its depth too
  ObserveRgb(ViewName::kTop);
  return top_depth_;
}

int World::num_contacts() const { return data_->ncon; }
int World::contact_capacity() const { return model_->nconmax; }

Snapshot World::Save() const {
  Snapshot s;
  SaveInto(&s);
  return s;
}

void World::SaveInto(Snapshot* s) const {
  auto copy = [](const double* p, int n, std::vector<double>* v) { v->assign(p, p + n); };
  s->time = data_->time;
  copy(data_->qpos, model_->nq, &s->qpos);
  copy(data_->qvel, model_->nv, &s->qvel);
  copy(data_->act, model_->na, &s->act);
  copy(data_->qacc_warmstart, model_->nv, &s->qacc_warmstart);
  copy(data_->mocap_pos, 3 * model_->nmocap, &s->mocap_pos);
  copy(data_->mocap_quat, 4 * model_->nmocap, &s->mocap_quat);
}

void World::Restore(const Snapshot& s) {
  Paste(s);
  Forward();
}

void World::Paste(const Snapshot& s) {
  auto paste = [](const std::vector<double>& v, double* p, int n, const char* what) {
    if (static_cast<int>(v.size()) != n) {
      throw InputError(std::string("snapshot does not fit this world: ") + what + " has " +
                       std::to_string(v.size()) + " values, expected " + std::to_string(n));
    }
    std::copy(v.begin(), v.end(), p);
  };
  paste(s.qpos, data_->qpos, model_->nq, "qpos");
  paste(s.qvel, data_->qvel, model_->nv, "qvel");
  paste(s.act, data_->act, model_->na, "act");
  paste(s.qacc_warmstart, data_->qacc_warmstart, model_->nv, "qacc_warmstart");
  paste(s.mocap_pos, data_->mocap_pos, 3 * model_->nmocap, "mocap_pos");
  paste(s.mocap_quat, data_->mocap_quat, 4 * model_->nmocap, "mocap_quat");
  data_->time = s.time;
}

}  // namespace i2a::world
