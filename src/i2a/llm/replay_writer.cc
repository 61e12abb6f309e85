#include "i2a/llm/replay_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <set>
#include <string_view>
#include <system_error>
#include <unordered_map>

namespace i2a::llm {
namespace {

namespace fs = std::filesystem;

using Answers = std::unordered_map<std::string, Answer>;

// what a file of records holds
struct RecordFile {
  Answers answers;               // by key; the first record of a key wins
  std::set<std::string> models;  // the models the answers were recorded with
  // the bytes before a torn last line (all of them when there is none), and whether they end
  // inside a line (a last line that parses but has no newline)
  std::uintmax_t intact_bytes = 0;
  bool open_last_line = false;
};

std::string SystemMessage(int error) { return std::system_category().message(error); }

bool IsBlank(std::string_view line) { return line.find_first_not_of(" \t\r") == line.npos; }

std::string ReadFile(const std::string& path, const std::string& label) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    throw InputError(label + " '" + path + "' does not exist or is not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read " + label + " '" + path + "'");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

int TokenCount(const Json& answer, const char* name, const std::string& where) {
  if (!answer.contains("usage") || !answer["usage"].contains(name)) return 0;
  const Json& count = answer["usage"][name];
  if (!count.is_number_integer()) {
    throw InputError(where + ": answer.usage." + name + " must be a whole number");
  }
  return count.get<int>();
}

// the answer of one record; `where` names the file and line in errors
Answer AnswerOf(const Json& record, const std::string& where) {
  static const Json::json_pointer kText("/answer/text");
  if (!record.is_object() || !record.contains("key") || !record["key"].is_string() ||
      !record.contains(kText) || !record[kText].is_string()) {
    throw InputError(where + R"(: a record needs "key" and "answer": {"text": ...})");
  }
  const Json& recorded = record["answer"];
  Answer answer;
  answer.text = recorded["text"].get<std::string>();
  if (recorded.contains("declined")) {
    if (!recorded["declined"].is_string())
      throw InputError(where + ": answer.declined must be text");
    answer.declined = recorded["declined"].get<std::string>();
  }
  answer.program = answer.declined.empty() ? ExtractCode(answer.text) : "";
  answer.usage.prompt_tokens = TokenCount(recorded, "prompt_tokens", where);
  answer.usage.completion_tokens = TokenCount(recorded, "completion_tokens", where);
  return answer;
}

// the records of `path`; `label` names the file's role in errors ("replay file")
RecordFile ReadRecords(const std::string& path, const std::string& label) {
  const std::string text = ReadFile(path, label);
  RecordFile file;
  size_t start = 0;
  for (int number = 1; start < text.size(); ++number) {
    size_t newline = text.find('\n', start);
    const bool last = newline == std::string::npos;
    const size_t end = last ? text.size() : newline;
    std::string_view line(text.data() + start, end - start);
    const std::string where = path + " line " + std::to_string(number);
    if (!IsBlank(line)) {
      try {
        Json record = ParseJson(line, where);
        Answer answer = AnswerOf(record, where);
        file.answers.emplace(record["key"].get<std::string>(), std::move(answer));
        if (record.contains("model") && record["model"].is_string()) {
          file.models.insert(record["model"].get<std::string>());
        }
      } catch (const InputError&) {
        // a last line without its newline was cut by a killed run; anywhere else it is an error
        if (!last) throw;
        return file;
      }
    }
    file.open_last_line = last;
    start = last ? end : end + 1;
    file.intact_bytes = start;
  }
  return file;
}

// the record of one answer, one line of a cache file
std::string RecordLine(const Request& request, const std::string& key, const Answer& answer) {
  Json chat = request.ChatBody();
  Json record;
  record["key"] = key;
  record["model"] = chat["model"];
  record["messages"] = chat["messages"];
  Json& recorded = record["answer"];
  recorded["text"] = answer.text;
  if (!answer.declined.empty()) recorded["declined"] = answer.declined;
  recorded["usage"] = {{"prompt_tokens", answer.usage.prompt_tokens},
                       {"completion_tokens", answer.usage.completion_tokens}};
  // an answer cut inside a UTF-8 sequence is still recorded, with U+FFFD in its place
  return record.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n";
}

// the models of a file as an error names them: 'a', 'b'
std::string ModelList(const std::set<std::string>& models) {
  std::string list;
  for (const std::string& m : models) list += (list.empty() ? "'" : ", '") + m + "'";
  return list;
}

// The model requests are answered for: the one asked for (`--model`), which the file must hold,
// or, when none is asked for, the one the file was recorded with. Empty: the requests' own.
std::string ReplayModel(const std::string& path, const std::string& asked,
                        const std::set<std::string>& models) {
  if (models.empty() || models.count(asked)) return "";
  if (!asked.empty()) {
    throw InputError("replay file '" + path + "' was recorded with model " + ModelList(models) +
                     ", not '" + asked + "': give that --model, or leave --model out");
  }
  if (models.size() > 1) {
    throw InputError("replay file '" + path + "' holds answers of the models " + ModelList(models) +
                     ": give --model to choose one");
  }
  return *models.begin();
}

class ReplayWriter : public ProgramWriter {
 public:
  ReplayWriter(std::string path, RecordFile file, std::string model)
      : path_(std::move(path)),
        answers_(std::move(file.answers)),
        models_(std::move(file.models)),
        model_(std::move(model)) {}

  std::string name() const override { return "replay"; }

  // reads only what the constructor loaded, so threads need no lock
  Answer Write(const Request& request) override {
    Request asked = request;
    if (asked.model.empty()) asked.model = model_;
    const std::string key = RequestKey(asked);
    auto found = answers_.find(key);
    if (found == answers_.end()) {
      std::string recorded = models_.empty() || models_.count(asked.model)
                                 ? ""
                                 : ": it was recorded with model " + ModelList(models_) +
                                       ", not '" + asked.model + "'";
      throw WriteFailure("llm: replay file " + path_ + " has no answer for this request (key " +
                         key.substr(0, 12) + "...)" + recorded);
    }
    return found->second;
  }

 private:
  const std::string path_;
  const Answers answers_;
  const std::set<std::string> models_;
  const std::string model_;  // for requests that name none
};

// A file that lines are appended to, each with write(2) on a descriptor opened O_APPEND: the
// lines of concurrent writers (threads or processes) do not interleave, and a line is in the
// file, not in a buffer, once Append returns.
class AppendFile {
 public:
  // makes missing folders; InputError when the file cannot be opened
  explicit AppendFile(const std::string& path) : path_(path) {
    std::error_code error;
    fs::path folder = fs::path(path).parent_path();
    if (!folder.empty()) fs::create_directories(folder, error);
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      throw InputError("cannot open cache file '" + path +
                       "' for appending: " + SystemMessage(errno));
    }
  }
  ~AppendFile() { ::close(fd_); }
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  void Append(const std::string& text) {
    for (size_t done = 0; done < text.size();) {
      ssize_t wrote = ::write(fd_, text.data() + done, text.size() - done);
      if (wrote < 0 && errno == EINTR) continue;
      if (wrote < 0) {
        throw Error("cannot append to cache file '" + path_ + "': " + SystemMessage(errno));
      }
      done += static_cast<size_t>(wrote);
    }
  }

 private:
  const std::string path_;
  int fd_ = -1;
};

// the records of a cache file, a torn last line cut off so that appending starts a clean line
RecordFile OpenCache(const std::string& path) {
  std::error_code error;
  if (!fs::exists(path, error)) return {};
  RecordFile file = ReadRecords(path, "cache file");
  if (file.intact_bytes < fs::file_size(path)) fs::resize_file(path, file.intact_bytes);
  return file;
}

class CachingWriter : public ProgramWriter {
 public:
  CachingWriter(std::unique_ptr<ProgramWriter> inner, const std::string& path)
      : inner_(std::move(inner)), records_(OpenCache(path)), file_(path) {
    if (records_.open_last_line) file_.Append("\n");
  }

  std::string name() const override { return inner_->name(); }

  Answer Write(const Request& request) override {
    const std::string key = RequestKey(request);
    if (std::optional<Answer> recorded = Recorded(key)) return *recorded;
    // the live call runs unlocked, so each worker waits for its own answer only
    Answer answer = inner_->Write(request);
    std::lock_guard lock(mutex_);
    // a worker that asked the same meanwhile was recorded first: its answer is what a replay gives
    auto found = records_.answers.find(key);
    if (found != records_.answers.end()) return found->second;
    file_.Append(RecordLine(request, key, answer));
    records_.answers.emplace(key, answer);
    return answer;
  }

 private:
  std::optional<Answer> Recorded(const std::string& key) {
    std::lock_guard lock(mutex_);
    auto found = records_.answers.find(key);
    if (found == records_.answers.end()) return std::nullopt;
    return found->second;
  }

  const std::unique_ptr<ProgramWriter> inner_;
  std::mutex mutex_;
  RecordFile records_;
  AppendFile file_;
};

}  // namespace

std::unique_ptr<ProgramWriter> MakeReplayWriter(const WriterOptions& options) {
  if (options.replay_file.empty()) {
    throw InputError("the replay planner needs a file of recorded answers: give --replay FILE");
  }
  RecordFile file = ReadRecords(options.replay_file, "replay file");
  std::string model = ReplayModel(options.replay_file, options.model, file.models);
  return std::make_unique<ReplayWriter>(options.replay_file, std::move(file), std::move(model));
}

std::unique_ptr<ProgramWriter> MakeCachingWriter(std::unique_ptr<ProgramWriter> inner,
                                                 const std::string& cache_file) {
  if (cache_file.empty()) throw InputError("--llm-cache needs a file name");
  return std::make_unique<CachingWriter>(std::move(inner), cache_file);
}

}  // namespace i2a::llm
