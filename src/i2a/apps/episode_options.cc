#include "i2a/apps/episode_options.h"

#include <sstream>

#include "i2a/assets/partitions.h"
#include "i2a/bench/bench_runner.h"

namespace i2a::apps {

void AddEpisodeOptions(CLI::App* cmd, agent::EpisodeOptions& o) {
  cmd->add_option("--modality", o.modality, "multi, text or pointing")->capture_default_str();
  cmd->add_option("--planner", o.planner, "oracle (or --program FILE)")->capture_default_str();
  cmd->add_option("--instruction", o.instruction,
                  "replaces the task's instruction; its {placeholders} name the task's assets");
  cmd->add_option("--program", o.program_file, "run this program file (planner 'program')");
  cmd->add_option("--segmenter", o.segmenter, "segmentation backend")->capture_default_str();
  cmd->add_option("--retriever", o.retriever, "retrieval backend")->capture_default_str();
  cmd->add_flag("--no-preprocess{false}", o.processing.preprocess,
                "skip image pre-processing (shadow removal)");
  cmd->add_flag("--no-postprocess{false}", o.processing.postprocess,
                "skip mask post-processing (size filter, opening, NMS)");
  cmd->add_option("--trace", o.trace_dir, "folder for the episode's images");
  cmd->add_option("--scale", o.world.scale, "image scale (128*scale x 256*scale)")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
}

void AddSingleEpisodeOptions(CLI::App* cmd, agent::EpisodeOptions& o) {
  cmd->add_option("--task", o.task, "task name (see i2a tasks)")->required();
  cmd->add_option("--level", o.level, "L1, L2, L3 or L4")->capture_default_str();
  cmd->add_option("--seed", o.seed, "episode seed")->capture_default_str();
}

std::vector<std::string> ParseLevelList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    assets::ParseLevel(item);
    out.push_back(item);
  }
  return out;
}

std::vector<uint64_t> SeedList(const std::string& seeds, int episodes) {
  if (!seeds.empty()) return bench::ParseSeeds(seeds);
  std::vector<uint64_t> out;
  for (int i = 0; i < episodes; ++i) out.push_back(static_cast<uint64_t>(i));
  return out;
}

}  // namespace i2a::apps
