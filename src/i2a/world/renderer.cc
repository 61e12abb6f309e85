#include "i2a/world/renderer.h"

#include <GL/osmesa.h>

#include <cstring>
#include <thread>

#include "i2a/core/error.h"
#include "i2a/world/model_builder.h"

namespace i2a::world {

// One OSMesa context per thread, shared by every renderer made on it: llvmpipe compiles its
// shaders again for each new context, which cost more than the rest of a world's first image.
// Drawing goes to each renderer's own offscreen framebuffer (MuJoCo's, sized by the model's
// offwidth/offheight), so the context's default framebuffer is a tiny dummy.
struct Renderer::Gl {
  OSMesaContext context = nullptr;
  std::vector<uint8_t> buffer = std::vector<uint8_t>(16 * 16 * 4);
  std::thread::id thread = std::this_thread::get_id();
  Gl() : context(OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr)) {}
  ~Gl() {
    if (context) OSMesaDestroyContext(context);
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
  mjr_defaultContext(&context_);
  for (int g = 0; g < mjNGROUP; ++g) option_.geomgroup[g] = g != kHiddenGroup;
  mjv_makeScene(model_, &scene_, 2000);
  mjr_makeContext(model_, &context_, mjFONTSCALE_50);
  if (context_.offWidth < width_ || context_.offHeight < height_) {
    throw Error("offscreen buffer smaller than the requested image");
  }
}

Renderer::~Renderer() {
  // the GL objects belong to the thread's context; a renderer is freed on its own thread
  if (std::this_thread::get_id() == gl_->thread) {
    MakeCurrent();
    mjr_freeContext(&context_);
  }
  mjv_freeScene(&scene_);
}

void Renderer::MakeCurrent() {
  if (std::this_thread::get_id() != gl_->thread) {
    throw Error("a world renders only on the thread that made its first image");
  }
  if (!OSMesaMakeCurrent(gl_->context, gl_->buffer.data(), GL_UNSIGNED_BYTE, 16, 16)) {
    throw Error("cannot make the OSMesa context current");
  }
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
