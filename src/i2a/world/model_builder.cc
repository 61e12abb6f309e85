#include "i2a/world/model_builder.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "i2a/assets/texture.h"
#include "i2a/core/error.h"
#include "i2a/world/camera.h"
#include "i2a/world/workspace.h"

namespace i2a::world {
namespace {

// the direction sunlight travels: down, towards +x and +y, so shadows fall down-right in the
// top view as in VIMA-Bench's images
constexpr Vec3 kSunDirection{0.35, 0.25, -1};

// The sun's shadow map covers a square of +-kShadowClip metres (across its rays) around the
// workspace centre. Every table point either camera sees lies within 0.62 m of the centre across
// the rays (the far corners of the front view); outside the map a point would take the edge's
// depth and could come out shadowed. 512 texels over 1.5 m are 2.9 mm each, under a scale-1
// pixel (3.9 mm), so a shadow's edge is no blockier than the image's own pixels. Drawing the map
// is most of an RGB image's cost: 1024 texels (1.46 mm) made a t01 episode's drawing 2.45 ms
// instead of 2.08 (medians of 300), and the 2048 texels over 3 m before that made an observation
// of both views 5.6 ms instead of 3.3.
constexpr double kShadowClip = 0.75;
constexpr int kShadowMapSize = 512;

// The table plane, +-3 m, and the spacing of the grid of quads MuJoCo draws it as (a plane's
// third size). A grid is there for per-vertex lighting, but both lights here are directional
// and have no specular part, so a flat plane is lit the same at every vertex, and a spacing as
// wide as the plane draws the fewest quads. The 0.1 m grid drew 3,600, in each of an RGB image's
// three passes: 5.5% of the protocol's instructions. The images and depth are the same but for
// a rare pixel on a shadow's edge, where the plane's depth in the shadow map comes from other
// triangles (one pixel in 2 of 51 episodes' first views at each task's top level, seeds 0-2).
constexpr const char* kTablePlaneSize = "3 3 3";

// Room for contacts. Multi-part catalogue objects resting on the table or in a base make up to
// 136 contacts, at most 3.7 per geom (measured over oracle episodes of the six tasks), and
// running out of the most room is an error. MuJoCo 2.2 sizes its solver buffers by njmax, 3 rows
// (condim 3) per contact: njmax^2 of them (12 bytes each) are cleared whenever an mjData is made,
// and room for 300 contacts costs 12 MB. So a scene may have room for 10 contacts per geom, up
// to 300, but starts with room for 4 per geom (a resting box or mesh part makes up to 4 with the
// table) and grows it, twice as much at a time, when a step needs more: clearing the whole room
// made a t01 episode's mj_makeData 6.3 M instructions, the first room 2.2 M. Fixed
// bodies never collide with each other or the table, so a scene with nothing movable (a prompt
// asset's picture) needs no room at all. Multi-part objects stacked on each other (follow_order's
// letters, two objects in one base) touch part to part and made more than 300: such scenes say
// so and may grow to 600. The spatula's lowering checks contacts outside the steps that grow the
// room, so a scene with the spatula starts with all of it.
constexpr int kContactsPerGeom = 10;
constexpr int kFirstContactsPerGeom = 4;
constexpr int kMaxContacts = 300;
constexpr int kMaxStackedContacts = 600;

int Geoms(const SceneSpec& scene) {
  // the table, the cup and, when the robot holds it, the spatula's blade
  int geoms = scene.end_effector == EndEffector::kSpatula ? 3 : 2;
  for (const ObjectSpec& o : scene.objects) geoms += static_cast<int>(o.shape.parts.size());
  return geoms;
}

bool AnyMovable(const SceneSpec& scene) {
  return std::any_of(scene.objects.begin(), scene.objects.end(),
                     [](const ObjectSpec& o) { return !o.fixed; });
}

int ContactRoom(const SceneSpec& scene) {
  int most = scene.stacked ? kMaxStackedContacts : kMaxContacts;
  return AnyMovable(scene) ? std::min(most, kContactsPerGeom * Geoms(scene)) : 0;
}

int FirstContactRoom(const SceneSpec& scene, int most) {
  if (scene.end_effector == EndEffector::kSpatula) return most;
  return std::min(most, kFirstContactsPerGeom * Geoms(scene));
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string Vec(const Vec3& v) { return Num(v.x) + " " + Num(v.y) + " " + Num(v.z); }

std::string Rgba(const cv::Vec3b& rgb) {
  return Num(rgb[0] / 255.0) + " " + Num(rgb[1] / 255.0) + " " + Num(rgb[2] / 255.0) + " 1";
}

// one convex mesh part in MuJoCo's binary MSH format: the counts of vertices, normals (none:
// MuJoCo computes them), texture coordinates and faces as 32-bit integers, then the vertices
// and texture coordinates as floats and the faces' vertex indices. An OBJ file would be printed
// here and parsed again by MuJoCo for every world, for the same floats.
std::vector<uint8_t> MshFile(const assets::ConvexMesh& mesh) {
  auto vertices = static_cast<int32_t>(mesh.vertices.size());
  bool has_uv = mesh.uv.size() == mesh.vertices.size();
  int32_t counts[4] = {vertices, 0, has_uv ? vertices : 0,
                       static_cast<int32_t>(mesh.triangles.size())};
  std::vector<float> floats;
  for (const Vec3& v : mesh.vertices) {
    floats.insert(floats.end(),
                  {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)});
  }
  if (has_uv) {
    // MuJoCo flips v when it reads an OBJ file, not an MSH one; the parts are made for OBJ
    for (const auto& uv : mesh.uv) {
      floats.insert(floats.end(), {static_cast<float>(uv[0]), 1.0f - static_cast<float>(uv[1])});
    }
  }
  std::vector<int32_t> faces;
  for (const auto& t : mesh.triangles) faces.insert(faces.end(), t.begin(), t.end());
  std::vector<uint8_t> file(sizeof counts + floats.size() * sizeof(float) +
                            faces.size() * sizeof(int32_t));
  uint8_t* at = file.data();
  auto put = [&at](const void* bytes, size_t size) {
    std::memcpy(at, bytes, size);
    at += size;
  };
  put(counts, sizeof counts);
  put(floats.data(), floats.size() * sizeof(float));
  put(faces.data(), faces.size() * sizeof(int32_t));
  return file;
}

// a texture image in MuJoCo's custom texture format (a file not named .png): width and height
// as 32-bit integers, then the RGB rows. PNG would be encoded here and decoded again by MuJoCo
// for every world, for the same pixels.
std::vector<uint8_t> RawTexture(const Image& rgb) {
  CV_Assert(rgb.type() == CV_8UC3 && rgb.isContinuous());
  int32_t size[2] = {rgb.cols, rgb.rows};
  std::vector<uint8_t> file(sizeof size + rgb.total() * 3);
  std::memcpy(file.data(), size, sizeof size);
  std::memcpy(file.data() + sizeof size, rgb.data, rgb.total() * 3);
  return file;
}

void ValidateObject(const ObjectSpec& o, size_t index) {
  std::string who = "scene object " + std::to_string(index) + " ('" + o.name + "')";
  if (o.shape.parts.empty()) throw InputError(who + " has a shape with no parts");
  for (const assets::Part& p : o.shape.parts) {
    if (p.type == assets::Part::Type::kMesh && p.mesh.vertices.size() < 4) {
      throw InputError(who + " has a mesh part with fewer than 4 vertices");
    }
  }
}

class Builder {
 public:
  Builder(const SceneSpec& scene, const WorldOptions& options) : scene_(scene), options_(options) {}

  ModelFiles Build() {
    for (size_t i = 0; i < scene_.objects.size(); ++i) {
      ValidateObject(scene_.objects[i], i);
      AddObject(scene_.objects[i], i);
    }
    std::ostringstream xml;
    // convexhull off: MuJoCo would run qhull on every mesh of every model load to speed up
    // collisions with big meshes, a fifth of building a world; each part here is already convex
    // with at most 192 vertices (most have a few dozen), which collision searches directly.
    // multiccd: a convex mesh part resting on another (an object on a container's floor or a
    // pallet's deck) otherwise gets one contact point, rocks on it without ever coming to rest
    // and sinks up to 3 mm into the floor; several points let it lie flat
    xml << "<mujoco model=\"tabletop\">\n"
        << "<compiler angle=\"radian\" autolimits=\"true\" convexhull=\"false\"/>\n"
        << "<option timestep=\"" << Num(options_.timestep)
        << "\" gravity=\"0 0 -9.8\" cone=\"elliptic\">\n"
        << "<flag multiccd=\"enable\"/>\n</option>\n"
        << "<size nconmax=\"0\" njmax=\"0\"/>\n"
        << Header() << "<asset>\n"
        << assets_.str() << "</asset>\n<worldbody>\n"
        << Environment() << bodies_.str() << "</worldbody>\n</mujoco>\n";
    files_.xml = xml.str();
    files_.contacts = ContactRoom(scene_);
    files_.first_contacts = FirstContactRoom(scene_, files_.contacts);
    return std::move(files_);
  }

 private:
  std::string Header() const {
    CameraModel top = TopCamera(options_.scale);
    std::ostringstream h;
    // extent 1 makes znear/zfar absolute metres; the cameras are 1 km away
    h << "<statistic extent=\"1\" center=\"0.5 0 0\"/>\n"
      << "<visual>\n"
      << "<global offwidth=\"" << top.width << "\" offheight=\"" << top.height << "\"/>\n"
      << "<quality shadowsize=\"" << kShadowMapSize << "\" offsamples=\"0\"/>\n"
      << "<map znear=\"" << Num(kDepthNear) << "\" zfar=\"" << Num(kDepthFar) << "\" shadowclip=\""
      << Num(kShadowClip) << "\"/>\n"
      << "<headlight ambient=\"0.45 0.45 0.45\" diffuse=\"0.35 0.35 0.35\" "
         "specular=\"0 0 0\"/>\n"
      << "</visual>\n"
      << "<default>\n"
      << "<geom condim=\"3\" friction=\"0.8 0.02 0.001\" solref=\"0.01 1\" "
         "solimp=\"0.95 0.99 0.001\" margin=\"0\"/>\n"
      << "<joint damping=\"0.0\"/>\n"
      << "</default>\n";
    return h.str();
  }

  std::string Environment() const {
    std::ostringstream e;
    // the shadow map shares the cameras' depth range (znear..zfar), so the sun sits as far
    // from the table as the cameras do
    Vec3 dir = kSunDirection * (1 / kSunDirection.Norm());
    Vec3 sun = Vec3{0.5, 0, 0} - dir * kCameraDistance;
    e << "<light name=\"sun\" directional=\"true\" pos=\"" << Vec(sun) << "\" dir=\"" << Vec(dir)
      << "\" diffuse=\"0.2 0.2 0.2\" specular=\"0 0 0\" castshadow=\""
      << (options_.shadows ? "true" : "false") << "\"/>\n";
    if (scene_.table) {
      std::string grey = Num(kTableGrey);
      e << "<geom name=\"" << kTableGeom << "\" type=\"plane\" size=\"" << kTablePlaneSize
        << "\" rgba=\"" << grey << " " << grey << " " << grey << " 1\"/>\n";
    } else {
      // prompt assets are objects on black: an invisible floor still holds them up
      e << "<geom name=\"" << kTableGeom << "\" type=\"plane\" size=\"" << kTablePlaneSize
        << "\" rgba=\"0 0 0 0\"/>\n";
    }
    e << Camera(TopCamera(options_.scale)) << Camera(FrontCamera(options_.scale));
    // the floating suction cup: moved kinematically, invisible, never colliding
    e << "<body name=\"" << kSuctionBody << "\" mocap=\"true\" pos=\"0.5 0 " << Num(kTravelHeight)
      << "\">\n"
      << "<geom type=\"sphere\" size=\"0.01\" group=\"" << kHiddenGroup
      << "\" contype=\"0\" conaffinity=\"0\" rgba=\"1 1 1 0\"/>\n</body>\n";
    if (scene_.end_effector == EndEffector::kSpatula) e << Spatula();
    return e.str();
  }

  // the spatula's blade: moved kinematically, invisible like the arm, and colliding: it pushes
  // the movable objects it meets
  static std::string Spatula() {
    Vec3 half{kBladeThickness / 2, kBladeWidth / 2, kBladeHeight / 2};
    return "<body name=\"" + std::string(kSpatulaBody) + "\" mocap=\"true\" pos=\"0.5 0 " +
           Num(kTravelHeight) + "\">\n<geom type=\"box\" size=\"" + Vec(half) + "\" pos=\"0 0 " +
           Num(half.z) + "\" group=\"" + std::to_string(kHiddenGroup) +
           "\" rgba=\"1 1 1 0\"/>\n</body>\n";
  }

  static std::string Camera(const CameraModel& c) {
    return "<camera name=\"" + c.name + "\" pos=\"" + Vec(c.position) + "\" xyaxes=\"" +
           Vec(c.right) + " " + Vec(c.up) + "\" fovy=\"" + Num(c.fovy_deg) + "\"/>\n";
  }

  // the material attribute for an object's texture, declaring the texture on first use
  std::string Material(const std::string& texture_name) {
    const assets::Texture& t = assets::FindTexture(texture_name);
    if (t.is_flat) return "rgba=\"" + Rgba(t.rgb) + "\"";
    std::string id = "tex" + std::to_string(materials_.size());
    auto [it, inserted] = materials_.emplace(texture_name, id);
    if (inserted) {
      files_.files[id + ".rgb"] = RawTexture(t.image);
      assets_ << "<texture name=\"" << id << "\" type=\"2d\" file=\"" << id << ".rgb\"/>\n"
              << "<material name=\"" << id << "\" texture=\"" << id
              << "\" specular=\"0\" shininess=\"0\"/>\n";
    }
    return "material=\"" + it->second + "\"";
  }

  void AddObject(const ObjectSpec& o, size_t index) {
    std::string body = ObjectBodyName(index);
    std::string look = Material(o.texture);
    std::string contact = o.collides ? "" : " contype=\"0\" conaffinity=\"0\"";
    // start a hair above the stated height so resting contacts begin unpenetrated
    Vec3 pos = o.position + Vec3{0, 0, o.fixed ? 0.0 : 1e-4};
    bodies_ << "<body name=\"" << body << "\" pos=\"" << Vec(pos) << "\" euler=\"0 0 " << Num(o.yaw)
            << "\">\n";
    if (!o.fixed) bodies_ << "<freejoint/>\n";
    for (size_t k = 0; k < o.shape.parts.size(); ++k) {
      bodies_ << PartGeom(o.shape.parts[k], body + "_part" + std::to_string(k), look + contact);
    }
    bodies_ << "</body>\n";
  }

  std::string PartGeom(const assets::Part& p, const std::string& name, const std::string& attrs) {
    std::ostringstream g;
    g << "<geom name=\"" << name << "\" ";
    switch (p.type) {
      case assets::Part::Type::kBox:
        g << "type=\"box\" size=\"" << Vec(p.half_size) << "\" pos=\"" << Vec(p.position)
          << "\" euler=\"0 0 " << Num(p.yaw) << "\" ";
        break;
      case assets::Part::Type::kCylinder:
        g << "type=\"cylinder\" size=\"" << Num(p.half_size.x) << " " << Num(p.half_size.z)
          << "\" pos=\"" << Vec(p.position) << "\" ";
        break;
      case assets::Part::Type::kMesh: {
        std::string file = name + ".msh";
        files_.files[file] = MshFile(p.mesh);
        assets_ << "<mesh name=\"" << name << "\" file=\"" << file << "\"/>\n";
        g << "type=\"mesh\" mesh=\"" << name << "\" ";
        break;
      }
    }
    g << attrs << "/>\n";
    return g.str();
  }

  const SceneSpec& scene_;
  const WorldOptions& options_;
  ModelFiles files_;
  std::ostringstream assets_;
  std::ostringstream bodies_;
  std::map<std::string, std::string> materials_;  // texture name -> material name
};

}  // namespace

int ConstraintRows(int contacts) { return 3 * contacts + 100; }

std::string ObjectBodyName(size_t index) { return "obj" + std::to_string(index + 1); }

ModelFiles BuildModelFiles(const SceneSpec& scene, const WorldOptions& options) {
  if (options.scale < 1 || options.scale > 8) {
    throw InputError("image scale must be an integer from 1 to 8, got " +
                     std::to_string(options.scale));
  }
  return Builder(scene, options).Build();
}

}  // namespace i2a::world
