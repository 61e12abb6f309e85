#include "i2a/bench/summary.h"

#include <algorithm>
#include <map>

#include "i2a/agent/episode_record.h"

namespace i2a::bench {
namespace {

struct Rate {
  int n = 0, ok = 0;
  double Percent() const { return n ? 100.0 * ok / n : 0.0; }
};

}  // namespace

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  double pos = q * (v.size() - 1);
  size_t lo = static_cast<size_t>(pos);
  size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (pos - lo);
}

Json Summarize(const std::vector<Json>& records) {
  std::map<std::string, std::map<std::string, Rate>> by_task;
  std::map<std::string, Rate> by_level;
  std::map<std::string, std::vector<double>> timings;
  for (const Json& r : records) {
    std::string task = r.at("task"), level = r.at("level");
    bool ok = r.at("success").get<bool>();
    for (Rate* rate : {&by_task[task][level], &by_level[level]}) {
      rate->n++;
      rate->ok += ok;
    }
    for (const char* stage : agent::kTimingStages) {
      timings[stage].push_back(r.at("timings_ms").at(stage).get<double>());
    }
  }
  Json s = Json::object();
  s["episodes"] = records.size();
  s["by_task"] = Json::object();
  // the average is over tasks, each task averaged over its levels, as the paper's tables are
  double task_sum = 0;
  for (const auto& [task, levels] : by_task) {
    double level_sum = 0;
    for (const auto& [level, rate] : levels) {
      s["by_task"][task][level] = {{"n", rate.n}, {"success_rate", rate.Percent()}};
      level_sum += rate.Percent();
    }
    task_sum += level_sum / levels.size();
  }
  s["by_level"] = Json::object();
  for (const auto& [level, rate] : by_level) s["by_level"][level] = rate.Percent();
  s["average"] = by_task.empty() ? 0.0 : task_sum / by_task.size();
  s["timings_ms"] = Json::object();
  for (const char* stage : agent::kTimingStages) {
    s["timings_ms"][stage] = {{"median", Quantile(timings[stage], 0.5)},
                              {"p90", Quantile(timings[stage], 0.9)}};
  }
  return s;
}

}  // namespace i2a::bench
