// `i2a demo`: builds a small tabletop, renders both views, runs one pick-and-place into a
// container and writes the frames before and after; then runs one whole Instruct2Act episode
// with the defaults and prints its instruction, the program written, each action and the
// outcome.
#include <cstdio>

#include "i2a/agent/episode_runner.h"
#include "i2a/apps/commands.h"
#include "i2a/apps/output_file.h"
#include "i2a/assets/texture.h"
#include "i2a/core/image.h"
#include "i2a/core/timer.h"
#include "i2a/trace/recorder.h"
#include "i2a/world/world.h"

namespace i2a::apps {
namespace {

struct DemoOptions {
  std::string out = "out/demo";
  int scale = 1;
};

world::SceneSpec DemoScene() {
  world::SceneSpec scene;
  scene.objects.push_back({.name = "red block",
                           .kind = "block",
                           .shape = assets::MakeBox({0.07, 0.07, 0.07}),
                           .texture = "red",
                           .position = {0.42, -0.22, 0},
                           .yaw = 0.3});
  scene.objects.push_back({.name = "blue container",
                           .kind = "container",
                           .shape = assets::MakeContainer({0.16, 0.16, 0.05}, 0.004),
                           .texture = "blue",
                           .position = {0.6, 0.2, 0},
                           .fixed = true});
  scene.objects.push_back({.name = "yellow disc",
                           .kind = "round",
                           .shape = assets::MakeCylinder(0.08, 0.03),
                           .texture = "yellow",
                           .position = {0.35, 0.3, 0}});
  scene.objects.push_back({.name = "green block",
                           .kind = "shorter block",
                           .shape = assets::MakeBox({0.07, 0.07, 0.03}),
                           .texture = "green",
                           .position = {0.62, -0.3, 0},
                           .yaw = -0.5});
  return scene;
}

void WriteViews(const std::string& prefix, const world::Observation& obs) {
  WritePng(prefix + "_top.png", obs.top.rgb);
  WritePng(prefix + "_front.png", obs.front.rgb);
}

void RunDemo(const DemoOptions& o) {
  MakeFolder(o.out);
  // every texture is generated once per process, on first use
  Stopwatch catalogue_time;
  assets::FindTexture("red");
  double catalogue_ms = catalogue_time.ElapsedMs();
  Stopwatch build_time;
  world::World w(DemoScene(), {.scale = o.scale});
  double build_ms = build_time.ElapsedMs();
  WriteViews(o.out + "/before", w.Observe());

  // pick the red block at its centre, turn it by 45 degrees, drop it into the container
  world::ObjectState block = w.Object(1);
  world::ObjectState bin = w.Object(2);
  Stopwatch act_time;
  world::ActionResult r =
      w.Execute(world::Action::Simple({block.pose.position.x, block.pose.position.y}, 0,
                                      {bin.pose.position.x, bin.pose.position.y}, DegToRad(45)));
  double act_ms = act_time.ElapsedMs();
  WriteViews(o.out + "/after", w.Observe());

  world::ObjectState after = w.Object(1);
  std::printf("generated the texture catalogue in %.0f ms (once per process)\n", catalogue_ms);
  std::printf("built a %d-object world in %.1f ms\n", w.num_objects(), build_ms);
  std::printf("picked object %d ('%s') and placed it in %.1f ms (%d settle steps)\n", r.picked,
              r.picked ? w.scene().objects[r.picked - 1].name.c_str() : "nothing", act_ms,
              r.settle_steps);
  std::printf("it rests at (%.3f, %.3f, %.3f), %.3f m from the container centre\n",
              after.pose.position.x, after.pose.position.y, after.pose.position.z,
              std::hypot(after.pose.position.x - bin.pose.position.x,
                         after.pose.position.y - bin.pose.position.y));
  std::printf("wrote %s/{before,after}_{top,front}.png\n", o.out.c_str());
}

// one episode of the Instruct2Act loop with the defaults (offline writer, classic perception)
void RunInstruct2ActEpisode(const DemoOptions& o) {
  agent::EpisodeOptions e{.task = "visual_manipulation", .level = "L1", .seed = 0};
  e.world.scale = o.scale;
  e.observer = std::make_shared<trace::Recorder>(o.out + "/episode", trace::Keep::kAlways);
  agent::EpisodeRecord r = agent::RunEpisode(e);
  std::printf("\nInstruct2Act episode: %s %s seed %llu, planner %s\n", r.task.c_str(),
              r.level.c_str(), static_cast<unsigned long long>(r.seed), r.planner.c_str());
  std::printf("instruction: %s\n", r.instruction.c_str());
  std::printf("program written (attempt %d of %d):\n%s", r.attempts, e.attempts,
              r.program.value_or("(none)\n").c_str());
  for (const std::string& a : r.actions) std::printf("action: %s\n", a.c_str());
  std::printf(
      "outcome: %s in %d steps (%.0f ms: world %.0f, render %.0f, perception %.0f, "
      "planning %.1f, interpreter %.1f)\n",
      r.success ? "success" : ("failure: " + r.failure.value_or("")).c_str(), r.steps,
      r.timings.total, r.timings.world, r.timings.render, r.timings.perception, r.timings.planning,
      r.timings.interpreter);
  std::printf("wrote its trace %s/episode/index.html\n", o.out.c_str());
}

}  // namespace

Run AddDemoCommand(CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "demo", "render a scene, run one pick-and-place, then one whole Instruct2Act episode");
  cmd->add_option("--out", o->out, "output folder")->capture_default_str();
  cmd->add_option("--scale", o->scale, "image scale (128*scale x 256*scale)")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  return [o] {
    RunDemo(*o);
    RunInstruct2ActEpisode(*o);
  };
}

}  // namespace i2a::apps
