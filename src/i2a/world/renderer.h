// Offscreen rendering of a MuJoCo model on the CPU (OSMesa): RGB and object-id segmentation
// images of a named camera. Used by world::World; one renderer per model. Renderers made on one
// thread share that thread's GL context, offscreen framebuffer and shadow map (each uploads only
// its model's textures and meshes), so worlds on different threads never share GL state; a
// renderer is used and freed on the thread that made it.
#pragma once

#include <memory>
#include <vector>

#include <mujoco/mujoco.h>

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

  // RGB image and object-id image (CV_8UC1) of camera `camera_id` for the state in `data`
  void Render(const mjData* data, int camera_id, Image* rgb, cv::Mat* segmentation);

 private:
  void MakeCurrent();
  void Draw(const mjData* data, int camera_id, bool segment);

  const mjModel* model_;
  std::vector<uint8_t> geom_object_;
  int width_, height_;
  Gl* gl_;  // the thread's context, owned by the thread
  mjvScene scene_;
  mjvOption option_;
  mjvCamera camera_;
  mjrContext context_;  // the thread's shared objects plus this model's textures and meshes
  std::vector<uint8_t> pixels_;
};

}  // namespace i2a::world
