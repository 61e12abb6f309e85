#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/core.hpp>
#include <sstream>

#include "i2a/bench/bench_runner.h"
#include "i2a/bench/summary.h"
#include "i2a/bench/summary_report.h"
#include "i2a/core/error.h"

namespace i2a::bench {
namespace {

std::string FreshDir(const std::string& name) {
  std::string dir = testing::TempDir() + "/bench_test_" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

std::vector<std::string> Lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// each record without its timings, keyed by (task, level, seed)
std::map<std::string, std::string> WithoutTimings(const std::string& path) {
  std::map<std::string, std::string> out;
  for (const std::string& line : Lines(path)) {
    Json r = ParseJson(line, path);
    r.erase("timings_ms");
    out[agent::EpisodeRecord::Key(r)] = r.dump();
  }
  return out;
}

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
  auto a = WithoutTimings(one + "/results.jsonl");
  auto b = WithoutTimings(two + "/results.jsonl");
  EXPECT_EQ(a.size(), 18u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(r1.summary["average"], 100.0);
  // the summaries for people beside summary.json
  EXPECT_EQ(Lines(one + "/summary.md").at(2),
            "| level | 01 visual_manipulation | 03 rotate | 05 rearrange_then_restore | average |");
  EXPECT_FALSE(ReadImage(one + "/summary.png").empty());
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

TEST(Bench, SummaryFollowsTheContract) {
  auto record = [](const char* task, const char* level, bool ok, double total) {
    agent::EpisodeRecord r;
    r.task = task;
    r.level = level;
    r.success = ok;
    r.timings.total = total;
    return r.ToJson();
  };
  Json s = Summarize({record("rotate", "L1", true, 1), record("rotate", "L1", false, 2),
                      record("rotate", "L2", true, 3), record("rearrange", "L1", true, 4)});
  EXPECT_EQ(s["episodes"], 4);
  EXPECT_EQ(s["by_task"]["rotate"]["L1"]["n"], 2);
  EXPECT_EQ(s["by_task"]["rotate"]["L1"]["success_rate"], 50.0);
  EXPECT_EQ(s["by_level"]["L1"], 100.0 * 2 / 3);
  // tasks weigh equally: rotate (50 + 100) / 2 = 75, rearrange 100
  EXPECT_EQ(s["average"], 87.5);
  EXPECT_EQ(s["timings_ms"]["total"]["median"], 2.5);

  // the table: tasks in VIMA's order with their numbers, a row per level, "-" where nothing ran
  std::vector<std::string> md;
  std::istringstream in(SummaryMarkdown(s));
  for (std::string line; std::getline(in, line);) md.push_back(line);
  ASSERT_GE(md.size(), 6u);
  EXPECT_EQ(md[2], "| level | 03 rotate | 04 rearrange | average |");
  EXPECT_EQ(md[4], "| L1 | 50.0 (n=2) | 100.0 (n=1) | 66.7 |");
  EXPECT_EQ(md[5], "| L2 | 100.0 (n=1) | - | 100.0 |");
  EXPECT_NE(SummaryMarkdown(s).find("4 episodes, average 87.5%."), std::string::npos);
  // the plot: bars in the first level's colour (RGB 0, 114, 178) for L1's two tasks
  Image plot = SummaryPlot(s);
  cv::Mat l1;
  cv::inRange(plot, cv::Scalar(0, 114, 178), cv::Scalar(0, 114, 178), l1);
  EXPECT_GT(cv::countNonZero(l1), 0);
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

}  // namespace
}  // namespace i2a::bench
