// The benchmark summary for people: DIR/summary.md, tables in the layout of the paper's Table 1
// (one row per level, one column per task, numbered as VIMA numbers them, and the average), and
// DIR/summary.png, the same rates as bars grouped by task, one bar per level.
//
//   std::string md = bench::SummaryMarkdown(summary);   // summary as Summarize returns it
//   WritePng("summary.png", bench::SummaryPlot(summary));
#pragma once

#include <string>

#include "i2a/core/image.h"
#include "i2a/core/json.h"

namespace i2a::bench {

std::string SummaryMarkdown(const Json& summary);
Image SummaryPlot(const Json& summary);

}  // namespace i2a::bench
