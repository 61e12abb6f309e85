#include "i2a/web/trace_folders.h"

#include <algorithm>

namespace i2a::web {
namespace fs = std::filesystem;
namespace {

bool IsSessionName(const std::string& name) {
  return name.size() == 16 && std::all_of(name.begin(), name.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

bool IsRunName(const std::string& name) {
  return !name.empty() && name.size() <= 9 &&
         std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; });
}

struct RunFolder {
  fs::file_time_type written;
  fs::path path;
};

}  // namespace

std::vector<fs::path> TraceFolders::Runs() const {
  std::vector<RunFolder> runs;
  std::error_code ec;
  for (const fs::directory_entry& session : fs::directory_iterator(root_, ec)) {
    if (!session.is_directory(ec) || !IsSessionName(session.path().filename().string())) continue;
    for (const fs::directory_entry& run : fs::directory_iterator(session.path(), ec)) {
      if (!run.is_directory(ec) || !IsRunName(run.path().filename().string())) continue;
      // a run still going has no page yet: it counts as the newest
      fs::file_time_type written = fs::last_write_time(run.path() / "index.html", ec);
      if (ec) written = fs::file_time_type::max();
      runs.push_back({written, run.path()});
    }
  }
  std::sort(runs.begin(), runs.end(), [](const RunFolder& a, const RunFolder& b) {
    return a.written != b.written ? a.written < b.written : a.path < b.path;
  });
  std::vector<fs::path> out;
  for (RunFolder& r : runs) out.push_back(std::move(r.path));
  return out;
}

size_t TraceFolders::Prune() {
  std::lock_guard lock(mutex_);
  std::vector<fs::path> runs = Runs();
  if (runs.size() <= max_traces_) return 0;
  size_t removed = runs.size() - max_traces_;
  std::error_code ec;
  for (size_t i = 0; i < removed; ++i) {
    fs::remove_all(runs[i], ec);
    // the session's folder goes with its last run (remove() leaves one that is not empty)
    fs::remove(runs[i].parent_path(), ec);
  }
  return removed;
}

}  // namespace i2a::web
