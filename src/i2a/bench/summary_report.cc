#include "i2a/bench/summary_report.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <set>
#include <vector>

#include "i2a/tasks/task.h"

namespace i2a::bench {
namespace {

// VIMA's two-digit number of a task ("01"), "?" for a name the registry does not know
std::string TaskNumber(const std::string& name) {
  std::vector<std::string> known = tasks::TaskNames();
  if (std::find(known.begin(), known.end(), name) == known.end()) return "?";
  char number[8];
  std::snprintf(number, sizeof(number), "%02d", tasks::FindTask(name).info().number);
  return number;
}

std::string TaskHeading(const std::string& name) { return TaskNumber(name) + " " + name; }

// the summary's tasks in VIMA's order (names the registry does not know last)
std::vector<std::string> Tasks(const Json& summary) {
  std::vector<std::string> out;
  for (const std::string& name : tasks::TaskNames()) {
    if (summary["by_task"].contains(name)) out.push_back(name);
  }
  for (const auto& [name, cells] : summary["by_task"].items()) {
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  return out;
}

// "99.5", or "-" for a rate with nothing to count
std::string Rate(const Json& rate) {
  if (!rate.is_number()) return "-";
  char text[16];
  std::snprintf(text, sizeof(text), "%.1f", rate.get<double>());
  return text;
}

// the levels the summary holds, in order
std::vector<std::string> Levels(const Json& summary) {
  std::set<std::string> levels;
  for (const auto& [task, by_level] : summary["by_task"].items()) {
    for (const auto& [level, cell] : by_level.items()) levels.insert(level);
  }
  return {levels.begin(), levels.end()};
}

}  // namespace

std::string SummaryMarkdown(const Json& summary) {
  std::vector<std::string> levels = Levels(summary), names = Tasks(summary);
  std::string md = "# Success rate (%)\n\n| level |";
  for (const std::string& task : names) md += " " + TaskHeading(task) + " |";
  md += " average |\n|---|";
  for (size_t i = 0; i <= names.size(); ++i) md += "---|";
  md += "\n";
  for (const std::string& level : levels) {
    md += "| " + level + " |";
    for (const std::string& task : names) {
      const Json& cells = summary["by_task"][task];
      md += cells.contains(level)
                ? " " + Rate(cells[level]["success_rate"]) +
                      " (n=" + std::to_string(cells[level]["n"].get<int>()) + ") |"
                : " - |";
    }
    md += " " + Rate(summary["by_level"].value(level, Json())) + " |\n";
  }
  md += "\n" + std::to_string(summary["episodes"].get<int>()) + " episodes, average " +
        Rate(summary["average"]) + "%.\n\n";
  md += "# Timings (ms)\n\n| stage | median | p90 |\n|---|---|---|\n";
  for (const auto& [stage, t] : summary["timings_ms"].items()) {
    md += "| " + stage + " | " + Rate(t["median"]) + " | " + Rate(t["p90"]) + " |\n";
  }
  return md;
}

Image SummaryPlot(const Json& summary) {
  // one bar per level in each task's group; colours per level
  constexpr std::array<std::array<uint8_t, 3>, 4> kLevelColours{
      {{0, 114, 178}, {230, 159, 0}, {0, 158, 115}, {204, 121, 167}}};
  constexpr int kBar = 22, kGap = 30, kLeft = 60, kTop = 50, kChart = 300, kBottom = 70;
  std::vector<std::string> levels = Levels(summary), names = Tasks(summary);
  int group = static_cast<int>(levels.size()) * kBar;
  int width = kLeft + static_cast<int>(names.size()) * (group + kGap) + kGap + 80;
  Image plot(kTop + kChart + kBottom, width, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::Scalar ink(40, 40, 40), grid(220, 220, 220);
  auto y_of = [&](double rate) { return kTop + static_cast<int>(kChart * (1 - rate / 100)); };
  for (int r = 0; r <= 100; r += 20) {
    cv::line(plot, {kLeft, y_of(r)}, {width - 80, y_of(r)}, grid);
    cv::putText(plot, std::to_string(r), {kLeft - 35, y_of(r) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                ink, 1, cv::LINE_AA);
  }
  cv::putText(plot, "success rate (%)", {kLeft, kTop - 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, ink, 1,
              cv::LINE_AA);
  int x = kLeft + kGap;
  for (const std::string& task : names) {
    const Json& cells = summary["by_task"][task];
    for (size_t l = 0; l < levels.size(); ++l) {
      if (!cells.contains(levels[l])) continue;
      const auto& c = kLevelColours[l % kLevelColours.size()];
      double rate = cells[levels[l]]["success_rate"].get<double>();  // counted: n > 0
      int x0 = x + static_cast<int>(l) * kBar;
      cv::rectangle(plot, {x0 + 2, y_of(rate)}, {x0 + kBar - 2, y_of(0)},
                    cv::Scalar(c[0], c[1], c[2]), cv::FILLED);
    }
    cv::putText(plot, TaskNumber(task), {x + group / 2 - 8, y_of(0) + 20}, cv::FONT_HERSHEY_SIMPLEX,
                0.5, ink, 1, cv::LINE_AA);
    x += group + kGap;
  }
  for (size_t l = 0; l < levels.size(); ++l) {
    const auto& c = kLevelColours[l % kLevelColours.size()];
    int y = kTop + 10 + static_cast<int>(l) * 20;
    cv::rectangle(plot, {width - 70, y - 10}, {width - 56, y + 2}, cv::Scalar(c[0], c[1], c[2]),
                  cv::FILLED);
    cv::putText(plot, levels[l], {width - 50, y}, cv::FONT_HERSHEY_SIMPLEX, 0.45, ink, 1,
                cv::LINE_AA);
  }
  cv::putText(plot, "task (VIMA number)", {kLeft, y_of(0) + 50}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              ink, 1, cv::LINE_AA);
  return plot;
}

}  // namespace i2a::bench
