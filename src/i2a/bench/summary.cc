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

// {"episodes", "by_task", "by_level", "average"} of the records
Json Rates(const std::vector<const Json*>& records) {
  std::map<std::string, std::map<std::string, Rate>> by_task;
  std::map<std::string, Rate> by_level;
  for (const Json* r : records) {
    std::string task = r->at("task"), level = r->at("level");
    bool ok = r->at("success").get<bool>();
    for (Rate* rate : {&by_task[task][level], &by_level[level]}) {
      rate->n++;
      rate->ok += ok;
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
  s["average"] = by_task.empty() ? Json() : Json(task_sum / by_task.size());
  return s;
}

Json Timings(const std::vector<Json>& records) {
  Json timings = Json::object();
  for (const char* stage : agent::kTimingStages) {
    std::vector<double> ms;
    for (const Json& r : records) ms.push_back(r.at("timings_ms").at(stage).get<double>());
    timings[stage] = records.empty()
                         ? Json{{"median", nullptr}, {"p90", nullptr}}
                         : Json{{"median", Quantile(ms, 0.5)}, {"p90", Quantile(ms, 0.9)}};
  }
  return timings;
}

// how many episodes failed for each reason, the reason as the record gives it
Json Failures(const std::vector<Json>& records) {
  std::map<std::string, int> counts;
  for (const Json& r : records) {
    if (r.at("success").get<bool>()) continue;
    const Json& failure = r.at("failure");
    counts[failure.is_string() ? failure.get<std::string>() : "unknown"]++;
  }
  Json out = Json::object();
  for (const auto& [reason, n] : counts) out[reason] = n;
  return out;
}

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
  std::vector<const Json*> all;
  std::map<std::string, std::vector<const Json*>> by_modality;
  for (const Json& r : records) {
    all.push_back(&r);
    by_modality[r.at("modality").get<std::string>()].push_back(&r);
  }
  Json s = Rates(all);
  s["timings_ms"] = Timings(records);
  s["by_modality"] = Json::object();
  for (const auto& [modality, subset] : by_modality) s["by_modality"][modality] = Rates(subset);
  s["failures"] = Failures(records);
  return s;
}

}  // namespace i2a::bench
