#include "i2a/web/run_events.h"

#include <openssl/evp.h>

#include "i2a/agent/episode_robot.h"
#include "i2a/agent/observer_list.h"
#include "i2a/perception/overlay.h"
#include "i2a/trace/recorder.h"

namespace i2a::web {
namespace {

// masks are painted enlarged so that their numbers read on the page
constexpr int kMaskZoom = 3;

Json PointsJson(const std::vector<perception::Point>& points) {
  Json out = Json::array();
  for (const perception::Point& p : points) out.push_back({{"row", p.row}, {"col", p.col}});
  return out;
}

Json Optional(const std::optional<std::string>& text) { return text ? Json(*text) : Json(nullptr); }

// each answer of the writer: its program and why it was sent back (null: it ran to the end)
Json AnswersJson(const std::vector<agent::Try>& tries) {
  Json out = Json::array();
  for (const agent::Try& t : tries) {
    out.push_back({{"program", Optional(t.program)}, {"error", Optional(t.error)}});
  }
  return out;
}

}  // namespace

std::string PngDataUrl(const Image& rgb) {
  std::vector<uint8_t> png = EncodePng(rgb);
  std::string text(4 * ((png.size() + 2) / 3) + 1, '\0');
  int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(text.data()), png.data(),
                          static_cast<int>(png.size()));
  text.resize(static_cast<size_t>(n));
  return "data:image/png;base64," + text;
}

void RunLog::Add(const Json& event) {
  std::string text = event.dump(-1, ' ', false, Json::error_handler_t::replace);
  std::lock_guard lock(mutex_);
  events_.push_back(std::move(text));
}

void RunLog::Finish(const Json& event) {
  Add(event);
  std::lock_guard lock(mutex_);
  done_ = true;
}

bool RunLog::done() const {
  std::lock_guard lock(mutex_);
  return done_;
}

std::string RunLog::Since(size_t from, int run) const {
  std::lock_guard lock(mutex_);
  size_t bytes = 64;
  for (size_t i = from; i < events_.size(); ++i) bytes += events_[i].size() + 1;
  std::string out;
  out.reserve(bytes);
  out += "{\"events\":[";
  for (size_t i = from; i < events_.size(); ++i) {
    if (i > from) out += ',';
    out += events_[i];
  }
  out += "],\"next\":" + std::to_string(std::max(from, events_.size())) +
         ",\"done\":" + (done_ ? "true" : "false") + ",\"run\":" + std::to_string(run) + "}";
  return out;
}

RunObserver::RunObserver(std::shared_ptr<RunLog> log, std::string trace_url)
    : log_(std::move(log)), trace_url_(std::move(trace_url)) {}

world::MotionHook RunObserver::Motion() {
  return {.frame = [this](const Image& frame) {
    // as many frames as the trace's animation keeps
    if (frames_++ < trace::kMaxFrames) log_->Add({{"type", "frame"}, {"image", PngDataUrl(frame)}});
  }};
}

void RunObserver::Started(const agent::EpisodeStart& start) {
  log_->Add({{"type", "start"},
             {"top", PngDataUrl(start.top)},
             {"front", PngDataUrl(start.front)},
             {"clicks", PointsJson(start.clicks)}});
}

void RunObserver::ProgramStarted(int attempt) {
  log_->Add({{"type", "program"}, {"attempt", attempt}});
}

void RunObserver::ProgramRan(const script::RunResult& result) {
  Json event = {{"type", "ran"}, {"ok", result.ok}};
  if (!result.ok) {
    event["error"] = result.error;
    event["line"] = result.error_line;
  }
  log_->Add(event);
}

void RunObserver::Segmented(int call, const api::Segmentation& segmentation) {
  log_->Add({{"type", "segmentation"},
             {"masks", segmentation.masks.size()},
             {"points", PointsJson(segmentation.points)},
             {"overlay", PngDataUrl(perception::PaintMasks(segmentation.image, segmentation.masks,
                                                           kMaskZoom))}});
}

void RunObserver::Retrieved(int call, const api::Retrieval& retrieval) {
  Json event = {{"type", "retrieval"},
                {"query", retrieval.text_query.empty() ? "an image" : retrieval.text_query},
                {"chosen", nullptr}};
  if (retrieval.chosen) {
    event["chosen"] = *retrieval.chosen;
    event["crop"] = PngDataUrl(retrieval.crops.at(static_cast<size_t>(*retrieval.chosen)));
  }
  log_->Add(event);
}

void RunObserver::Checked(int call, const api::Check& check) {
  Json event = {{"type", "check"},
                {"function", check.function},
                {"looked", check.looked},
                {"decided", check.decided}};
  if (!check.image.empty()) {
    event["overlay"] = PngDataUrl(perception::PaintMasks(check.image, check.masks, kMaskZoom));
  }
  log_->Add(event);
}

void RunObserver::Verified(const agent::VerifyEvent& event) {
  const agent::Verification& v = event.verification;
  log_->Add({{"type", "verified"},
             {"attempt", v.attempt},
             {"done", v.done ? Json(*v.done) : Json(nullptr)},
             {"why", v.why},
             {"error", Optional(v.error)},
             {"seen", v.seen}});
}

void RunObserver::Replanned(int attempt, const std::string& follow_up) {
  log_->Add({{"type", "replan"}, {"attempt", attempt}, {"message", follow_up}});
}

void RunObserver::Executed(const agent::ExecutedAction& action) {
  log_->Add({{"type", "action"},
             {"action", agent::DescribeAction(action.action, action.result)},
             {"top", PngDataUrl(action.top)},
             {"front", PngDataUrl(action.front)}});
}

void RunObserver::Finished(const agent::EpisodeRecord& record) {
  log_->Finish({{"type", "finished"},
                {"task", record.task},
                {"level", record.level},
                {"seed", record.seed},
                {"modality", record.modality},
                {"success", record.success},
                {"failure", Optional(record.failure)},
                {"steps", record.steps},
                {"actions", record.actions},
                {"answers", AnswersJson(record.tries)},
                {"trace", trace_url_ + "index.html"}});
}

std::shared_ptr<agent::EpisodeObserver> WatchRun(std::shared_ptr<RunLog> log,
                                                 const std::string& trace_dir,
                                                 const std::string& trace_url) {
  auto list = std::make_shared<agent::ObserverList>();
  list->Add(std::make_shared<trace::Recorder>(trace_dir, trace::Keep::kAlways));
  list->Add(std::make_shared<RunObserver>(std::move(log), trace_url));
  return list;
}

}  // namespace i2a::web
