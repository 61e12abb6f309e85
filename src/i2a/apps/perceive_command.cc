// `i2a perceive`: segmentation and retrieval measured against the ground truth over many
// episodes (bench/perceive.h), written as JSON with a table on stdout.
#include <cstdio>
#include <fstream>
#include <sstream>

#include "i2a/apps/commands.h"
#include "i2a/apps/episode_options.h"
#include "i2a/apps/output_file.h"
#include "i2a/bench/bench_runner.h"
#include "i2a/bench/perceive.h"
#include "i2a/tasks/task.h"

namespace i2a::apps {
namespace {

struct Options {
  bench::PerceiveOptions perceive;
  GridOptions grid;
  std::string json;
};

// "99.5" or "-" for a rate with nothing to count
std::string Cell(const Json& v, const char* format) {
  if (v.is_null()) return "-";
  char text[32];
  std::snprintf(text, sizeof(text), format, v.get<double>());
  return text;
}

void PrintRow(const std::string& name, const Json& counts) {
  const Json& s = counts["segmentation"];
  const Json& r = counts["retrieval"];
  std::printf("%-28s %7s %9s %8s %6s %6s %6s\n", name.c_str(), Cell(s["recall"], "%.1f").c_str(),
              Cell(s["precision"], "%.1f").c_str(), Cell(s["mean_iou"], "%.3f").c_str(),
              Cell(r["text_top1"], "%.1f").c_str(), Cell(r["image_top1"], "%.1f").c_str(),
              Cell(r["scene_match"], "%.1f").c_str());
}

void RunPerceiveCommand(Options& o) {
  bench::PerceiveOptions& p = o.perceive;
  p.tasks = o.grid.TaskList();
  p.levels = o.grid.LevelList();
  p.tasks_named = o.grid.TasksNamed();
  p.seeds = o.grid.SeedList();
  if (!p.pictures_dir.empty()) MakeFolder(p.pictures_dir);
  std::ofstream out = OpenOutput(o.json);
  Json report = bench::RunPerceive(p);
  WriteJson(out, o.json, report);
  std::printf("%-28s %7s %9s %8s %6s %6s %6s\n", "task / level", "recall", "precision", "mean IoU",
              "text", "image", "scene");
  for (const auto& [task, levels] : report["per_task"].items()) {
    for (const auto& [level, counts] : levels.items()) PrintRow(task + " " + level, counts);
  }
  for (const auto& [level, counts] : report["per_level"].items()) PrintRow("all " + level, counts);
  PrintRow("all", report);
  const Json& t = report["timings_ms"];
  std::printf(
      "median ms: segmentation %.2f, retrieval %.2f per query, observation %.2f; "
      "wrote %s\n",
      t["segmentation"]["median"].get<double>(), t["retrieval"]["median"].get<double>(),
      t["observation"]["median"].get<double>(), o.json.c_str());
}

}  // namespace

Run AddPerceiveCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("perceive", "measure segmentation and retrieval against the ground truth");
  AddGridOptions(cmd, o->grid);
  bench::PerceiveOptions& p = o->perceive;
  AddPerceptionOptions(cmd, p.segmenter, p.retriever, p.processing, p.models);
  cmd->add_option("--jobs", o->perceive.jobs, "parallel workers")->capture_default_str();
  cmd->add_option("--scale", o->perceive.scale, "image scale (128*scale x 256*scale)")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  cmd->add_option("--json", o->json, "report file")->required();
  cmd->add_flag("--after-actions", o->perceive.after_actions,
                "also score segmentation after each oracle action (objects inside bases)");
  cmd->add_option("--pictures", o->perceive.pictures_dir,
                  "folder for one picture per episode with a failure (view, truth, masks)");
  return [o] { RunPerceiveCommand(*o); };
}

}  // namespace i2a::apps
