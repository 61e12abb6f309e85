#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/core.hpp>
#include <sstream>

#include "i2a/bench/bench_runner.h"
#include "i2a/bench/merge.h"
#include "i2a/bench/summary.h"
#include "i2a/bench/summary_report.h"
#include "i2a/bench/workers.h"
#include "i2a/core/error.h"
#include "i2a/world/world.h"

namespace i2a::bench {
namespace {

std::string FreshDir(const std::string& name) {
  std::string dir = testing::TempDir() + "/bench_test_" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

Json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return ParseJson(std::string(std::istreambuf_iterator<char>(in), {}), path);
}

std::vector<std::string> Lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// each record without its timings, keyed by its episode
std::map<std::string, std::string> RecordsOf(const std::string& path) {
  std::map<std::string, std::string> out;
  for (const std::string& line : Lines(path)) {
    Json r = ParseJson(line, path);
    out[agent::EpisodeRecord::Key(r)] = WithoutTimings(r).dump();
  }
  return out;
}

std::string ResultsPathOf(const BenchOptions& b) { return b.out + "/results.jsonl"; }

BenchOptions Oracle(const std::string& out, int jobs) {
  BenchOptions b;
  b.tasks = {"visual_manipulation", "rotate", "rearrange_then_restore"};
  b.levels = {"L1", "L3"};
  b.seeds = {0, 1, 2};
  b.jobs = jobs;
  b.out = out;
  b.episode.planner = "oracle";
  return b;
}

TEST(Bench, SameResultsWhateverTheJobs) {
  std::string one = FreshDir("jobs1"), two = FreshDir("jobs2");
  BenchReport r1 = RunBench(Oracle(one, 1));
  BenchReport r2 = RunBench(Oracle(two, 2));
  EXPECT_EQ(r1.ran, 18);
  EXPECT_EQ(r2.ran, 18);
  auto a = RecordsOf(one + "/results.jsonl");
  auto b = RecordsOf(two + "/results.jsonl");
  EXPECT_EQ(a.size(), 18u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(r1.summary["average"], 100.0);
  // the summaries for people beside summary.json
  EXPECT_EQ(Lines(one + "/summary.md").at(4),
            "| run | modality | level | 01 visual_manipulation | 03 rotate | "
            "05 rearrange_then_restore | average |");
  EXPECT_FALSE(ReadImage(one + "/summary.png").empty());
}

// a process that has drawn cannot fork workers that draw: its workers are threads instead, and
// the records are the same as the processes'
TEST(Bench, AProcessThatHasDrawnRunsItsWorkersAsThreadsWithTheSameRecords) {
  std::string processes = FreshDir("processes"), threads = FreshDir("threads");
  ASSERT_TRUE(WorkersAreProcesses());
  RunBench(Oracle(processes, 2));
  world::SceneSpec scene;
  scene.objects.push_back({.name = "box",
                           .kind = "block",
                           .shape = assets::MakeBox({0.05, 0.05, 0.05}),
                           .texture = "red",
                           .position = {0.5, 0, 0}});
  world::World(scene).Observe();
  ASSERT_FALSE(WorkersAreProcesses());
  BenchReport r = RunBench(Oracle(threads, 2));
  EXPECT_EQ(r.ran, 18);
  EXPECT_EQ(RecordsOf(ResultsPathOf(Oracle(threads, 2))),
            RecordsOf(ResultsPathOf(Oracle(processes, 2))));
}

TEST(Bench, RerunSkipsWhatIsDoneAndResumesATornFile) {
  std::string dir = FreshDir("resume");
  RunBench(Oracle(dir, 2));
  // a killed run leaves its last line half written
  std::string path = dir + "/results.jsonl";
  std::vector<std::string> lines = Lines(path);
  {
    std::ofstream out(path, std::ios::trunc);
    for (size_t i = 0; i + 1 < lines.size(); ++i) out << lines[i] << "\n";
    out << lines.back().substr(0, lines.back().size() / 2);
  }
  BenchReport again = RunBench(Oracle(dir, 2));
  EXPECT_EQ(again.ran, 1);
  EXPECT_EQ(again.skipped, 17);
  EXPECT_EQ(Lines(path).size(), 18u);
  EXPECT_EQ(again.summary["episodes"], 18);
}

TEST(Bench, ShardsSplitTheGrid) {
  std::string dir = FreshDir("shards");
  BenchOptions b = Oracle(dir, 1);
  b.shard_count = 4;
  for (int i = 0; i < 4; ++i) {
    b.shard_index = i;
    RunBench(b);
  }
  EXPECT_EQ(Lines(dir + "/results.jsonl").size(), 18u);
}

Json Record(const char* task, const char* level, bool ok, double total,
            const char* modality = "multi", const char* failure = "task: wrong container") {
  agent::EpisodeRecord r;
  r.task = task;
  r.level = level;
  r.modality = modality;
  r.success = ok;
  if (!ok) r.failure = failure;
  r.timings.total = total;
  return r.ToJson();
}

std::vector<std::string> MarkdownLines(const Json& summary) {
  std::vector<std::string> md;
  std::istringstream in(SummaryMarkdown(summary));
  for (std::string line; std::getline(in, line);) md.push_back(line);
  return md;
}

bool Has(const std::vector<std::string>& lines, const std::string& line) {
  return std::find(lines.begin(), lines.end(), line) != lines.end();
}

TEST(Bench, SummaryFollowsTheContract) {
  Json s = Summarize({Record("rotate", "L1", true, 1), Record("rotate", "L1", false, 2),
                      Record("rotate", "L2", true, 3), Record("rearrange", "L1", true, 4)});
  std::vector<std::string> keys;
  for (const auto& [k, v] : s.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"episodes", "by_task", "by_level", "average",
                                            "timings_ms", "by_modality", "failures"}));
  EXPECT_EQ(s["episodes"], 4);
  EXPECT_EQ(s["by_task"]["rotate"]["L1"]["n"], 2);
  EXPECT_EQ(s["by_task"]["rotate"]["L1"]["success_rate"], 50.0);
  EXPECT_EQ(s["by_level"]["L1"], 100.0 * 2 / 3);
  // tasks weigh equally: rotate (50 + 100) / 2 = 75, rearrange 100
  EXPECT_EQ(s["average"], 87.5);
  EXPECT_EQ(s["timings_ms"]["total"]["median"], 2.5);
  EXPECT_EQ(s["by_modality"]["multi"]["average"], 87.5);
  EXPECT_EQ(s["failures"], (Json{{"task: wrong container", 1}}));

  // the table: tasks in VIMA's order with their numbers, a row per level, "-" where nothing ran,
  // a row's average the mean over its tasks; then the paper's rows for the same tasks
  std::vector<std::string> md = MarkdownLines(s);
  ASSERT_GE(md.size(), 8u);
  EXPECT_EQ(md[4], "| run | modality | level | 03 rotate | 04 rearrange | average |");
  EXPECT_EQ(md[6], "| ours (MuJoCo) | multimodal | L1 | 50.0 (n=2) | 100.0 (n=1) | 75.0 |");
  EXPECT_EQ(md[7], "| ours (MuJoCo) | multimodal | L2 | 100.0 (n=1) | - | 100.0 |");
  EXPECT_EQ(md[8], "| VIMA-20M, paper (PyBullet) | multimodal | L1 | 100.0 | 99.5 | 99.8 |");
  EXPECT_TRUE(Has(md, "| Instruct2Act, paper (PyBullet) | pure language | L1 | 94.6 | - | - |"));
  EXPECT_TRUE(Has(md,
                  "| Instruct2Act, paper (PyBullet) | pointing + language | L1 | 98.0 | - "
                  "| - |"));
  EXPECT_NE(md[2].find("measured by their authors on PyBullet"), std::string::npos);
  EXPECT_TRUE(Has(md,
                  "4 episodes, average 87.5% (each task averaged over its levels, then over "
                  "tasks)."));
  EXPECT_TRUE(Has(md, "| reason | episodes |"));
  EXPECT_TRUE(Has(md, "| task: wrong container | 1 |"));
  EXPECT_TRUE(Has(md, "| total | 2.5 | 3.7 |"));
  // the plot: bars in the first level's colour (RGB 0, 114, 178) for L1's two tasks
  Image plot = SummaryPlot(s);
  cv::Mat l1;
  cv::inRange(plot, cv::Scalar(0, 114, 178), cv::Scalar(0, 114, 178), l1);
  EXPECT_GT(cv::countNonZero(l1), 0);
}

TEST(Bench, SummarySplitsModalitiesAndCountsFailureReasons) {
  Json s = Summarize(
      {Record("visual_manipulation", "L1", true, 1),
       Record("visual_manipulation", "L1", false, 1, "text", "llm: timeout"),
       Record("visual_manipulation", "L1", false, 1, "text", "llm: timeout"),
       Record("visual_manipulation", "L1", false, 1, "pointing",
              "script: line 7: ValueError: no object matches 'the red a|b'"),
       Record("visual_manipulation", "L1", false, 1, "pointing",
              "script: line 7: ValueError: no object matches 'the blue heart'"),
       Record("visual_manipulation", "L1", false, 1, "pointing",
              "script: line 9: ValueError: no object matches 'the blue heart'"),
       Record("visual_manipulation", "L1", false, 1, "pointing", "llm: HTTP 500 | retried")});
  EXPECT_EQ(s["by_modality"]["text"]["by_task"]["visual_manipulation"]["L1"]["success_rate"], 0.0);
  EXPECT_EQ(s["by_modality"]["multi"]["episodes"], 1);
  EXPECT_EQ(s["failures"]["llm: timeout"], 2);
  EXPECT_EQ(s["failures"]["script: line 7: ValueError: no object matches 'the blue heart'"], 1);
  std::vector<std::string> md = MarkdownLines(s);
  // ours in the paper's order of modalities, each beside the paper's row of that modality
  EXPECT_EQ(md[6], "| ours (MuJoCo) | multimodal | L1 | 100.0 (n=1) | 100.0 |");
  EXPECT_EQ(md[7], "| ours (MuJoCo) | pure language | L1 | 0.0 (n=2) | 0.0 |");
  EXPECT_EQ(md[8], "| ours (MuJoCo) | pointing + language | L1 | 0.0 (n=4) | 0.0 |");
  EXPECT_TRUE(Has(md, "| Instruct2Act, paper (PyBullet) | pure language | L1 | 86.7 | 86.7 |"));
  // kinds of reasons, most frequent first: quoted text elided, line numbers kept, pipes escaped
  auto row = [&](const std::string& line) { return std::find(md.begin(), md.end(), line); };
  auto line_7 = row("| script: line 7: ValueError: no object matches '...' | 2 |");
  auto timeout = row("| llm: timeout | 2 |");
  auto line_9 = row("| script: line 9: ValueError: no object matches '...' | 1 |");
  auto http = row("| llm: HTTP 500 \\| retried | 1 |");
  for (auto it : {line_7, timeout, line_9, http}) ASSERT_NE(it, md.end());
  EXPECT_LT(timeout, line_7);  // equal counts: in the order of their text
  EXPECT_LT(line_7, http);
  EXPECT_LT(http, line_9);
}

TEST(Bench, ASummaryOfNoEpisodesGivesNoRate) {
  Json s = Summarize({});
  EXPECT_EQ(s["episodes"], 0);
  EXPECT_TRUE(s["average"].is_null());
  EXPECT_TRUE(s["timings_ms"]["total"]["median"].is_null());
  EXPECT_EQ(SummaryMarkdown(s), "# Success rate (%)\n\nNo episodes.\n");
  EXPECT_FALSE(SummaryPlot(s).empty());
}

TEST(Bench, BadArgumentsAreRefused) {
  EXPECT_EQ(ParseSeeds("0,3-5"), (std::vector<uint64_t>{0, 3, 4, 5}));
  EXPECT_THROW(ParseSeeds("a"), InputError);
  EXPECT_THROW(ParseSeeds("5-3"), InputError);
  EXPECT_EQ(ParseShard("1/4"), (std::pair<int, int>{1, 4}));
  EXPECT_THROW(ParseShard("4/4"), InputError);
  EXPECT_THROW(ParseShard("x"), InputError);
  BenchOptions b = Oracle(FreshDir("bad"), 1);
  b.episode.planner = "nonesuch";
  EXPECT_THROW(RunBench(b), InputError);
  b = Oracle(FreshDir("bad2"), 0);
  EXPECT_THROW(RunBench(b), InputError);
}

TEST(Bench, AnEpisodeThatCannotRunIsRecordedWithItsReason) {
  std::string dir = FreshDir("text");
  BenchOptions b = Oracle(dir, 1);
  b.tasks = {"rearrange"};  // no pure-language prompt
  b.levels = {"L1"};
  b.seeds = {0};
  b.episode.modality = "text";
  RunBench(b);
  Json r = ParseJson(Lines(dir + "/results.jsonl").at(0), "results");
  EXPECT_FALSE(r["success"].get<bool>());
  EXPECT_NE(r["failure"].get<std::string>().find("no pure-language prompt"), std::string::npos);
}

// RunBench refuses `b` with an InputError that mentions `mention`, and runs nothing
void ExpectRefused(const BenchOptions& b, const std::string& mention) {
  SCOPED_TRACE(mention);
  size_t before = Lines(ResultsPathOf(b)).size();
  try {
    RunBench(b);
    ADD_FAILURE() << "not refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(mention), std::string::npos) << e.what();
  }
  EXPECT_EQ(Lines(ResultsPathOf(b)).size(), before);
}

TEST(Bench, ARerunWithOtherOptionsIsRefusedBeforeAnyEpisode) {
  std::string dir = FreshDir("config");
  BenchOptions b = Oracle(dir, 1);
  b.seeds = {0};
  RunBench(b);
  Json config = ReadJson(dir + "/config.json");
  EXPECT_EQ(config["planner"], "oracle");
  EXPECT_EQ(config["modality"], "multi");
  EXPECT_EQ(config["segmenter"], "classic");
  // more seeds into the same folder: the same configuration, resumed
  b.seeds = {0, 1};
  EXPECT_EQ(RunBench(b).ran, 6);

  auto with = [&](auto change) {
    BenchOptions other = b;
    change(other.episode);
    return other;
  };
  using E = agent::EpisodeOptions;
  ExpectRefused(with([](E& e) { e.planner = "offline"; }),
                "planner \"oracle\" in its config.json, \"offline\" in this run");
  ExpectRefused(with([](E& e) { e.modality = "text"; }), "modality");
  ExpectRefused(with([](E& e) { e.segmenter = "oracle"; }), "segmenter");
  ExpectRefused(with([](E& e) { e.retriever = "oracle"; }), "retriever");
  ExpectRefused(with([](E& e) { e.processing.postprocess = false; }), "no-postprocess");
  ExpectRefused(with([](E& e) { e.prompt_style = "api"; }), "prompt-style");
  ExpectRefused(with([](E& e) { e.prompt_examples = "all"; }), "prompt-examples");
  ExpectRefused(with([](E& e) { e.attempts = 2; }), "attempts");
  ExpectRefused(with([](E& e) { e.verify = false; }), "no-verify");
  ExpectRefused(with([](E& e) { e.instruction = "Put the {dragged_obj} in the {base_obj}."; }),
                "instruction");

  // a folder of an older run, without config.json: its records tell the planner and modality
  std::filesystem::remove(dir + "/config.json");
  ExpectRefused(with([](E& e) { e.planner = "offline"; }), "planner \"oracle\"");
  EXPECT_EQ(RunBench(b).skipped, 12);
  EXPECT_TRUE(std::filesystem::exists(dir + "/config.json"));  // written again
}

TEST(Bench, AProgramFileIsPartOfTheConfiguration) {
  std::string dir = FreshDir("program");
  std::string program = dir + "_program.py";
  std::ofstream(program) << "def main():\n    return {}\n";
  BenchOptions b = Oracle(dir, 1);
  b.tasks = {"rotate"};
  b.levels = {"L1"};
  b.seeds = {0};
  b.episode.program_file = program;
  RunBench(b);
  EXPECT_EQ(ReadJson(dir + "/config.json")["planner"], "program");
  // the same path with another text
  std::ofstream(program) << "def main():\n    return None\n";
  ExpectRefused(b, "program-text");
  // a program file that cannot be read is refused before any episode
  b.episode.program_file = dir + "_missing.py";
  b.out = FreshDir("program_missing");
  ExpectRefused(b, "cannot read program file");
}

TEST(Bench, AnOutFolderThatCannotBeMadeIsRefused) {
  std::string file = FreshDir("out_file");
  std::ofstream(file) << "not a folder";
  BenchOptions b = Oracle(file + "/run", 1);
  EXPECT_THROW(RunBench(b), InputError);
  b.seeds = {};
  b.out = FreshDir("no_seeds");
  ExpectRefused(b, "the grid is empty");
}

TEST(Bench, ProgressCountsEveryEpisodeInTurn) {
  BenchOptions b = Oracle(FreshDir("progress"), 2);
  std::vector<ProgressCounts> seen;
  b.on_progress = [&](const ProgressCounts& c) { seen.push_back(c); };
  RunBench(b);
  ASSERT_EQ(seen.size(), 19u);  // before the first episode, then after each
  for (size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].done, static_cast<int>(i));
    EXPECT_EQ(seen[i].total, 18);
    EXPECT_EQ(seen[i].succeeded, static_cast<int>(i));  // the oracle succeeds
  }
}

TEST(Bench, ASeedGivenTwiceRunsOnce) {
  BenchOptions b = Oracle(FreshDir("twice"), 1);
  b.seeds = {0, 1, 0};
  EXPECT_EQ(RunBench(b).ran, 12);
}

}  // namespace
}  // namespace i2a::bench
