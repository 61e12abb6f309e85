// `i2a render --task NAME [--level L] [--seed N] --out DIR`: the episode's top and front views,
// every prompt asset, and one overview picture with the prompt text.
// `i2a render --catalogue --out DIR`: contact sheets of every object kind and every texture.
#include <cstdio>
#include <fstream>
#include <opencv2/imgproc.hpp>

#include "i2a/apps/catalogue_sheets.h"
#include "i2a/apps/commands.h"
#include "i2a/apps/episode_options.h"
#include "i2a/apps/output_file.h"
#include "i2a/core/error.h"
#include "i2a/core/image.h"
#include "i2a/tasks/prompt_assets.h"
#include "i2a/tasks/task.h"

namespace i2a::apps {
namespace {

struct Options {
  std::string task, level = "L1", out;
  uint64_t seed = 0;
  int scale = 1;
  bool catalogue = false;
};

// object ids painted in distinct colours, for looking at segmentation
Image ColourIds(const cv::Mat& ids) {
  Image out(ids.size(), CV_8UC3, cv::Scalar(0, 0, 0));
  for (int r = 0; r < ids.rows; ++r) {
    for (int c = 0; c < ids.cols; ++c) {
      int id = ids.at<uint8_t>(r, c);
      if (id == 0) continue;
      // golden-angle hues keep neighbouring ids apart
      cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar((id * 47) % 180, 200, 255)), rgb;
      cv::cvtColor(hsv, rgb, cv::COLOR_HSV2RGB);
      out.at<cv::Vec3b>(r, c) = rgb.at<cv::Vec3b>(0, 0);
    }
  }
  return out;
}

Image Labelled(const Image& image, const std::string& label) {
  Image band(22, image.cols, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(band, label, {4, 16}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  return VConcat({band, image});
}

// the rows of `images`, each padded to the widest with black
Image Stack(const std::vector<Image>& rows) {
  int width = 0;
  for (const Image& r : rows) width = std::max(width, r.cols);
  std::vector<Image> padded;
  for (const Image& r : rows) {
    Image p(r.rows, width, CV_8UC3, cv::Scalar(0, 0, 0));
    r.copyTo(p(cv::Rect(0, 0, r.cols, r.rows)));
    padded.push_back(p);
  }
  return VConcat(padded, 4);
}

void RenderTask(const Options& o) {
  const tasks::Task& task = tasks::FindTask(o.task);
  tasks::EpisodeSpec spec = task.Sample(assets::ParseLevel(o.level), o.seed);
  MakeFolder(o.out);
  world::WorldOptions options{.scale = o.scale};
  world::World w(spec.scene, options);
  const world::Observation& obs = w.Observe();
  WritePng(o.out + "/top.png", obs.top.rgb);
  WritePng(o.out + "/front.png", obs.front.rgb);
  WritePng(o.out + "/top_segmentation.png", ColourIds(obs.top.segmentation));
  std::vector<Image> assets_row;
  for (const tasks::PromptImage& p : tasks::RenderPlaceholders(spec, options)) {
    WritePng(o.out + "/" + p.name + "_top.png", p.top.rgb);
    WritePng(o.out + "/" + p.name + "_front.png", p.front.rgb);
    WritePng(o.out + "/" + p.name + "_top_segmentation.png", ColourIds(p.top.segmentation));
    assets_row.push_back(Labelled(p.top.rgb, "{" + p.name + "} top"));
    assets_row.push_back(Labelled(p.front.rgb, "{" + p.name + "} front"));
  }
  std::ofstream prompt(o.out + "/prompt.txt");
  prompt << spec.prompt << "\n";
  if (!spec.language.empty()) prompt << spec.language << "\n";

  std::vector<Image> rows = {
      HConcat({Labelled(obs.top.rgb, "top"), Labelled(obs.front.rgb, "front")}, 4)};
  for (size_t i = 0; i < assets_row.size(); i += 2) {
    rows.push_back(HConcat({assets_row[i], assets_row[i + 1]}, 4));
  }
  Image overview = Stack(rows);
  Image title(26, overview.cols, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(title,
              spec.task + " " + o.level + " seed " + std::to_string(o.seed) + ": " + spec.prompt,
              {4, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  WritePng(o.out + "/overview.png", VConcat({title, overview}));
  std::printf("%s\nwrote %s/{top,front,overview}.png and %zu prompt assets\n", spec.prompt.c_str(),
              o.out.c_str(), spec.placeholders.size());
}

void RenderCatalogue(const Options& o) {
  MakeFolder(o.out);
  WritePng(o.out + "/objects.png", ObjectSheet());
  WritePng(o.out + "/textures.png", TextureBlockSheet());
  std::printf("wrote %s/objects.png and %s/textures.png\n", o.out.c_str(), o.out.c_str());
}

void Render(const Options& o) {
  if (o.catalogue == !o.task.empty()) {
    throw InputError("render needs exactly one of --task NAME or --catalogue");
  }
  if (o.catalogue) {
    RenderCatalogue(o);
  } else {
    RenderTask(o);
  }
}

}  // namespace

Run AddRenderCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "render", "write an episode's views and prompt assets, or the catalogue's contact sheets");
  CLI::Option* task = cmd->add_option("--task", o->task, "task name");
  CLI::Option* level = cmd->add_option("--level", o->level, "L1, L2, L3 or L4");
  level->capture_default_str();
  CLI::Option* seed = AddSeedOption(cmd, o->seed);
  cmd->add_option("--out", o->out, "output folder")->required();
  CLI::Option* scale = cmd->add_option("--scale", o->scale, "image scale");
  scale->check(CLI::Range(1, 8))->capture_default_str();
  // the sheets have their own framing: the episode options mean nothing to them
  cmd->add_flag("--catalogue", o->catalogue,
                "instead of a task: objects.png (every object kind) and textures.png (every "
                "texture on a block)")
      ->excludes(task)
      ->excludes(level)
      ->excludes(seed)
      ->excludes(scale);
  return [o] { Render(*o); };
}

}  // namespace i2a::apps
