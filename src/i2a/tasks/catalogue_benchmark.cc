// Benchmarks of worlds made of catalogue objects (many convex mesh parts each, unlike the boxes
// of world_benchmark.cc): building the model, and building it plus its first observation.
#include <benchmark/benchmark.h>

#include "i2a/tasks/sampling.h"
#include "i2a/world/world.h"

namespace i2a::tasks {
namespace {

// eight kinds with many parts, apart from one another on the table
world::SceneSpec EightCatalogueObjects() {
  struct Placed {
    const char* kind;
    const char* texture;
    Vec3 position;
    double yaw;
    bool fixed;
  };
  // the pan's handle points along +x from its body at the -y end; the rest are 0.16 m or more
  // apart
  const Placed placed[] = {
      {"pan", "wooden", {0.5, -0.38, 0}, 0, true},
      {"bowl", "blue", {0.38, -0.1, 0}, 0, true},
      {"letter G", "red", {0.64, -0.12, 0}, 0.4, false},
      {"ring", "green and blue polka dot", {0.62, 0.05, 0}, 0, false},
      {"flower", "tiger", {0.36, 0.14, 0}, 1.0, false},
      {"star", "red and yellow stripe", {0.62, 0.22, 0}, 2.0, false},
      {"heart", "purple swirl", {0.36, 0.33, 0}, 3.0, false},
      {"L-shaped block", "granite", {0.62, 0.39, 0}, 0.7, false},
  };
  world::SceneSpec scene;
  for (const Placed& p : placed) {
    scene.objects.push_back(MakeObject(p.kind, p.kind, p.texture, p.position, p.yaw, p.fixed));
  }
  return scene;
}

void BM_BuildWorld8CatalogueObjects(benchmark::State& state) {
  world::SceneSpec scene = EightCatalogueObjects();
  world::World warm(scene);  // the texture catalogue is built once per process, not per world
  for (auto _ : state) {
    world::World w(scene);
    benchmark::DoNotOptimize(w.num_objects());
  }
}
BENCHMARK(BM_BuildWorld8CatalogueObjects)->Unit(benchmark::kMillisecond);

// what an episode pays before its first image: the model plus the GL context and uploads
void BM_BuildWorld8CatalogueObjectsAndFirstObservation(benchmark::State& state) {
  world::SceneSpec scene = EightCatalogueObjects();
  world::World warm(scene);
  for (auto _ : state) {
    world::World w(scene);
    benchmark::DoNotOptimize(w.Observe().top.rgb.data);
  }
}
BENCHMARK(BM_BuildWorld8CatalogueObjectsAndFirstObservation)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace i2a::tasks
