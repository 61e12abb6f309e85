#include "i2a/bench/perceive.h"

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <thread>

#include "i2a/bench/summary.h"
#include "i2a/core/error.h"
#include "i2a/core/timer.h"
#include "i2a/perception/hungarian.h"
#include "i2a/perception/overlay.h"
#include "i2a/perception/retriever.h"
#include "i2a/tasks/episode.h"
#include "i2a/tasks/prompt_assets.h"
#include "i2a/tasks/sampling.h"
#include "i2a/tasks/task.h"

namespace i2a::bench {
namespace {

using perception::Crop;
using perception::Frame;

// a predicted mask matches a ground-truth object at this IoU or more
constexpr double kMatchIoU = 0.5;

double Percent(int hits, int n) { return 100.0 * hits / n; }

Json RateOrNull(int hits, int n) { return n ? Json(Percent(hits, n)) : Json(nullptr); }

// a rendered view with its ground truth and the description of every object as labels
Frame MakeFrame(const world::View& view, const world::SceneSpec& scene) {
  Frame f{.rgb = view.rgb, .truth = view.segmentation, .labels = {""}};
  for (const world::ObjectSpec& o : scene.objects) f.labels.push_back(tasks::Describe(o));
  return f;
}

// the workspace as the robot sees it: the top view with its depth image
Frame WorkspaceFrame(world::World& world, const world::SceneSpec& scene) {
  Frame f = MakeFrame(world.Observe(world::ViewName::kTop), scene);
  f.depth = world.ObserveTopDepth();
  return f;
}

// the id of the object called `name` in the scene, 0 when there is none
int IdByName(const world::SceneSpec& scene, const std::string& name) {
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].name == name) return world::ObjectId(i);
  }
  return 0;
}

std::string Label(const Frame& frame, int id) {
  return id > 0 && id < static_cast<int>(frame.labels.size()) ? "'" + frame.labels[id] + "'"
                                                              : "nothing";
}

class Evaluator {
 public:
  Evaluator(const PerceiveOptions& o, const perception::Segmenter& segmenter,
            const perception::Retriever& retriever, PerceiveEpisode& e)
      : o_(o), segmenter_(segmenter), retriever_(retriever), e_(e) {}

  void Run() {
    const tasks::Task& task = tasks::FindTask(e_.task);
    tasks::EpisodeSpec spec = task.Sample(assets::ParseLevel(e_.level), e_.seed);
    world::WorldOptions world_options;
    world_options.scale = o_.scale;
    tasks::Episode episode(spec, world_options);
    Frame top = WorkspaceFrame(episode.world(), spec.scene);
    Stopwatch segment;
    std::vector<Mask> masks = segmenter_.Segment(top, o_.processing);
    e_.segmentation_ms = segment.ElapsedMs();
    ScoreSegmentation(top, masks, "");
    std::vector<Crop> crops = perception::MakeCrops(top, masks);
    std::vector<tasks::PromptImage> images = tasks::RenderPlaceholders(spec, world_options);
    RunQueries(spec, images, top, crops);
    Picture(top, masks, "");
    if (o_.after_actions) ScoreAfterActions(episode);
  }

  // the top view after each oracle action, segmented and scored
  void ScoreAfterActions(tasks::Episode& episode) {
    for (int action = 1; !episode.status().done; ++action) {
      std::optional<world::Action> a = episode.OracleAction();
      if (!a) break;
      episode.Act(*a);
      Frame top = WorkspaceFrame(episode.world(), episode.spec().scene);
      std::vector<Mask> masks = segmenter_.Segment(top, o_.processing);
      std::string when = "after action " + std::to_string(action);
      ScoreSegmentation(top, masks, when + ": ");
      Picture(top, masks, "_action" + std::to_string(action));
    }
  }

 private:
  void RunQueries(const tasks::EpisodeSpec& spec, const std::vector<tasks::PromptImage>& images,
                  const Frame& top, const std::vector<Crop>& crops) {
    for (size_t i = 0; i < spec.placeholders.size(); ++i) {
      const tasks::Placeholder& p = spec.placeholders[i];
      Frame asset = MakeFrame(images[i].top, p.scene);
      if (p.type == tasks::Placeholder::Type::kObject) {
        int target = IdByName(spec.scene, p.scene.objects.at(0).name);
        // an example image (novel_adj's demos) shows an object the workspace does not hold
        if (target) QueryObject(p, asset, top, crops, target);
      } else {
        MatchScene(p, asset, spec.scene, top, crops);
      }
    }
  }

  // the picture of a view when something failed since the last one
  void Picture(const Frame& top, const std::vector<Mask>& masks, const std::string& suffix) {
    if (o_.pictures_dir.empty() || e_.failures.size() == pictured_) return;
    pictured_ = e_.failures.size();
    constexpr int kZoom = 3;
    Image picture = HConcat({perception::PaintMasks(top.rgb, {}, kZoom),
                             perception::PaintMasks(top.rgb, perception::TruthMasks(top), kZoom),
                             perception::PaintMasks(top.rgb, masks, kZoom)},
                            4);
    WritePng(o_.pictures_dir + "/" + e_.task + "_" + e_.level + "_" + std::to_string(e_.seed) +
                 suffix + ".png",
             picture);
  }

  void Fail(const std::string& what) { e_.failures.push_back(what); }

  // `when` prefixes the failure notes ("" for the first view)
  void ScoreSegmentation(const Frame& top, const std::vector<Mask>& masks,
                         const std::string& when) {
    std::vector<Mask> truth = perception::TruthMasks(top);
    PerceiveCounts& c = e_.counts;
    c.objects += static_cast<int>(truth.size());
    c.masks += static_cast<int>(masks.size());
    std::vector<std::vector<double>> iou(truth.size(), std::vector<double>(masks.size()));
    for (size_t t = 0; t < truth.size(); ++t) {
      for (size_t m = 0; m < masks.size(); ++m) iou[t][m] = MaskIoU(truth[t], masks[m]);
    }
    std::vector<double> best(truth.size(), 0);
    std::vector<bool> used(masks.size(), false);
    if (!masks.empty()) {
      auto [rows, cols] = perception::MatchMaxScore(iou);
      for (size_t k = 0; k < rows.size(); ++k) {
        double v = iou[rows[k]][cols[k]];
        if (v < kMatchIoU) continue;
        best[rows[k]] = v;
        used[cols[k]] = true;
        c.matched++;
        c.iou_sum += v;
      }
    }
    for (size_t t = 0; t < truth.size(); ++t) {
      if (best[t] > 0) continue;
      double closest = 0;
      for (double v : iou[t]) closest = std::max(closest, v);
      char note[64];
      std::snprintf(note, sizeof(note), " (best IoU %.2f)", closest);
      Fail(when + "segmentation: missed " + Label(top, perception::MajorityTruth(top, truth[t])) +
           note);
    }
    for (size_t m = 0; m < masks.size(); ++m) {
      if (used[m]) continue;
      Fail(when + "segmentation: extra mask of " + std::to_string(cv::countNonZero(masks[m])) +
           " px on " + Label(top, perception::MajorityTruth(top, masks[m])));
    }
  }

  // the query crop of an object asset: its largest mask, or nothing
  std::optional<Crop> AssetCrop(const tasks::Placeholder& p, const Frame& asset) {
    std::vector<Mask> masks = segmenter_.Segment(asset, o_.processing);
    if (masks.empty()) return std::nullopt;
    size_t largest = 0;
    for (size_t i = 1; i < masks.size(); ++i) {
      if (cv::countNonZero(masks[i]) > cv::countNonZero(masks[largest])) largest = i;
    }
    return perception::MakeCrops(asset, {masks[largest]})[0];
  }

  // whether the retrieval picks object `target`; notes what it picked otherwise
  bool Hit(const std::vector<Crop>& crops, const perception::Query& query, int target,
           const Frame& top, const std::string& what) {
    Stopwatch t;
    try {
      int i = perception::Retrieve(retriever_, crops, query, {});
      e_.retrieval_ms.push_back(t.ElapsedMs());
      if (crops[i].truth_id == target) return true;
      Fail(what + ": picked " + Label(top, crops[i].truth_id) + " for " + Label(top, target));
    } catch (const perception::NoMatch& ex) {
      e_.retrieval_ms.push_back(t.ElapsedMs());
      Fail(what + ": no match for " + Label(top, target) + ": " + ex.what());
    }
    return false;
  }

  void QueryObject(const tasks::Placeholder& p, const Frame& asset, const Frame& top,
                   const std::vector<Crop>& crops, int target) {
    PerceiveCounts& c = e_.counts;
    c.image_queries++;
    c.text_queries++;
    std::optional<Crop> query = AssetCrop(p, asset);
    if (!query) {
      Fail("image " + p.name + ": nothing segmented in the asset");
    } else {
      c.image_hits += Hit(crops, perception::Query::Image(*query), target, top, "image " + p.name);
    }
    c.text_hits += Hit(crops, perception::Query::Text(p.description), target, top,
                       "text '" + p.description + "'");
  }

  void MatchScene(const tasks::Placeholder& p, const Frame& scene_frame,
                  const world::SceneSpec& workspace, const Frame& top,
                  const std::vector<Crop>& crops) {
    std::vector<Crop> scene =
        perception::MakeCrops(scene_frame, segmenter_.Segment(scene_frame, o_.processing));
    std::map<int, int> match;  // scene crop -> workspace crop
    Stopwatch t;
    if (!scene.empty() && !crops.empty()) {
      auto [rows, cols] = perception::MatchMaxScore(retriever_.Similarity(scene, crops));
      for (size_t k = 0; k < rows.size(); ++k) match[rows[k]] = cols[k];
    }
    e_.retrieval_ms.push_back(t.ElapsedMs());
    for (size_t j = 0; j < p.scene.objects.size(); ++j) {
      int target = IdByName(workspace, p.scene.objects[j].name);
      if (!target) continue;  // a scene distractor: not in the workspace
      e_.counts.scene_objects++;
      int scene_id = world::ObjectId(j), got = 0;
      for (size_t s = 0; s < scene.size(); ++s) {
        if (scene[s].truth_id == scene_id && match.count(static_cast<int>(s))) {
          got = crops[match[static_cast<int>(s)]].truth_id;
        }
      }
      if (got == target) {
        e_.counts.scene_hits++;
      } else {
        Fail("scene: " + Label(top, target) + " matched to " + Label(top, got));
      }
    }
  }

  const PerceiveOptions& o_;
  const perception::Segmenter& segmenter_;
  const perception::Retriever& retriever_;
  PerceiveEpisode& e_;
  size_t pictured_ = 0;  // failures shown in pictures so far
};

Json Timing(const std::vector<double>& ms) {
  return {{"median", Quantile(ms, 0.5)}, {"p90", Quantile(ms, 0.9)}};
}

// the model files the backends read, and where they run
Json ModelSettings(const PerceiveOptions& o) {
  perception::ModelFiles f = perception::UsedModelFiles(o.segmenter, o.retriever, o.models);
  return {{"sam_encoder", f.sam_encoder},
          {"sam_decoder", f.sam_decoder},
          {"clip_model", f.clip_model},
          {"clip_vocab", f.clip_vocab},
          {"device", f.device}};
}

void Validate(const PerceiveOptions& o) {
  if (o.jobs < 1 || o.jobs > 256) {
    throw InputError("--jobs must be from 1 to 256, got " + std::to_string(o.jobs));
  }
  if (o.tasks.empty() || o.levels.empty() || o.seeds.empty()) {
    throw InputError("perceive needs at least one task, level and seed");
  }
  if (!o.pictures_dir.empty() && !std::filesystem::is_directory(o.pictures_dir)) {
    throw InputError("--pictures: '" + o.pictures_dir + "' is not a folder");
  }
  perception::MakeSegmenter(o.segmenter, o.models);
  perception::MakeRetriever(o.retriever, o.models);
  if (std::string note = tasks::CheckGridPairs(o.tasks, o.levels, o.tasks_named); !note.empty()) {
    std::cerr << note << "\n";
  }
}

}  // namespace

void PerceiveCounts::Add(const PerceiveCounts& o) {
  objects += o.objects;
  masks += o.masks;
  matched += o.matched;
  iou_sum += o.iou_sum;
  text_queries += o.text_queries;
  text_hits += o.text_hits;
  image_queries += o.image_queries;
  image_hits += o.image_hits;
  scene_objects += o.scene_objects;
  scene_hits += o.scene_hits;
}

Json PerceiveCounts::ToJson() const {
  return {{"segmentation",
           {{"recall", RateOrNull(matched, objects)},
            {"precision", RateOrNull(matched, masks)},
            {"mean_iou", objects ? Json(iou_sum / objects) : Json(nullptr)},
            {"objects", objects},
            {"masks", masks}}},
          {"retrieval",
           {{"text_top1", RateOrNull(text_hits, text_queries)},
            {"image_top1", RateOrNull(image_hits, image_queries)},
            {"scene_match", RateOrNull(scene_hits, scene_objects)},
            {"text_queries", text_queries},
            {"image_queries", image_queries},
            {"scene_objects", scene_objects}}}};
}

PerceiveEpisode EvaluateEpisode(const PerceiveOptions& options,
                                const perception::Segmenter& segmenter,
                                const perception::Retriever& retriever, const std::string& task,
                                const std::string& level, uint64_t seed) {
  PerceiveEpisode e{.task = task, .level = level, .seed = seed};
  Evaluator(options, segmenter, retriever, e).Run();
  return e;
}

Json RunPerceive(const PerceiveOptions& o) {
  Validate(o);
  std::unique_ptr<perception::Segmenter> segmenter =
      perception::MakeSegmenter(o.segmenter, o.models);
  std::unique_ptr<perception::Retriever> retriever =
      perception::MakeRetriever(o.retriever, o.models);
  std::vector<PerceiveEpisode> episodes;
  for (const std::string& task : o.tasks) {
    for (const std::string& level : o.levels) {
      if (!tasks::DefinesPair(task, level)) continue;
      for (uint64_t seed : o.seeds)
        episodes.push_back({.task = task, .level = level, .seed = seed});
    }
  }
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < episodes.size(); i = next++) {
      PerceiveEpisode& e = episodes[i];
      e = EvaluateEpisode(o, *segmenter, *retriever, e.task, e.level, e.seed);
    }
  };
  std::vector<std::thread> workers;
  for (int j = 0; j < o.jobs; ++j) workers.emplace_back(worker);
  for (std::thread& t : workers) t.join();

  PerceiveCounts all;
  std::map<std::string, PerceiveCounts> by_level;
  std::map<std::string, std::map<std::string, PerceiveCounts>> by_task;
  std::vector<double> segmentation_ms, retrieval_ms, observation_ms;
  Json failures = Json::array();
  for (const PerceiveEpisode& e : episodes) {
    all.Add(e.counts);
    by_level[e.level].Add(e.counts);
    by_task[e.task][e.level].Add(e.counts);
    segmentation_ms.push_back(e.segmentation_ms);
    double observation = e.segmentation_ms;
    for (double ms : e.retrieval_ms) {
      retrieval_ms.push_back(ms);
      observation += ms;
    }
    observation_ms.push_back(observation);
    for (const std::string& f : e.failures) {
      if (static_cast<int>(failures.size()) >= o.max_failures) break;
      failures.push_back(e.task + " " + e.level + " seed " + std::to_string(e.seed) + ": " + f);
    }
  }
  Json report = all.ToJson();
  // tasks and levels in the order asked for
  Json per_task = Json::object(), per_level = Json::object();
  for (const std::string& task : o.tasks) {
    for (const std::string& level : o.levels) {
      if (tasks::DefinesPair(task, level)) per_task[task][level] = by_task[task][level].ToJson();
    }
  }
  for (const std::string& level : o.levels) per_level[level] = by_level[level].ToJson();
  report["per_task"] = per_task;
  report["timings_ms"] = {{"segmentation", Timing(segmentation_ms)},
                          {"retrieval", Timing(retrieval_ms)},
                          {"observation", Timing(observation_ms)}};
  report["per_level"] = per_level;
  report["settings"] = {{"segmenter", o.segmenter},
                        {"retriever", o.retriever},
                        {"models", ModelSettings(o)},
                        {"preprocess", o.processing.preprocess},
                        {"postprocess", o.processing.postprocess},
                        {"after_actions", o.after_actions},
                        {"episodes", episodes.size()},
                        {"scale", o.scale}};
  report["failures"] = failures;
  return report;
}

}  // namespace i2a::bench
