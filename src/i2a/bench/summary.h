// Summaries of episode records: success rates by task and level, the average, and the median and
// 90th percentile of each timing stage, as DESIGN.md's summary.json contract lays out.
#pragma once

#include <vector>

#include "i2a/core/json.h"

namespace i2a::bench {

// {"episodes", "by_task": {TASK: {LEVEL: {"n","success_rate"}}}, "by_level": {LEVEL: rate},
//  "average", "timings_ms": {stage: {"median","p90"}}}, rates in percent
Json Summarize(const std::vector<Json>& records);

// the value at quantile q (0..1) of the values, by linear interpolation; 0 when there are none
double Quantile(std::vector<double> values, double q);

}  // namespace i2a::bench
