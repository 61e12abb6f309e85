// Summaries of episode records: success rates by task and level, the average, and the median and
// 90th percentile of each timing stage, as DESIGN.md's summary.json contract lays out; beside
// them the same rates for each modality and the count of each failure reason.
//
//   Json s = bench::Summarize(records);   // records as results.jsonl holds them
//   s["by_modality"]["text"]["average"]   // null when there are no episodes
#pragma once

#include <vector>

#include "i2a/core/json.h"

namespace i2a::bench {

// {"episodes", "by_task": {TASK: {LEVEL: {"n","success_rate"}}}, "by_level": {LEVEL: rate},
//  "average", "timings_ms": {stage: {"median","p90"}},
//  "by_modality": {MODALITY: {"episodes", "by_task", "by_level", "average"}},
//  "failures": {REASON: count}}, rates in percent. "average" is over tasks, each averaged over
// its levels; it and the timings are null when there are no episodes.
Json Summarize(const std::vector<Json>& records);

// the value at quantile q (0..1) of the values, by linear interpolation; 0 when there are none
double Quantile(std::vector<double> values, double q);

}  // namespace i2a::bench
