// The runs' trace folders of `i2a serve` (DIR/SESSION/RUN/, web/server.h), kept to the newest
// `max_traces` so that a server left running does not fill its disk: after each run the oldest
// run folders beyond the limit are removed (by their pages' write time), then the session
// folders left empty. Only folders the server makes are touched (16 hex digits / a number).
//
//   web::TraceFolders traces("out/serve", 1000);
//   traces.Prune();    // after a run wrote out/serve/0123456789abcdef/7/index.html
#pragma once

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace i2a::web {

class TraceFolders {
 public:
  TraceFolders(std::filesystem::path root, size_t max_traces)
      : root_(std::move(root)), max_traces_(max_traces) {}

  // the run folders under the root, oldest first
  std::vector<std::filesystem::path> Runs() const;
  // removes the oldest run folders beyond the limit; returns how many went. Thread-safe.
  size_t Prune();

 private:
  std::filesystem::path root_;
  size_t max_traces_;
  std::mutex mutex_;
};

}  // namespace i2a::web
