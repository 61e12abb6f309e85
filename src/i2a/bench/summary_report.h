// The benchmark summary for people: DIR/summary.md, a table in the layout of the paper's Table 1
// (a row per modality and level, a column per task, numbered as VIMA numbers them, and the
// average) with the paper's own rows beside ours (theirs measured on PyBullet, ours on this
// MuJoCo rebuild), the failure reasons with their counts and the timings; and DIR/summary.png,
// our rates as bars grouped by task, one bar per level. Failed episodes' trace pages, when the
// bench kept them (--trace-failures), are linked by failure reason.
//
//   std::string md = bench::SummaryMarkdown(summary);   // summary as Summarize returns it
//   bench::WriteSummaries(dir, summary);   // summary.json, summary.md and summary.png
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "i2a/core/image.h"
#include "i2a/core/json.h"

namespace i2a::bench {

// the trace page of a failed episode (i2a bench --trace-failures) and why the episode failed
struct TraceLink {
  std::string reason;
  std::string path;  // relative to the bench folder
};

// where a bench keeps an episode's trace page, relative to its folder:
// traces/TASK_LEVEL_SEED_MODALITY/index.html
std::string TracePage(const std::string& task, const std::string& level, uint64_t seed,
                      const std::string& modality);
// the trace pages under DIR of the failed episodes among `records`
std::vector<TraceLink> FindTraces(const std::string& dir, const std::vector<Json>& records);

// with a section linking `traces`, grouped by the kind of failure reason, when there are any
std::string SummaryMarkdown(const Json& summary, const std::vector<TraceLink>& traces = {});
Image SummaryPlot(const Json& summary);

// DIR/summary.json, DIR/summary.md and DIR/summary.png, each replaced whole
void WriteSummaries(const std::string& dir, const Json& summary,
                    const std::vector<TraceLink>& traces = {});

}  // namespace i2a::bench
