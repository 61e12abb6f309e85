#include "i2a/trace/page.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "i2a/agent/episode_robot.h"
#include "i2a/api/mask_geometry.h"
#include "i2a/core/error.h"
#include "i2a/perception/overlay.h"
#include "i2a/trace/gif.h"

namespace i2a::trace {
namespace {

// views are 128 rows at scale 1: enlarged for drawing on, so that marks and numbers read well
// (masks more, for their numbers)
constexpr int kZoom = 2, kMaskZoom = 4;
// the calls shown beside one program line (a loop repeats them)
constexpr size_t kCallsPerLine = 6;
// the animation's pace, in hundredths of a second per frame, and how long its end stays
constexpr int kFrameDelay = 8, kLastDelay = 150;

const char* const kStyle = R"(
body{font-family:sans-serif;margin:1em 2em;color:#222;max-width:1400px}
h1{font-size:1.4em}h2{border-bottom:1px solid #ccc;margin-top:1.6em}
.outcome{font-size:1.2em;padding:.4em .8em;border-radius:4px;display:inline-block}
.success{background:#d8f5d8}.failure{background:#fbd9d9}
img.px{image-rendering:pixelated}
.prompt{height:4em;vertical-align:middle;border:1px solid #999;margin:0 .2em}
figure{display:inline-block;margin:.3em .6em .3em 0;vertical-align:top;text-align:center}
figcaption{font-size:.85em;color:#444}
table.program{border-collapse:collapse;font-family:monospace;font-size:.9em}
table.program td{padding:0 .6em;vertical-align:top;border-bottom:1px solid #eee}
td.ln{color:#999;text-align:right}td.code{white-space:pre}
td.calls{color:#135;white-space:pre-wrap;overflow-wrap:anywhere;max-width:60em}
pre{white-space:pre-wrap;overflow-wrap:anywhere}
tr.errline td{background:#fdd}
.raised{color:#b00}.error{color:#b00;font-weight:bold;white-space:pre-wrap}
.crop{height:64px;border:3px solid #ccc;background:#000}
.chosen .crop{border-color:#0a0}.taken .crop{opacity:.35}
.chosen figcaption{color:#070;font-weight:bold}
table.timings td{padding:0 1em 0 0}
)";

std::string Fixed(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

Image Enlarge(const Image& rgb, int zoom) {
  Image big;
  cv::resize(rgb, big, {}, zoom, zoom, cv::INTER_NEAREST);
  return big;
}

cv::Point ToCanvas(const world::CameraModel& camera, const std::array<double, 2>& xy, int zoom) {
  world::PixelPoint p = camera.WorldToPixel(xy[0], xy[1]);
  return {static_cast<int>(p.col * zoom), static_cast<int>(p.row * zoom)};
}

void Label(Image& canvas, const std::string& text, cv::Point at, const cv::Scalar& colour,
           double scale = 0.45) {
  int thickness = scale > 0.6 ? 2 : 1;
  cv::putText(canvas, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), thickness + 2,
              cv::LINE_AA);
  cv::putText(canvas, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thickness, cv::LINE_AA);
}

// the masks as perception paints them, their numbers written large enough to read at a glance
Image DrawMasks(const api::Segmentation& s) {
  Image canvas = perception::PaintMasks(s.image, s.masks, kMaskZoom);
  for (size_t i = 0; i < s.masks.size(); ++i) {
    if (cv::countNonZero(s.masks[i]) == 0) continue;
    api::PixelXY c = api::MaskCentre(s.masks[i]);
    cv::Point at(static_cast<int>(c.col * kMaskZoom) - 9, static_cast<int>(c.row * kMaskZoom) + 10);
    Label(canvas, std::to_string(i), at, cv::Scalar(255, 255, 255), 1.0);
  }
  return canvas;
}

// the top view an action was planned from, with its pick (red) and place (green) points and an
// arrow between them
Image DrawAction(const Image& top, const world::CameraModel& camera, const world::Action& a) {
  Image canvas = Enlarge(top, kZoom);
  cv::Point pick = ToCanvas(camera, a.pose0_position, kZoom);
  cv::Point place = ToCanvas(camera, a.pose1_position, kZoom);
  const cv::Scalar red(255, 40, 40), green(40, 255, 40);
  if (pick != place) cv::arrowedLine(canvas, pick, place, cv::Scalar(255, 255, 0), 2, cv::LINE_AA);
  cv::circle(canvas, pick, 7, red, 2, cv::LINE_AA);
  cv::drawMarker(canvas, place, green, cv::MARKER_CROSS, 16, 2, cv::LINE_AA);
  Label(canvas, "pick", pick + cv::Point(9, -6), red);
  Label(canvas, "place", place + cv::Point(9, 14), green);
  return canvas;
}

// the first top view with a pointing user's clicks numbered
Image DrawClicks(const Image& top, const std::vector<perception::Point>& clicks) {
  Image canvas = Enlarge(top, kZoom);
  for (size_t i = 0; i < clicks.size(); ++i) {
    cv::Point at(clicks[i].col * kZoom, clicks[i].row * kZoom);
    cv::drawMarker(canvas, at, cv::Scalar(255, 255, 0), cv::MARKER_TILTED_CROSS, 14, 2);
    Label(canvas, "click " + std::to_string(i), at + cv::Point(8, -6), cv::Scalar(255, 255, 0));
  }
  return canvas;
}

// a frame of the animation with the number of the action it shows
Image CaptionFrame(const Image& frame, size_t action, size_t actions) {
  Image canvas = Enlarge(frame, kZoom);
  Label(canvas, "action " + std::to_string(action) + "/" + std::to_string(actions), {8, 20},
        cv::Scalar(255, 255, 255));
  return canvas;
}

// the images of the page, written into its folder as they are named
class Files {
 public:
  explicit Files(std::string dir) : dir_(std::move(dir)) {}
  // writes `image` as NAME.png; returns the name to reference
  std::string Png(const std::string& name, const Image& image) {
    std::string file = name + ".png";
    WritePng(dir_ + "/" + file, image);
    return file;
  }
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
};

std::string Img(const std::string& file, const std::string& alt, const std::string& cls = "px",
                int width = 0) {
  std::string w = width > 0 ? " width=\"" + std::to_string(width) + "\"" : "";
  return "<img class=\"" + cls + "\" src=\"" + EscapeHtml(file) + "\" alt=\"" + EscapeHtml(alt) +
         "\"" + w + ">";
}

std::string Figure(const std::string& img, const std::string& caption,
                   const std::string& cls = "") {
  std::string c = cls.empty() ? "" : " class=\"" + cls + "\"";
  return "<figure" + c + ">" + img + "<figcaption>" + caption + "</figcaption></figure>";
}

// a placeholder name as a file name part: letters, digits and _ only
std::string Slug(const std::string& name) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

std::string Header(const agent::EpisodeRecord& r) {
  std::string html = "<h1>" +
                     EscapeHtml(r.task + " " + r.level + " seed " + std::to_string(r.seed) + " (" +
                                r.modality + ", planner " + r.planner + ")") +
                     "</h1>\n";
  if (r.success) {
    html += "<p class=\"outcome success\" id=\"outcome\">success in " + std::to_string(r.steps) +
            " actions</p>\n";
  } else {
    html += "<p class=\"outcome failure\" id=\"outcome\">failure: " +
            EscapeHtml(r.failure.value_or("")) + " (after " + std::to_string(r.steps) +
            " actions)</p>\n";
  }
  return html;
}

// the instruction's text with each {placeholder} that has a prompt image shown inline
std::string Instruction(const Trace& t, Files& files) {
  std::map<std::string, std::string> images;
  if (t.start) {
    for (const api::Template& p : t.start->prompt) {
      images[p.name] = files.Png("prompt_" + Slug(p.name), p.frame.rgb);
    }
  }
  const std::string& text = t.record.instruction;
  std::string html;
  size_t at = 0;
  while (at < text.size()) {
    size_t open = text.find('{', at);
    size_t close = open == std::string::npos ? open : text.find('}', open);
    if (close == std::string::npos) break;
    std::string name = text.substr(open + 1, close - open - 1);
    auto image = images.find(name);
    html += EscapeHtml(text.substr(at, open - at));
    html += image == images.end() ? EscapeHtml(text.substr(open, close - open + 1))
                                  : Img(image->second, name, "px prompt");
    at = close + 1;
  }
  html += EscapeHtml(text.substr(std::min(at, text.size())));
  std::string out = "<h2>Instruction</h2>\n<p id=\"instruction\">" + html + "</p>\n";
  if (!t.record.task_instruction.empty()) {
    out += "<p>heard from " + EscapeHtml(t.record.audio) +
           "; the task's words: " + EscapeHtml(t.record.task_instruction) + "</p>\n";
  }
  return out;
}

std::string StartViews(const Trace& t, Files& files) {
  if (!t.start) return "";
  const agent::EpisodeStart& s = *t.start;
  std::string top = s.clicks.empty() ? files.Png("start_top", Enlarge(s.top, kZoom))
                                     : files.Png("start_top", DrawClicks(s.top, s.clicks));
  std::string front = files.Png("start_front", s.front);
  return "<h2>Scene before the first action</h2>\n" + Figure(Img(top, "top view"), "top view") +
         Figure(Img(front, "front view", "px", s.front.cols * kZoom), "front view") + "\n";
}

// the calls of a run by program line, each "f(args) -> result" or its error
std::map<int, std::vector<std::string>> CallsByLine(const script::RunResult& run) {
  std::map<int, std::vector<std::string>> out;
  for (size_t i = 0; i < run.trace.size(); ++i) {
    const script::TraceEntry& e = run.trace[i];
    std::string args;
    for (const std::string& a : e.args) args += (args.empty() ? "" : ", ") + a;
    std::string call = "#" + std::to_string(i) + " " + e.function + "(" + args + ")";
    call = EscapeHtml(call) +
           (e.error.empty() ? " &rarr; " + EscapeHtml(e.result)
                            : " <span class=\"raised\">raised " + EscapeHtml(e.error) + "</span>");
    out[e.line].push_back(call + " <small>" + Fixed(e.ms, 1) + " ms</small>");
  }
  return out;
}

std::string ProgramListing(const std::string& program, const script::RunResult* run,
                           const script::RunResult* verify) {
  std::map<int, std::vector<std::string>> calls;
  int error_line = run && !run->ok ? run->error_line : 0;
  if (run) {
    script::RunResult both = *run;
    if (verify) {
      both.trace.insert(both.trace.end(), verify->trace.begin(), verify->trace.end());
      if (!verify->ok) error_line = verify->error_line;
    }
    calls = CallsByLine(both);
  }
  std::string html = "<table class=\"program\">\n";
  std::istringstream in(program);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    std::string beside;
    const std::vector<std::string>& here = calls[n];
    for (size_t i = 0; i < here.size() && i < kCallsPerLine; ++i) beside += here[i] + "\n";
    if (here.size() > kCallsPerLine) {
      beside += "... and " + std::to_string(here.size() - kCallsPerLine) + " more calls\n";
    }
    html += std::string("<tr") + (n == error_line ? " class=\"errline\"" : "") +
            "><td class=\"ln\">" + std::to_string(n) + "</td><td class=\"code\">" +
            EscapeHtml(line) + "</td><td class=\"calls\">" + beside + "</td></tr>\n";
  }
  return html + "</table>\n";
}

// the host calls of an attempt: its program's, then its verify()'s, numbered as the API counts
// them
std::vector<script::TraceEntry> AllCalls(const AttemptTrace& a) {
  std::vector<script::TraceEntry> calls;
  if (a.run) calls = a.run->trace;
  if (a.verify) calls.insert(calls.end(), a.verify->run.trace.begin(), a.verify->run.trace.end());
  return calls;
}

std::string CallName(const AttemptTrace& a, int call) {
  std::vector<script::TraceEntry> calls = AllCalls(a);
  if (call < 0 || call >= static_cast<int>(calls.size())) return "call #" + std::to_string(call);
  const script::TraceEntry& e = calls[call];
  return "call #" + std::to_string(call) + ", line " + std::to_string(e.line) + ": " + e.function;
}

std::string Segmentations(const AttemptTrace& a, Files& files) {
  std::string html;
  for (const auto& [call, s] : a.segmentations) {
    std::string name = "a" + std::to_string(a.attempt) + "_c" + std::to_string(call) + "_masks";
    std::string file = files.Png(name, DrawMasks(s));
    html += "<h4>Segmentation (" + EscapeHtml(CallName(a, call)) +
            "): " + std::to_string(s.masks.size()) +
            " masks, numbered as the program got them</h4>\n" +
            Img(file, "masks of " + CallName(a, call)) + "\n";
  }
  return html;
}

std::string Retrievals(const AttemptTrace& a, Files& files) {
  std::string html;
  for (const auto& [call, r] : a.retrievals) {
    std::string base = "a" + std::to_string(a.attempt) + "_c" + std::to_string(call);
    std::string query =
        r.image_query.empty()
            ? "query '" + EscapeHtml(r.text_query) + "'"
            : "query " + Img(files.Png(base + "_query", r.image_query), "query image", "px crop");
    std::string chosen = r.chosen ? "chose crop " + std::to_string(*r.chosen)
                                  : "<span class=\"raised\">nothing "
                                    "matched</span>";
    html += "<h4>Retrieval (" + EscapeHtml(CallName(a, call)) + "): " + query + ", " + chosen +
            "</h4>\n<div>";
    for (size_t i = 0; i < r.crops.size(); ++i) {
      bool taken =
          std::find(r.excluded.begin(), r.excluded.end(), static_cast<int>(i)) != r.excluded.end();
      bool picked = r.chosen && *r.chosen == static_cast<int>(i);
      std::string caption = std::to_string(i) + ": " +
                            Fixed(i < r.scores.size() ? r.scores[i] : 0, 3) +
                            (picked  ? " chosen"
                             : taken ? " taken"
                                     : "");
      std::string img = r.crops[i].empty()
                            ? "<span>(empty)</span>"
                            : Img(files.Png(base + "_crop" + std::to_string(i), r.crops[i]),
                                  "crop " + std::to_string(i), "px crop");
      html += Figure(img, caption, picked ? "chosen" : taken ? "taken" : "");
    }
    html += "</div>\n";
  }
  return html;
}

// each check with the masks it looked at drawn on the view they are from, and its verdict
std::string Checks(const AttemptTrace& a, Files& files) {
  std::string html;
  for (const auto& [call, c] : a.checks) {
    html += "<h4 class=\"check\">Check (" + EscapeHtml(CallName(a, call)) +
            "): " + EscapeHtml(c.looked) + " &rarr; <b>" + EscapeHtml(c.decided) + "</b></h4>\n";
    if (c.image.empty() || c.masks.empty()) continue;
    std::string name = "a" + std::to_string(a.attempt) + "_c" + std::to_string(call) + "_check";
    html += Img(files.Png(name, DrawMasks({c.image, c.masks, {}})),
                "masks " + c.function + " looked at") +
            "\n";
  }
  return html;
}

// verify()'s verdict on the scene the program left, what the robot saw, and the replan
std::string Verification(const AttemptTrace& a) {
  if (!a.verify) return "";
  const agent::Verification& v = a.verify->verification;
  std::string html = "<h4 class=\"verify\" id=\"verify" + std::to_string(a.attempt) +
                     "\">verify() on the scene main() left: ";
  if (v.error) {
    html += "<span class=\"raised\">" + EscapeHtml(*v.error) + "</span>";
  } else {
    html += *v.done ? "done" : "<span class=\"raised\">not done</span>";
    if (!v.why.empty()) html += ": " + EscapeHtml(v.why);
  }
  html += " (" + std::to_string(v.checks.size()) + " checks)</h4>\n";
  if (!a.verify->run.output.empty()) {
    html += "<p>verify() printed:</p><pre>" + EscapeHtml(a.verify->run.output) + "</pre>\n";
  }
  if (!v.seen.empty()) {
    html += "<p>What the robot saw then:</p><ul>";
    for (const std::string& s : v.seen) html += "<li>" + EscapeHtml(s) + "</li>";
    html += "</ul>\n";
  }
  if (!a.follow_up.empty()) {
    html += "<p>Replanned: the writer was sent</p><pre class=\"replan\">" +
            EscapeHtml(a.follow_up) + "</pre>\n";
  }
  return html;
}

// the offline writer's reading of the instruction, which its program's "# read as: " line
// carries, shown above the program; "" for a program without one
std::string Reading(const std::string& program) {
  const std::string mark = "\n# read as: ";
  size_t at = program.find(mark);
  if (at == std::string::npos) return "";
  size_t from = at + mark.size(), end = program.find('\n', from);
  return "<p class=\"reading\">The offline writer read the instruction as <b>" +
         EscapeHtml(program.substr(from, end - from)) + "</b></p>\n";
}

const AttemptTrace* FindAttempt(const Trace& t, int attempt) {
  for (const AttemptTrace& a : t.attempts) {
    if (a.attempt == attempt) return &a;
  }
  return nullptr;
}

std::string Attempts(const Trace& t, Files& files) {
  const agent::EpisodeRecord& r = t.record;
  std::string html = "<h2>Programs</h2>\n";
  if (r.tries.empty()) {
    return html + "<p>The " + EscapeHtml(r.planner) +
           " planner wrote no program (the oracle acts on the true state).</p>\n";
  }
  for (size_t i = 0; i < r.tries.size(); ++i) {
    const agent::Try& tr = r.tries[i];
    int attempt = static_cast<int>(i) + 1;
    const AttemptTrace* a = FindAttempt(t, attempt);
    const script::RunResult* run = a && a->run ? &*a->run : nullptr;
    html += "<h3 id=\"attempt" + std::to_string(attempt) + "\">Attempt " + std::to_string(attempt) +
            " of " + std::to_string(r.tries.size()) + " (writer " + Fixed(tr.ms, 0) + " ms" +
            (tr.prompt_tokens ? ", " + std::to_string(tr.prompt_tokens) + " + " +
                                    std::to_string(tr.completion_tokens) + " tokens"
                              : "") +
            ")</h3>\n";
    if (tr.program) {
      html += Reading(*tr.program) +
              ProgramListing(*tr.program, run, a && a->verify ? &a->verify->run : nullptr);
    } else {
      html += "<p>The writer gave no program.</p>\n";
    }
    if (a && !a->run && tr.program) html += "<p>The program check refused it before it ran.</p>\n";
    if (run && !run->output.empty()) {
      html += "<p>printed:</p><pre>" + EscapeHtml(run->output) + "</pre>\n";
    }
    if (tr.error) {
      bool last = i + 1 == r.tries.size();
      html += std::string("<p class=\"error\">") +
              (last ? "error: " : "error, sent back to the writer: ") + EscapeHtml(*tr.error) +
              "</p>\n";
    }
    if (a) html += Segmentations(*a, files) + Retrievals(*a, files) + Checks(*a, files);
    if (a) html += Verification(*a);
  }
  return html;
}

std::string Actions(const Trace& t, Files& files) {
  std::string html = "<h2>Actions</h2>\n";
  if (t.actions.empty()) return html + "<p>No action was executed.</p>\n";
  Image before = t.start ? t.start->top : Image();
  for (size_t i = 0; i < t.actions.size(); ++i) {
    const ActionTrace& a = t.actions[i];
    const agent::ExecutedAction& e = a.executed;
    std::string n = std::to_string(i + 1);
    std::string what = agent::DescribeAction(e.action, e.result);
    html += "<h3 id=\"action" + n + "\">Action " + n +
            (a.attempt ? " (attempt " + std::to_string(a.attempt) + ")" : "") + ": " +
            EscapeHtml(what) + "</h3>\n";
    if (!before.empty()) {
      std::string plan =
          files.Png("action" + n + "_plan", DrawAction(before, t.top_camera, e.action));
      html += Figure(Img(plan, "action " + n + " planned"), "before, with pick and place");
    }
    std::string top = files.Png("action" + n + "_top", e.top);
    std::string front = files.Png("action" + n + "_front", e.front);
    // the views after are shown a little smaller, so that an action's three pictures fit a line
    int after_width = e.top.cols * 5 / 4;
    html += Figure(Img(top, "top view after action " + n, "px", after_width), "top after") +
            Figure(Img(front, "front view after action " + n, "px", after_width), "front after") +
            "\n";
    before = e.top;
  }
  return html;
}

// the animation: every frame of every action, captioned with its action
std::string Animation(const Trace& t, Files& files) {
  if (t.frames.empty()) return "";
  std::vector<Image> frames;
  for (size_t i = 0; i < t.actions.size(); ++i) {
    const ActionTrace& a = t.actions[i];
    for (size_t f = a.first_frame; f < a.end_frame && f < t.frames.size(); ++f) {
      frames.push_back(CaptionFrame(t.frames[f], i + 1, t.actions.size()));
    }
  }
  if (frames.empty()) return "";
  WriteGif(files.dir() + "/episode.gif", frames, kFrameDelay, kLastDelay);
  return "<h2>Animation</h2>\n<p>" + std::to_string(frames.size()) +
         " frames of the top view while the actions ran (the carry is drawn along a straight "
         "line; the settling is simulated).</p>\n" +
         Img("episode.gif", "animation of the episode", "px", frames[0].cols) + "\n";
}

std::string FailureImages(const Trace& t, Files& files) {
  if (t.failure_images.empty()) return "";
  std::string html = "<h2>Failure images (SaveFailureImage)</h2>\n";
  for (size_t i = 0; i < t.failure_images.size(); ++i) {
    std::string n = std::to_string(i + 1);
    html +=
        Figure(Img(files.Png("failure" + n + "_top", Enlarge(t.failure_images[i].first, kZoom)),
                   "failure image " + n),
               "failure image " + n + ", top") +
        Figure(Img(files.Png("failure" + n + "_front", t.failure_images[i].second),
                   "failure image " + n + " front", "px", t.failure_images[i].second.cols * kZoom),
               "front") +
        "\n";
  }
  return html;
}

std::string Timings(const agent::EpisodeRecord& r) {
  const agent::Timings& t = r.timings;
  std::pair<const char*, double> rows[] = {
      {"world", t.world},       {"render", t.render},           {"perception", t.perception},
      {"planning", t.planning}, {"interpreter", t.interpreter}, {"total", t.total}};
  std::string html = "<h2>Timings (ms)</h2>\n<table class=\"timings\">";
  for (const auto& [stage, ms] : rows) {
    html += "<tr><td>" + std::string(stage) + "</td><td>" + Fixed(ms, 1) + "</td></tr>";
  }
  return html +
         "</table>\n<p>A traced episode's times include the trace's own renders.</p>\n"
         "<h2>Record</h2>\n<details><summary>the episode record (JSON)</summary><pre "
         "id=\"record\">" +
         EscapeHtml(r.ToJson().dump(2)) + "</pre></details>\n";
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw Error("cannot write " + path);
}

}  // namespace

std::string EscapeHtml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void WriteTrace(const std::string& dir, const Trace& t) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error("cannot make the trace folder " + dir + ": " + ec.message());
  Files files(dir);
  const agent::EpisodeRecord& r = t.record;
  std::string body = Header(r) + Instruction(t, files) + StartViews(t, files) + Attempts(t, files) +
                     Actions(t, files) + Animation(t, files) + FailureImages(t, files) + Timings(r);
  std::string title = r.task + " " + r.level + " seed " + std::to_string(r.seed);
  WriteText(dir + "/index.html",
            "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            "<title>trace: " +
                EscapeHtml(title) + "</title>\n<style>" + kStyle + "</style></head>\n<body>\n" +
                body + "</body></html>\n");
}

}  // namespace i2a::trace
