#include <cstdio>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "i2a/core/error.h"
#include "i2a/core/image.h"
#include "i2a/world/world.h"

using namespace i2a;

int main(int argc, char** argv) {
  CLI::App app{"instruct2act"};
  app.require_subcommand(1);
  std::string out = "out/demo";
  auto* demo = app.add_subcommand("demo", "render a scene and run one pick-and-place");
  demo->add_option("--out", out, "output folder");
  CLI11_PARSE(app, argc, argv);
  try {
    std::filesystem::create_directories(out);
    world::SceneSpec scene;
    scene.objects.push_back({.name = "box", .kind = "block", .shape = assets::MakeBox({0.07, 0.07, 0.07}), .texture = "red", .position = {0.45, -0.2, 0}, .yaw = 0.3});
    scene.objects.push_back({.name = "bin", .kind = "container", .shape = assets::MakeContainer({0.16, 0.16, 0.05}, 0.004), .texture = "blue", .position = {0.6, 0.2, 0}, .fixed = true});
    scene.objects.push_back({.name = "can", .kind = "round", .shape = assets::MakeCylinder(0.08, 0.03), .texture = "yellow", .position = {0.35, 0.3, 0}});
    world::WorldOptions wo; wo.scale = 4; world::World w(scene, wo);
    auto obs = w.Observe();
    WritePng(out + "/top_before.png", obs.top.rgb);
    WritePng(out + "/front_before.png", obs.front.rgb);
    auto r = w.Execute(world::Action::Simple({0.45, -0.2}, 0, {0.6, 0.2}, 0.5));
    std::printf("picked %d steps %d settled %d\n", r.picked, r.settle_steps, r.settled);
    auto s = w.Object(1);
    std::printf("box at %.4f %.4f %.4f yaw %.3f\n", s.pose.position.x, s.pose.position.y, s.pose.position.z, s.yaw);
    obs = w.Observe();
    WritePng(out + "/top_after.png", obs.top.rgb);
    WritePng(out + "/front_after.png", obs.front.rgb);
    cv::Mat seg; obs.top.segmentation.convertTo(seg, CV_8U, 80);
    WritePng(out + "/seg_after.png", seg);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
