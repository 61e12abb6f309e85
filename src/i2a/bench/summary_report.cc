#include "i2a/bench/summary_report.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <map>
#include <opencv2/imgproc.hpp>
#include <set>
#include <vector>

#include "i2a/bench/results_file.h"
#include "i2a/tasks/task.h"

namespace i2a::bench {
namespace {

// the trace pages summary.md links for each kind of failure reason
constexpr size_t kLinksPerReason = 10;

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

// The Instruct2Act paper's L1 rates (spec/VIMA.md), measured by their authors on PyBullet,
// VIMA-Bench's simulator; kNotReported where the paper has none.
constexpr double kNotReported = -1;
constexpr const char* kPaperTasks[] = {
    "visual_manipulation", "scene_understanding",    "rotate",
    "rearrange",           "rearrange_then_restore", "pick_in_order_then_restore"};
struct PaperRow {
  const char* model;
  const char* modality;
  std::array<double, 6> rates;  // in the order of kPaperTasks
};
constexpr PaperRow kPaperRows[] = {
    {"VIMA-20M", "multi", {100, 100, 100, 99.5, 59.5, 47.5}},
    {"Instruct2Act", "multi", {91.3, 81.4, 98.2, 78.5, 72.0, 85.2}},
    {"Instruct2Act", "text", {86.7, kNotReported, 94.6, kNotReported, kNotReported, 63.0}},
    {"Instruct2Act",
     "pointing",
     {90.7, kNotReported, 98.0, kNotReported, kNotReported, kNotReported}},
};

// the paper's rate for a task, null where it reports none
Json PaperRate(const PaperRow& row, const std::string& task) {
  for (size_t i = 0; i < std::size(kPaperTasks); ++i) {
    if (task == kPaperTasks[i] && row.rates[i] != kNotReported) return row.rates[i];
  }
  return nullptr;
}

std::string ModalityName(const std::string& modality) {
  if (modality == "multi") return "multimodal";
  if (modality == "text") return "pure language";
  if (modality == "pointing") return "pointing + language";
  return modality;
}

// the summary's modalities: the paper's order, then any other
std::vector<std::string> Modalities(const Json& summary) {
  std::vector<std::string> out;
  for (const char* m : {"multi", "text", "pointing"}) {
    if (summary["by_modality"].contains(m)) out.push_back(m);
  }
  for (const auto& [m, rates] : summary["by_modality"].items()) {
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  }
  return out;
}

// one table row: the cells, then their mean (the paper's "avg"), "-" when a cell is missing
// and `need_all` or when there is none
std::string TableRow(const std::string& head, const std::vector<std::string>& cells,
                     const std::vector<Json>& rates, bool need_all) {
  std::string row = "| " + head + " |";
  for (const std::string& cell : cells) row += " " + cell + " |";
  double sum = 0;
  int n = 0;
  for (const Json& rate : rates) {
    if (rate.is_number()) {
      sum += rate.get<double>();
      ++n;
    }
  }
  bool complete = n == static_cast<int>(rates.size());
  Json mean = n > 0 && (complete || !need_all) ? Json(sum / n) : Json();
  return row + " " + Rate(mean) + " |\n";
}

// our rows: one per modality and level, each cell the rate and its episode count
std::string OurRows(const Json& summary, const std::vector<std::string>& tasks) {
  std::string md;
  for (const std::string& modality : Modalities(summary)) {
    const Json& part = summary["by_modality"][modality];
    for (const std::string& level : Levels(summary)) {
      std::vector<std::string> cells;
      std::vector<Json> rates;
      for (const std::string& task : tasks) {
        const Json& by_level = part["by_task"].value(task, Json::object());
        if (!by_level.contains(level)) {
          cells.push_back("-");
          continue;
        }
        rates.push_back(by_level[level]["success_rate"]);
        cells.push_back(Rate(rates.back()) +
                        " (n=" + std::to_string(by_level[level]["n"].get<int>()) + ")");
      }
      if (rates.empty()) continue;
      md += TableRow("ours (MuJoCo) | " + ModalityName(modality) + " | " + level, cells, rates,
                     false);
    }
  }
  return md;
}

// the paper's rows that report any of the tasks; their average only where they report all
std::string PaperRows(const std::vector<std::string>& tasks) {
  std::string md;
  for (const PaperRow& row : kPaperRows) {
    std::vector<std::string> cells;
    std::vector<Json> rates;
    for (const std::string& task : tasks) {
      rates.push_back(PaperRate(row, task));
      cells.push_back(Rate(rates.back()));
    }
    if (std::none_of(rates.begin(), rates.end(), [](const Json& r) { return r.is_number(); })) {
      continue;
    }
    md += TableRow(
        std::string(row.model) + ", paper (PyBullet) | " + ModalityName(row.modality) + " | L1",
        cells, rates, true);
  }
  return md;
}

// a failure reason fit for a table cell: pipes escaped, on one line
std::string Cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out;
}

// the kind of a failure reason: quoted text (an object's description, a name) elided, so that
// one mistake made on many objects counts as one; line numbers are kept
std::string ReasonKind(const std::string& reason) {
  std::string kind;
  size_t at = 0;
  for (size_t open; (open = reason.find('\'', at)) != std::string::npos;) {
    size_t close = reason.find('\'', open + 1);
    if (close == std::string::npos) break;
    kind += reason.substr(at, open - at) + "'...'";
    at = close + 1;
  }
  return kind + reason.substr(at);
}

// the kinds of failure reasons, most frequent first
std::string FailureTable(const Json& failures) {
  if (failures.empty()) return "No failures.\n";
  std::map<std::string, int> kinds;
  for (const auto& [reason, n] : failures.items()) kinds[ReasonKind(reason)] += n.get<int>();
  std::vector<std::pair<int, std::string>> rows;
  for (const auto& [kind, n] : kinds) rows.emplace_back(-n, kind);
  std::sort(rows.begin(), rows.end());
  std::string md =
      "Quoted text elided ('...'); summary.json counts each reason as recorded.\n\n"
      "| reason | episodes |\n|---|---|\n";
  for (const auto& [minus_n, kind] : rows) {
    md += "| " + Cell(kind) + " | " + std::to_string(-minus_n) + " |\n";
  }
  return md;
}

// the trace pages linked under each kind of failure reason, most frequent first
std::string TraceTable(const std::vector<TraceLink>& traces) {
  std::map<std::string, std::vector<const TraceLink*>> kinds;
  for (const TraceLink& t : traces) kinds[ReasonKind(t.reason)].push_back(&t);
  std::vector<std::pair<int, std::string>> order;
  for (const auto& [kind, links] : kinds) order.emplace_back(-static_cast<int>(links.size()), kind);
  std::sort(order.begin(), order.end());
  std::string md =
      "Each failed episode's trace page (i2a bench --trace-failures), by failure "
      "reason; the first " +
      std::to_string(kLinksPerReason) + " of each.\n\n";
  md += "| reason | episodes | traces |\n|---|---|---|\n";
  for (const auto& [minus_n, kind] : order) {
    std::string links;
    const std::vector<const TraceLink*>& here = kinds[kind];
    for (size_t i = 0; i < here.size() && i < kLinksPerReason; ++i) {
      std::string name = std::filesystem::path(here[i]->path).parent_path().filename();
      links += (i ? ", " : "") + std::string("[") + name + "](" + here[i]->path + ")";
    }
    md += "| " + Cell(kind) + " | " + std::to_string(-minus_n) + " | " + links + " |\n";
  }
  return md;
}

std::string TimingTable(const Json& timings) {
  std::string md = "| stage | median | p90 |\n|---|---|---|\n";
  for (const auto& [stage, t] : timings.items()) {
    md += "| " + stage + " | " + Rate(t["median"]) + " | " + Rate(t["p90"]) + " |\n";
  }
  return md;
}

}  // namespace

std::string TracePage(const std::string& task, const std::string& level, uint64_t seed,
                      const std::string& modality) {
  return "traces/" + task + "_" + level + "_" + std::to_string(seed) + "_" + modality +
         "/index.html";
}

std::vector<TraceLink> FindTraces(const std::string& dir, const std::vector<Json>& records) {
  std::vector<TraceLink> out;
  for (const Json& r : records) {
    if (r.value("success", false) || !r.contains("failure") || !r["failure"].is_string()) continue;
    std::string page = TracePage(r.at("task").get<std::string>(), r.at("level").get<std::string>(),
                                 r.at("seed").get<uint64_t>(), r.at("modality").get<std::string>());
    if (std::filesystem::is_regular_file(dir + "/" + page)) {
      out.push_back({r["failure"].get<std::string>(), page});
    }
  }
  std::sort(out.begin(), out.end(),
            [](const TraceLink& a, const TraceLink& b) { return a.path < b.path; });
  return out;
}

std::string SummaryMarkdown(const Json& summary, const std::vector<TraceLink>& traces) {
  std::string md = "# Success rate (%)\n\n";
  if (summary["episodes"].get<int>() == 0) return md + "No episodes.\n";
  std::vector<std::string> tasks = Tasks(summary);
  md +=
      "Ours: measured on this MuJoCo rebuild of VIMA-Bench. Paper: the Instruct2Act paper's "
      "rates (L1, 3 seeds x 150 instances), measured by their authors on PyBullet, VIMA-Bench's "
      "original simulator. Each cell is a success rate, with its number of episodes n for ours; "
      "a row's average is the mean over its tasks.\n\n| run | modality | level |";
  for (const std::string& task : tasks) md += " " + TaskHeading(task) + " |";
  md += " average |\n|---|---|---|";
  for (size_t i = 0; i <= tasks.size(); ++i) md += "---|";
  md += "\n" + OurRows(summary, tasks) + PaperRows(tasks);
  md += "\n" + std::to_string(summary["episodes"].get<int>()) + " episodes, average " +
        Rate(summary["average"]) + "% (each task averaged over its levels, then over tasks).\n";
  md += "\n# Failures\n\n" + FailureTable(summary["failures"]);
  if (!traces.empty()) md += "\n# Traces of failed episodes\n\n" + TraceTable(traces);
  md += "\n# Timings (ms)\n\n" + TimingTable(summary["timings_ms"]);
  return md;
}

void WriteSummaries(const std::string& dir, const Json& summary,
                    const std::vector<TraceLink>& traces) {
  ReplaceFile(dir + "/summary.json", summary.dump(2) + "\n");
  ReplaceFile(dir + "/summary.md", SummaryMarkdown(summary, traces));
  WritePng(dir + "/summary.png", SummaryPlot(summary));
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
