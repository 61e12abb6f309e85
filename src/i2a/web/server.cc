#include "i2a/web/server.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "i2a/agent/episode_preview.h"
#include "i2a/agent/pointing.h"
#include "i2a/tasks/task.h"
#include "i2a/web/page.h"

namespace i2a::web {
namespace fs = std::filesystem;
namespace {

// an answer already in JSON text
struct JsonText {
  std::string text;
};

// what the client sent may come back in a message (a path, an id): bytes that are not UTF-8
// are replaced, never a reason to fail
void SendJson(httplib::Response& res, int status, const Json& body) {
  res.status = status;
  res.set_content(body.dump(-1, ' ', false, Json::error_handler_t::replace), "application/json");
}

void SendOk(httplib::Response& res, const Json& body) { SendJson(res, 200, body); }

void SendOk(httplib::Response& res, const JsonText& body) {
  res.status = 200;
  res.set_content(body.text, "application/json");
}

// an API route: its JSON answer (Json or JsonText), or {"error"} with the status the failure
// calls for
template <typename Handler>
httplib::Server::Handler Api(Handler handler) {
  return [handler](const httplib::Request& req, httplib::Response& res) {
    try {
      SendOk(res, handler(req));
    } catch (const HttpError& e) {
      SendJson(res, e.status(), {{"error", e.what()}});
    } catch (const InputError& e) {
      SendJson(res, 400, {{"error", e.what()}});
    } catch (const std::exception& e) {
      SendJson(res, 500, {{"error", std::string("internal error: ") + e.what()}});
    }
  };
}

// what httplib answers by itself (no route, a body over the limit), as the API's errors
std::string StatusMessage(const httplib::Request& req, int status, size_t max_body) {
  if (status == 413) {
    return "the request body is larger than the limit of " + std::to_string(max_body) + " bytes";
  }
  if (status == 404) return "no such path: " + req.path;
  if (status == 405) return "method " + req.method + " is not allowed for " + req.path;
  return "HTTP " + std::to_string(status) + " for " + req.method + " " + req.path;
}

const char* ContentType(const fs::path& path) {
  std::string ext = path.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".png") return "image/png";
  if (ext == ".gif") return "image/gif";
  if (ext == ".json") return "application/json";
  return "application/octet-stream";
}

// the file under `root` that `rel` names, or nothing when `rel` would leave it (a "..", an
// absolute part, a link out) or names no regular file
std::optional<fs::path> FileUnder(const fs::path& root, const std::string& rel) {
  fs::path path = root;
  std::stringstream parts(rel);
  for (std::string part; std::getline(parts, part, '/');) {
    if (part.empty() || part == "." || part == ".." || part.find('\\') != std::string::npos ||
        part.find('\0') != std::string::npos) {
      return std::nullopt;
    }
    path /= part;
  }
  std::error_code ec;
  fs::path real = fs::canonical(path, ec);
  fs::path real_root = fs::canonical(root, ec);
  if (ec || !fs::is_regular_file(real, ec)) return std::nullopt;
  auto [r, p] = std::mismatch(real_root.begin(), real_root.end(), real.begin(), real.end());
  if (r != real_root.end()) return std::nullopt;
  return real;
}

Json PreviewJson(const agent::EpisodePreview& p) {
  Json images = Json::array();
  for (const agent::PromptPicture& image : p.images) {
    images.push_back({{"name", image.name}, {"image", PngDataUrl(image.top)}});
  }
  return {{"instruction", p.instruction},
          {"top", PngDataUrl(p.top)},
          {"front", PngDataUrl(p.front)},
          {"width", p.top.cols},
          {"height", p.top.rows},
          {"images", images},
          {"clicks", p.clicks}};
}

// the server's episode with what `body` asks for
agent::EpisodeOptions EpisodeRequest(const Json& body, const ServeOptions& serve) {
  EpisodeFields e = ReadEpisode(body, serve.limits);
  agent::EpisodeOptions o = serve.episode;
  o.task = std::move(e.task);
  o.level = std::move(e.level);
  o.seed = e.seed;
  o.modality = std::move(e.modality);
  o.instruction = std::move(e.instruction);
  o.clicks = std::move(e.clicks);
  o.program = std::move(e.program);
  return o;
}

// a preview builds and renders a world like a run: it takes its turn among them, so that the
// worlds alive at once are bounded by the gate, not by the requests
agent::EpisodePreview GatedPreview(const agent::EpisodeOptions& o) {
  agent::CpuGate::Slot turn(o.cpu_gate.get());
  return agent::PreviewEpisode(o);
}

}  // namespace

bool IsLoopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

Server::Server(ServeOptions options)
    : options_(std::move(options)),
      traces_(options_.trace_dir, options_.max_traces),
      sessions_(options_.limits) {
  if (!agent::IsWriter(options_.episode.planner)) {
    throw InputError(
        "i2a serve needs a program writer (--planner offline, openai or replay), got '" +
        options_.episode.planner + "'");
  }
  int jobs = options_.jobs > 0 ? options_.jobs
                               : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  options_.episode.cpu_gate = std::make_shared<agent::CpuGate>(jobs);
  // a heap for each episode at work and one for the requests' threads
  BoundHeaps(jobs + 1);
  Routes();
}

void Server::Routes() {
  http_.set_payload_max_length(options_.limits.max_body_bytes);
  size_t max_body = options_.limits.max_body_bytes;
  http_.set_error_handler([max_body](const httplib::Request& req, httplib::Response& res) {
    if (res.body.empty())
      SendJson(res, res.status, {{"error", StatusMessage(req, res.status, max_body)}});
  });
  http_.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
        SendJson(res, 500, {{"error", "internal error"}});
      });
  http_.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(PageHtml(), "text/html; charset=utf-8");
  });
  http_.Get("/api/config", Api([this](const httplib::Request&) { return Config(); }));
  http_.Post("/api/sessions", Api([this](const httplib::Request& req) {
               ParseBody(req.body.empty() ? "{}" : req.body);
               return Json{{"session", sessions_.Create()}};
             }));
  http_.Post("/api/preview",
             Api([this](const httplib::Request& req) { return Preview(ParseBody(req.body)); }));
  http_.Post("/api/draft",
             Api([this](const httplib::Request& req) { return Draft(ParseBody(req.body)); }));
  http_.Post("/api/run",
             Api([this](const httplib::Request& req) { return Run(ParseBody(req.body)); }));
  http_.Get("/api/events",
            Api([this](const httplib::Request& req) { return JsonText{Events(req)}; }));
  http_.Get(R"(/trace/(.*))",
            [this](const httplib::Request& req, httplib::Response& res) { ServeTrace(req, res); });
}

int Server::Bind() {
  int port = options_.port == 0
                 ? http_.bind_to_any_port(options_.host)
                 : (http_.bind_to_port(options_.host, options_.port) ? options_.port : -1);
  if (port < 0) {
    throw Error("cannot listen on " + options_.host + ":" + std::to_string(options_.port) +
                " (in use, or not an address of this machine)");
  }
  return port;
}

void Server::Listen() { http_.listen_after_bind(); }

void Server::Stop() { http_.stop(); }

Json Server::Config() const {
  Json tasks = Json::array();
  for (const std::string& name : tasks::TaskNames()) {
    Json levels = Json::array();
    for (assets::Level level : tasks::FindTask(name).info().levels) {
      levels.push_back(assets::LevelName(level));
    }
    tasks.push_back({{"name", name}, {"levels", levels}});
  }
  // the writer as the page may know it: never its key
  const llm::WriterOptions& w = options_.episode.writer;
  return {{"tasks", tasks},
          {"modalities", {"multi", "text", "pointing"}},
          {"writer", {{"name", options_.episode.planner}, {"model", w.model}}},
          {"max_seed", kMaxSeed},
          {"max_program_bytes", options_.limits.max_program_bytes},
          {"max_body_bytes", options_.limits.max_body_bytes}};
}

Json Server::Preview(const Json& body) {
  sessions_.Find(StringField(body, "session"));
  return PreviewJson(GatedPreview(EpisodeRequest(body, options_)));
}

Json Server::Draft(const Json& body) {
  sessions_.Find(StringField(body, "session"));
  agent::Draft d = agent::DraftProgram(EpisodeRequest(body, options_));
  return {{"program", d.program}, {"error", d.error ? Json(*d.error) : Json(nullptr)}};
}

Json Server::Run(const Json& body) {
  std::shared_ptr<Session> session = sessions_.Find(StringField(body, "session"));
  agent::EpisodeOptions o = EpisodeRequest(body, options_);
  // what cannot run is refused here, with its reason, not on the run's thread
  agent::EpisodePreview preview = GatedPreview(o);
  if (o.modality == "pointing") {
    agent::CheckClicks(o.clicks, static_cast<size_t>(preview.clicks), preview.top.size());
  }
  fs::path root = options_.trace_dir;
  std::string id = session->id();
  TraceFolders* traces = &traces_;  // outlives the sessions and their threads
  int run = session->Start([o, root, id, traces](std::shared_ptr<RunLog> log, int number) mutable {
    std::string folder = id + "/" + std::to_string(number);
    o.observer = WatchRun(log, (root / folder).string(), "/trace/" + folder + "/");
    try {
      agent::RunEpisode(o);
    } catch (const std::exception& e) {
      log->Finish({{"type", "finished"}, {"success", false}, {"failure", e.what()}});
    }
    o.observer.reset();
    traces->Prune();
    ReturnFreedMemory();
  });
  return {{"run", run}};
}

std::string Server::Events(const httplib::Request& req) {
  std::shared_ptr<Session> session = sessions_.Find(req.get_param_value("session"));
  std::string from = req.has_param("from") ? req.get_param_value("from") : "0";
  bool digits = !from.empty() && from.size() <= 9 &&
                std::all_of(from.begin(), from.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits) throw HttpError(400, "\"from\" must be a count of events, got '" + from + "'");
  return session->Events(std::stoul(from));
}

void Server::ServeTrace(const httplib::Request& req, httplib::Response& res) const {
  std::optional<fs::path> file = FileUnder(options_.trace_dir, req.matches[1].str());
  if (!file) {
    SendJson(res, 404, {{"error", "no trace file " + req.path}});
    return;
  }
  std::ifstream in(*file, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  res.set_content(bytes.str(), ContentType(*file));
}

}  // namespace i2a::web
