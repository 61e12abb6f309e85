// The benchmark summary for people: DIR/summary.md, a table in the layout of the paper's Table 1
// (a row per modality and level, a column per task, numbered as VIMA numbers them, and the
// average) with the paper's own rows beside ours (theirs measured on PyBullet, ours on this
// MuJoCo rebuild), the failure reasons with their counts and the timings; and DIR/summary.png,
// our rates as bars grouped by task, one bar per level.
//
//   std::string md = bench::SummaryMarkdown(summary);   // summary as Summarize returns it
//   bench::WriteSummaries(dir, summary);   // summary.json, summary.md and summary.png
#pragma once

#include <string>

#include "i2a/core/image.h"
#include "i2a/core/json.h"

namespace i2a::bench {

std::string SummaryMarkdown(const Json& summary);
Image SummaryPlot(const Json& summary);

// DIR/summary.json, DIR/summary.md and DIR/summary.png, each replaced whole
void WriteSummaries(const std::string& dir, const Json& summary);

}  // namespace i2a::bench
