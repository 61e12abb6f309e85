// Offscreen rendering of a MuJoCo model on the CPU (OSMesa): RGB and object-id segmentation
// images of a named camera. Used by world::World; one renderer per model. Every renderer draws
// in the process's one GL context, one thread at a time, sharing its offscreen framebuffer,
// shadow map, textures and the display lists of meshes of the same triangles; renderers may be used
// from any thread. Processes draw at the same time: the bench's workers are processes, forked
// before the context exists (ProcessHasDrawn() says whether it does).
//
//   world::Renderer r(model, geom_object, 256, 128);
//   r.Render(data, camera_id, &rgb, &segmentation);
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <vector>

#include "i2a/core/image.h"

namespace i2a::world {

class Renderer {
 public:
  // `geom_object[g]` is the object id drawn for geom g (0 for the table and hidden geoms)
  Renderer(const mjModel* model, std::vector<uint8_t> geom_object, int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  struct Gl;

  // RGB image and object-id image (CV_8UC1) of camera `camera_id` for the state in `data`; with
  // `depth` (and `rgb`) also its depth image as RenderDepth gives it, read from the RGB pass's
  // depth buffer instead of a pass of its own
  void Render(const mjData* data, int camera_id, Image* rgb, cv::Mat* segmentation,
              cv::Mat* depth = nullptr);
  // the distance (metres, CV_32FC1) from camera `camera_id` along its axis to what each pixel
  // shows, for the state in `data`; the far plane where nothing is drawn
  void RenderDepth(const mjData* data, int camera_id, cv::Mat* depth);

 private:
  // the scene of camera `camera_id` for the state in `data`
  void UpdateScene(const mjData* data, int camera_id);
  // the scene drawn as RGB or as object ids, into pixels_, and its depth buffer (24-bit depth and
  // 8-bit stencil a value) into `depth` when given
  void Draw(bool segment, std::vector<uint32_t>* depth = nullptr);
  // the offscreen buffer's colour into pixels_, and its depth buffer into `depth` when given
  void ReadPixels(std::vector<uint32_t>* depth);
  // row r (top-down) of pixels_
  const uint8_t* Row(int r) const;
  // OpenGL's depth buffer (bottom-up rows, perspective z in [0, 1]) as metres along the axis
  void ToMetres(const std::vector<float>& buffer, cv::Mat* depth) const;

  const mjModel* model_;
  std::vector<uint8_t> geom_object_;
  int width_, height_;
  Gl* gl_;  // the process's context
  mjvScene scene_;
  mjvOption option_;
  mjvCamera camera_;
  mjrContext context_;                    // the shared objects plus this model's textures
  std::vector<unsigned int> mesh_lists_;  // the shared display list of each of the model's meshes
  static constexpr int kPixelBytes = 4;   // RGBA
  std::vector<uint8_t> pixels_;           // the last image read back, bottom-up rows
};

// true once this process has made its GL context (a fork made after it copies a context that
// the child cannot use)
bool ProcessHasDrawn();

}  // namespace i2a::world
