#include "i2a/world/renderer.h"

// glBindFramebuffer and the other entry points past OpenGL 1.3, which libOSMesa exports
#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "i2a/core/error.h"
#include "i2a/world/model_builder.h"

namespace i2a::world {
namespace {

// the plane geoms of a model, in order, by their sizes (their display lists depend on nothing
// else)
std::vector<mjtNum> PlaneSizes(const mjModel* m) {
  std::vector<mjtNum> sizes;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] != mjGEOM_PLANE) continue;
    sizes.insert(sizes.end(), m->geom_size + 3 * g, m->geom_size + 3 * g + 3);
  }
  return sizes;
}

void FreeMeshes(mjrContext* context) {
  if (context->rangeMesh > 0) glDeleteLists(context->baseMesh, context->rangeMesh);
  context->rangeMesh = 0;
}

// The process's mesh display lists by content. Worlds are built from the same catalogue parts
// over and over (an object's parts, the same object in the next episode, its prompt picture),
// and compiling a mesh's list was most of making a renderer; a list is compiled once, by MuJoCo's
// own mjr_uploadMesh, and called by every renderer whose model has a mesh of the same triangles.
// Up to kIdle lists no renderer uses are kept (a few kilobytes each), the least recently used
// going first.
class MeshCache {
 public:
  static constexpr size_t kIdle = 1024;

  // the display list of mesh k of m, compiled unless the cache holds one of the same triangles
  unsigned int Acquire(const mjModel* m, int k) {
    if (m->mesh_graphadr[k] >= 0) {
      throw Error("renderer: a mesh has a convex hull graph, which the tabletop never compiles");
    }
    std::string key = Triangles(m, k);
    auto it = entries_.find(key);
    if (it == entries_.end()) {
      unsigned int list = glGenLists(2);
      // mjr_uploadMesh compiles mesh k into list baseMesh + 2k, after deleting that list and the
      // next (a hull's, here the pair's second, which stays free): a base that puts it on `list`
      upload_.baseMesh = list - 2 * static_cast<unsigned int>(k);
      mjr_uploadMesh(m, &upload_, k);
      it = entries_.emplace(std::move(key), Entry{list, 0, 0}).first;
      by_list_[list] = it;
    } else if (it->second.users == 0) {
      --idle_;
    }
    ++it->second.users;
    return it->second.list;
  }

  void Release(unsigned int list) {
    Entry& e = by_list_.at(list)->second;
    e.last_use = ++clock_;
    if (--e.users == 0) ++idle_;
    EvictIdle();
  }

 private:
  struct Entry {
    unsigned int list;
    int users;
    uint64_t last_use;
  };
  using Entries = std::unordered_map<std::string, Entry>;

  // every byte mjr_uploadMesh reads for mesh k: its vertices, normals, texture coordinates (when
  // it has them) and faces, with their counts
  static std::string Triangles(const mjModel* m, int k) {
    int vertices = m->mesh_vertnum[k], faces = m->mesh_facenum[k];
    bool uv = m->mesh_texcoordadr[k] >= 0;
    std::string key;
    auto put = [&key](const void* bytes, size_t size) {
      key.append(static_cast<const char*>(bytes), size);
    };
    int counts[3] = {vertices, faces, uv ? 1 : 0};
    put(counts, sizeof counts);
    put(m->mesh_vert + 3 * m->mesh_vertadr[k], 3 * sizeof(float) * vertices);
    put(m->mesh_normal + 3 * m->mesh_vertadr[k], 3 * sizeof(float) * vertices);
    if (uv) put(m->mesh_texcoord + 2 * m->mesh_texcoordadr[k], 2 * sizeof(float) * vertices);
    put(m->mesh_face + 3 * m->mesh_faceadr[k], 3 * sizeof(int) * faces);
    return key;
  }

  void EvictIdle() {
    while (idle_ > kIdle) {
      auto oldest = entries_.end();
      for (auto it = entries_.begin(); it != entries_.end(); ++it) {
        if (it->second.users == 0 &&
            (oldest == entries_.end() || it->second.last_use < oldest->second.last_use)) {
          oldest = it;
        }
      }
      // the pair's second list (a hull's) was never made
      glDeleteLists(oldest->second.list, 1);
      by_list_.erase(oldest->second.list);
      entries_.erase(oldest);
      --idle_;
    }
  }

  mjrContext upload_{};  // only its baseMesh is read
  Entries entries_;
  std::unordered_map<unsigned int, Entries::iterator> by_list_;
  size_t idle_ = 0;
  uint64_t clock_ = 0;
};

// The thread's GL textures by content. Worlds use the same catalogue textures over and over,
// and uploading one (with llvmpipe building its mipmaps) cost more than drawing it; a texture
// is uploaded once and shared by every renderer that uses its pixels. Up to kIdle textures no
// renderer uses are kept (the catalogue's 65 pattern textures nearly all fit, about 9 MB with
// their copies here), the least recently used going first.
class TextureCache {
 public:
  static constexpr size_t kIdle = 64;

  // 2D texture t of m in context->texture[t], uploaded unless the cache holds its pixels
  void Acquire(const mjModel* m, int t, mjrContext* context) {
    std::string_view pixels = Pixels(m, t);
    for (Entry& e : entries_) {
      if (e.width == m->tex_width[t] && e.pixels == pixels) {
        ++e.users;
        context->texture[t] = e.name;
        return;
      }
    }
    glGenTextures(1, &context->texture[t]);
    mjr_uploadTexture(m, context, t);
    entries_.push_back({std::string(pixels), m->tex_width[t], context->texture[t], 1, 0});
  }

  void Release(unsigned int name) {
    for (Entry& e : entries_) {
      if (e.name == name) {
        --e.users;
        e.last_use = ++clock_;
      }
    }
    EvictIdle();
  }

 private:
  struct Entry {
    std::string pixels;
    int width;
    unsigned int name;
    int users;
    uint64_t last_use;
  };

  // the RGB bytes of 2D texture t
  static std::string_view Pixels(const mjModel* m, int t) {
    size_t bytes = 3 * static_cast<size_t>(m->tex_width[t]) * m->tex_height[t];
    return {reinterpret_cast<const char*>(m->tex_rgb) + m->tex_adr[t], bytes};
  }

  void EvictIdle() {
    auto idle = [](const Entry& e) { return e.users == 0; };
    while (static_cast<size_t>(std::count_if(entries_.begin(), entries_.end(), idle)) > kIdle) {
      auto oldest = entries_.end();
      for (auto it = entries_.begin(); it != entries_.end(); ++it) {
        if (idle(*it) && (oldest == entries_.end() || it->last_use < oldest->last_use)) {
          oldest = it;
        }
      }
      glDeleteTextures(1, &oldest->name);
      entries_.erase(oldest);
    }
  }

  std::vector<Entry> entries_;
  uint64_t clock_ = 0;
};

}  // namespace

// The process's one OSMesa context, used by one thread at a time. llvmpipe compiles its shaders
// again for each new context, which cost more than the rest of a world's first image, and
// contexts used at once on several threads are unsafe: mapping a resource (a texture upload, a
// read of pixels) walks every context's queued drawing (llvmpipe_flush_resource), which the
// other threads change under it. So every renderer draws in this context, holding its mutex.
// The context's default framebuffer is a tiny dummy; drawing goes to MuJoCo's offscreen
// framebuffer.
//
// What mjr_makeContext makes that does not depend on the model's objects (the offscreen
// framebuffer, the shadow map, fonts, the built-in shapes, the table plane) is made once per
// image size and shared by every renderer of that size; textures and meshes' display lists are
// shared by content. A shadow map per world cost a 16 MB allocation
// cleared page by page, most of the time to a world's first image.
struct Renderer::Gl {
  std::mutex mutex;
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  std::vector<uint8_t> buffer = std::vector<uint8_t>(16 * 16 * 4);

  struct Shared {
    mjrContext context;
    std::vector<mjtNum> plane_sizes;  // of the model the shared objects were made from
  };
  std::map<std::pair<int, int>, Shared> shared;  // by offscreen width and height
  TextureCache textures;
  MeshCache meshes;

  // the shared objects for `m`'s image size, made from `m` (without its textures and meshes) the
  // first time
  const mjrContext& SharedFor(const mjModel* m) {
    auto key = std::make_pair(m->vis.global.offwidth, m->vis.global.offheight);
    auto it = shared.find(key);
    if (it == shared.end()) {
      it = shared.emplace(key, Shared{}).first;
      mjrContext& c = it->second.context;
      mjr_defaultContext(&c);
      mjr_makeContext(m, &c, mjFONTSCALE_50);
      if (c.ntexture > 0) glDeleteTextures(c.ntexture, c.texture);
      c.ntexture = 0;
      FreeMeshes(&c);
      it->second.plane_sizes = PlaneSizes(m);
    }
    const Shared& s = it->second;
    // every tabletop model has the same table plane and quality settings; anything else would
    // draw with another model's plane or shadow map
    bool flat_textures = std::all_of(m->tex_type, m->tex_type + m->ntex,
                                     [](int type) { return type == mjTEXTURE_2D; });
    if (PlaneSizes(m) != s.plane_sizes || m->vis.quality.shadowsize != s.context.shadowSize ||
        m->nhfield > 0 || m->nskin > 0 || !flat_textures) {
      throw Error(
          "renderer: a model differs from the tabletop in its planes, shadow map, "
          "height fields, skins or texture types");
    }
    return s.context;
  }

  // `m`'s textures in `context` (a copy of the shared objects), and the display lists of its
  // meshes in `mesh_lists` (by mesh id; the context holds none of its own)
  void UploadModel(const mjModel* m, mjrContext* context, std::vector<unsigned int>* mesh_lists) {
    if (m->ntex > static_cast<int>(std::size(context->texture))) {
      throw Error("a model has " + std::to_string(m->ntex) + " textures; the renderer holds " +
                  std::to_string(std::size(context->texture)));
    }
    context->ntexture = m->ntex;
    for (int t = 0; t < m->ntex; ++t) {
      context->textureType[t] = m->tex_type[t];
      textures.Acquire(m, t, context);
    }
    context->baseMesh = context->rangeMesh = 0;
    mesh_lists->clear();
    for (int k = 0; k < m->nmesh; ++k) mesh_lists->push_back(meshes.Acquire(m, k));
  }

  void FreeModel(mjrContext* context, std::vector<unsigned int>* mesh_lists) {
    for (int t = 0; t < context->ntexture; ++t) textures.Release(context->texture[t]);
    context->ntexture = 0;
    for (unsigned int list : *mesh_lists) meshes.Release(list);
    mesh_lists->clear();
  }
};

namespace {

// llvmpipe hands each drawing to rasterizer threads (one per core unless LP_NUM_THREADS says
// otherwise). For images of 256 x 128 the hand-over costs more than the threads save (an
// observation: 5.3 ms drawn by the calling thread, 6-8 ms with two rasterizer threads, which
// also compete with the other benchmark workers for the two cores), so the context rasterizes on
// the thread that draws, unless the user chose otherwise. Mesa reads the variable when the first
// context is made.
void RasterizeOnTheCallingThread() { setenv("LP_NUM_THREADS", "0", /*overwrite=*/0); }

std::atomic<bool> gl_made{false};

// never destroyed: the process's end frees it, after no thread draws any more
Renderer::Gl& ProcessGl() {
  static Renderer::Gl* gl = [] {
    RasterizeOnTheCallingThread();
    gl_made = true;
    return new Renderer::Gl;
  }();
  if (!gl->context) throw Error("cannot create an OSMesa rendering context");
  return *gl;
}

// the process's GL context, current on this thread for this object's life
class GlTurn {
 public:
  explicit GlTurn(Renderer::Gl& gl) : lock_(gl.mutex) {
    current_ = OSMesaMakeCurrent(gl.context, gl.buffer.data(), GL_UNSIGNED_BYTE, 16, 16);
  }
  ~GlTurn() {
    // a context is current on one thread at a time: let go before the next thread takes it
    if (current_) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  }
  GlTurn(const GlTurn&) = delete;
  GlTurn& operator=(const GlTurn&) = delete;

  bool current() const { return current_; }
  void Check() const {
    if (!current_) throw Error("cannot make the OSMesa context current");
  }

 private:
  std::lock_guard<std::mutex> lock_;
  bool current_ = false;
};

}  // namespace

bool ProcessHasDrawn() { return gl_made; }

Renderer::Renderer(const mjModel* model, std::vector<uint8_t> geom_object, int width, int height)
    : model_(model),
      geom_object_(std::move(geom_object)),
      width_(width),
      height_(height),
      gl_(&ProcessGl()),
      pixels_(static_cast<size_t>(width) * height * kPixelBytes) {
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  for (int g = 0; g < mjNGROUP; ++g) option_.geomgroup[g] = g != kHiddenGroup;
  // the scene holds the model's geoms (no decorations are drawn), not MuJoCo's usual 2000
  mjv_makeScene(model_, &scene_, model_->ngeom);
  GlTurn turn(*gl_);
  turn.Check();
  context_ = gl_->SharedFor(model_);
  gl_->UploadModel(model_, &context_, &mesh_lists_);
  if (context_.offWidth < width_ || context_.offHeight < height_) {
    throw Error("offscreen buffer smaller than the requested image");
  }
}

Renderer::~Renderer() {
  {
    GlTurn turn(*gl_);
    if (turn.current()) gl_->FreeModel(&context_, &mesh_lists_);
  }
  mjv_freeScene(&scene_);
}

void Renderer::UpdateScene(const mjData* data, int camera_id) {
  camera_.type = mjCAMERA_FIXED;
  camera_.fixedcamid = camera_id;
  mjData* d = const_cast<mjData*>(data);
  int full = d->warning[mjWARN_VGEOMFULL].number;
  mjv_updateScene(model_, d, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  if (d->warning[mjWARN_VGEOMFULL].number > full) {
    throw Error("renderer: more geoms to draw than the model has");
  }
  // a mesh geom's dataid is twice its mesh id (plus one for the hull, never shown), and MuJoCo
  // draws list baseMesh + dataid: with a base of 0, the shared list itself
  for (int i = 0; i < scene_.ngeom; ++i) {
    mjvGeom& g = scene_.geoms[i];
    if (g.type == mjGEOM_MESH && g.dataid >= 0)
      g.dataid = static_cast<int>(mesh_lists_[g.dataid / 2]);
  }
}

namespace {

// The depth buffer (MuJoCo's offscreen GL_DEPTH24_STENCIL8) read as GL_UNSIGNED_INT_24_8, its own
// layout, which Mesa copies as it is, and turned here into the floats a GL_FLOAT read gives:
// Mesa converts each 24-bit value v to (float)(v * (1.0 / 0xffffff)), row by row, and that read
// cost more than the conversion of the values to metres after it. The test
// Depth.TheObservedDepthIsGlsOwnFloatDepth compares the two reads.
std::vector<float> UnitDepths(const std::vector<uint32_t>& depth_stencil) {
  constexpr double kScale = 1.0 / 0xffffff;
  std::vector<float> z(depth_stencil.size());
  for (size_t i = 0; i < z.size(); ++i) z[i] = static_cast<float>((depth_stencil[i] >> 8) * kScale);
  return z;
}

}  // namespace

void Renderer::Draw(bool segment, std::vector<uint32_t>* depth) {
  scene_.flags[mjRND_SEGMENT] = segment;
  scene_.flags[mjRND_IDCOLOR] = segment;
  scene_.flags[mjRND_SHADOW] = !segment;
  scene_.flags[mjRND_SKYBOX] = 0;
  mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  if (depth) depth->resize(static_cast<size_t>(width_) * height_);
  ReadPixels(depth);
}

void Renderer::ReadPixels(std::vector<uint32_t>* depth) {
  // RGBA, the offscreen buffer's own format: Mesa copies it as it is, where mjr_readPixels's RGB
  // went through a conversion that cost more than drawing a segmentation image
  glBindFramebuffer(GL_READ_FRAMEBUFFER, context_.offFBO);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, pixels_.data());
  if (depth) {
    glReadPixels(0, 0, width_, height_, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, depth->data());
  }
  mjr_restoreBuffer(&context_);
}

void Renderer::Render(const mjData* data, int camera_id, Image* rgb, cv::Mat* segmentation,
                      cv::Mat* depth) {
  // the scene is the same for both images, and needs no GL: made before this thread's GL turn
  UpdateScene(data, camera_id);
  GlTurn turn(*gl_);
  turn.Check();
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (rgb) {
    std::vector<uint32_t> buffer;
    Draw(false, depth ? &buffer : nullptr);
    if (depth) ToMetres(UnitDepths(buffer), depth);
    // RGBA to RGB, then the rows top-down (OpenGL's run bottom-up), by OpenCV's vector code: a
    // loop over the pixels here was 0.8% of the protocol's instructions
    cv::Mat rgba(height_, width_, CV_8UC4, pixels_.data());
    cv::cvtColor(rgba, *rgb, cv::COLOR_RGBA2RGB);
    cv::flip(*rgb, *rgb, 0);
  }
  if (segmentation) {
    Draw(true);
    segmentation->create(height_, width_, CV_8UC1);
    for (int r = 0; r < height_; ++r) {
      const uint8_t* src = Row(r);
      uint8_t* dst = segmentation->ptr<uint8_t>(r);
      for (int c = 0; c < width_; ++c, src += kPixelBytes) {
        // IDCOLOR paints each drawn geom with colour segid + 1 (0 is empty background)
        int segid = src[0] + (src[1] << 8) + (src[2] << 16) - 1;
        uint8_t id = 0;
        if (segid >= 0 && segid < scene_.ngeom && scene_.geoms[segid].objtype == mjOBJ_GEOM) {
          id = geom_object_[scene_.geoms[segid].objid];
        }
        dst[c] = id;
      }
    }
  }
}

const uint8_t* Renderer::Row(int r) const {
  // OpenGL rows run bottom-up
  return pixels_.data() + static_cast<size_t>(height_ - 1 - r) * width_ * kPixelBytes;
}

void Renderer::RenderDepth(const mjData* data, int camera_id, cv::Mat* depth) {
  UpdateScene(data, camera_id);
  GlTurn turn(*gl_);
  turn.Check();
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  scene_.flags[mjRND_SEGMENT] = 0;
  scene_.flags[mjRND_IDCOLOR] = 0;
  // shadows change no depth
  scene_.flags[mjRND_SHADOW] = 0;
  scene_.flags[mjRND_SKYBOX] = 0;
  mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  std::vector<float> buffer(static_cast<size_t>(width_) * height_);
  mjr_readPixels(nullptr, buffer.data(), viewport, &context_);
  ToMetres(buffer, depth);
}

void Renderer::ToMetres(const std::vector<float>& buffer, cv::Mat* depth) const {
  // the depth buffer holds OpenGL's perspective z in [0, 1]; the model's map sets znear and
  // zfar in metres (its extent is 1)
  const double n = model_->vis.map.znear * model_->stat.extent;
  const double f = model_->vis.map.zfar * model_->stat.extent;
  depth->create(height_, width_, CV_32FC1);
  for (int r = 0; r < height_; ++r) {
    // OpenGL rows run bottom-up
    const float* src = buffer.data() + static_cast<size_t>(height_ - 1 - r) * width_;
    float* dst = depth->ptr<float>(r);
    for (int c = 0; c < width_; ++c) {
      double ndc = 2.0 * src[c] - 1.0;
      dst[c] = static_cast<float>(2.0 * n * f / (f + n - ndc * (f - n)));
    }
  }
}

}  // namespace i2a::world
