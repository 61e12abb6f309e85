#include "i2a/world/renderer.h"

#include <GL/osmesa.h>

#include <cstring>
#include <map>
#include <thread>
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

// the model's textures and meshes, in the model's order, uploaded into `context`'s GL names
void UploadModelAssets(const mjModel* m, mjrContext* context) {
  if (m->ntex > static_cast<int>(std::size(context->texture))) {
    throw Error("a model has " + std::to_string(m->ntex) + " textures; the renderer holds " +
                std::to_string(std::size(context->texture)));
  }
  context->ntexture = m->ntex;
  if (m->ntex > 0) glGenTextures(m->ntex, context->texture);
  for (int t = 0; t < m->ntex; ++t) {
    context->textureType[t] = m->tex_type[t];
    mjr_uploadTexture(m, context, t);
  }
  // two lists per mesh: the mesh and its convex hull
  context->rangeMesh = 2 * m->nmesh;
  context->baseMesh = m->nmesh > 0 ? glGenLists(context->rangeMesh) : 0;
  for (int k = 0; k < m->nmesh; ++k) mjr_uploadMesh(m, context, k);
}

void FreeModelAssets(mjrContext* context) {
  if (context->ntexture > 0) glDeleteTextures(context->ntexture, context->texture);
  if (context->rangeMesh > 0) glDeleteLists(context->baseMesh, context->rangeMesh);
  context->ntexture = 0;
  context->rangeMesh = 0;
}

}  // namespace

// One OSMesa context per thread, shared by every renderer made on it: llvmpipe compiles its
// shaders again for each new context, which cost more than the rest of a world's first image.
// The context's default framebuffer is a tiny dummy; drawing goes to MuJoCo's offscreen
// framebuffer.
//
// What mjr_makeContext makes that does not depend on the model's objects (the offscreen
// framebuffer, the 2048 x 2048 shadow map, fonts, the built-in shapes, the table plane) is made
// once per thread and image size, and shared by every renderer of that size; each renderer
// uploads only its model's textures and meshes. A shadow map per world cost a 16 MB allocation
// cleared page by page, most of the time to a world's first image.
struct Renderer::Gl {
  OSMesaContext context = nullptr;
  std::vector<uint8_t> buffer = std::vector<uint8_t>(16 * 16 * 4);
  std::thread::id thread = std::this_thread::get_id();

  struct Shared {
    mjrContext context;
    std::vector<mjtNum> plane_sizes;  // of the model the shared objects were made from
  };
  std::map<std::pair<int, int>, Shared> shared;  // by offscreen width and height

  Gl() : context(OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr)) {}
  ~Gl() {
    if (!context) return;
    if (MakeCurrent()) {
      for (auto& [size, s] : shared) mjr_freeContext(&s.context);
    }
    OSMesaDestroyContext(context);
  }
  bool MakeCurrent() { return OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, 16, 16); }

  // the shared objects for `m`'s image size, made from `m` (without its textures and meshes) the
  // first time
  const mjrContext& SharedFor(const mjModel* m) {
    auto key = std::make_pair(m->vis.global.offwidth, m->vis.global.offheight);
    auto it = shared.find(key);
    if (it == shared.end()) {
      it = shared.emplace(key, Shared{}).first;
      mjr_defaultContext(&it->second.context);
      mjr_makeContext(m, &it->second.context, mjFONTSCALE_50);
      FreeModelAssets(&it->second.context);
      it->second.plane_sizes = PlaneSizes(m);
    }
    const Shared& s = it->second;
    // every tabletop model has the same table plane and quality settings; anything else would
    // draw with another model's plane or shadow map
    if (PlaneSizes(m) != s.plane_sizes || m->vis.quality.shadowsize != s.context.shadowSize ||
        m->nhfield > 0 || m->nskin > 0) {
      throw Error(
          "renderer: a model differs from the tabletop in its planes, shadow map, "
          "height fields or skins");
    }
    return s.context;
  }
};

namespace {

Renderer::Gl& ThreadGl() {
  thread_local Renderer::Gl gl;
  if (!gl.context) throw Error("cannot create an OSMesa rendering context");
  return gl;
}

}  // namespace

Renderer::Renderer(const mjModel* model, std::vector<uint8_t> geom_object, int width, int height)
    : model_(model),
      geom_object_(std::move(geom_object)),
      width_(width),
      height_(height),
      gl_(&ThreadGl()),
      pixels_(static_cast<size_t>(width) * height * 3) {
  MakeCurrent();
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  for (int g = 0; g < mjNGROUP; ++g) option_.geomgroup[g] = g != kHiddenGroup;
  mjv_makeScene(model_, &scene_, 2000);
  context_ = gl_->SharedFor(model_);
  UploadModelAssets(model_, &context_);
  if (context_.offWidth < width_ || context_.offHeight < height_) {
    throw Error("offscreen buffer smaller than the requested image");
  }
}

Renderer::~Renderer() {
  // the GL objects belong to the thread's context; a renderer is freed on its own thread
  if (std::this_thread::get_id() == gl_->thread && gl_->MakeCurrent()) {
    FreeModelAssets(&context_);
  }
  mjv_freeScene(&scene_);
}

void Renderer::MakeCurrent() {
  if (std::this_thread::get_id() != gl_->thread) {
    throw Error("a world renders only on the thread that made its first image");
  }
  if (!gl_->MakeCurrent()) throw Error("cannot make the OSMesa context current");
}

void Renderer::Draw(const mjData* data, int camera_id, bool segment) {
  camera_.type = mjCAMERA_FIXED;
  camera_.fixedcamid = camera_id;
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, nullptr, &camera_, mjCAT_ALL,
                  &scene_);
  scene_.flags[mjRND_SEGMENT] = segment;
  scene_.flags[mjRND_IDCOLOR] = segment;
  scene_.flags[mjRND_SHADOW] = !segment;
  scene_.flags[mjRND_SKYBOX] = 0;
  mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  mjr_readPixels(pixels_.data(), nullptr, viewport, &context_);
}

void Renderer::Render(const mjData* data, int camera_id, Image* rgb, cv::Mat* segmentation) {
  MakeCurrent();
  // other renderers share the context: draw into this one's framebuffer
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  size_t row_bytes = static_cast<size_t>(width_) * 3;
  if (rgb) {
    Draw(data, camera_id, false);
    rgb->create(height_, width_, CV_8UC3);
    // OpenGL rows run bottom-up
    for (int r = 0; r < height_; ++r) {
      std::memcpy(rgb->ptr(r), pixels_.data() + (height_ - 1 - r) * row_bytes, row_bytes);
    }
  }
  if (segmentation) {
    Draw(data, camera_id, true);
    segmentation->create(height_, width_, CV_8UC1);
    for (int r = 0; r < height_; ++r) {
      const uint8_t* src = pixels_.data() + (height_ - 1 - r) * row_bytes;
      uint8_t* dst = segmentation->ptr<uint8_t>(r);
      for (int c = 0; c < width_; ++c) {
        // IDCOLOR paints each drawn geom with colour segid + 1 (0 is empty background)
        int segid = src[3 * c] + (src[3 * c + 1] << 8) + (src[3 * c + 2] << 16) - 1;
        uint8_t id = 0;
        if (segid >= 0 && segid < scene_.ngeom && scene_.geoms[segid].objtype == mjOBJ_GEOM) {
          id = geom_object_[scene_.geoms[segid].objid];
        }
        dst[c] = id;
      }
    }
  }
}

}  // namespace i2a::world
