// i2a_pointing_clicks TASK LEVEL SEED: the pixels (row, col) of the first top view that the
// simulated pointing user (agent/pointing.h) clicks for the episode, one per object the
// instruction points at, in its order, as JSON. The web UI's browser test clicks them: the
// true positions come from the test's side, never from the server.
#include <cstdio>
#include <exception>
#include <string>

#include "i2a/agent/pointing.h"
#include "i2a/core/json.h"
#include "i2a/tasks/episode.h"
#include "i2a/tasks/task.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: i2a_pointing_clicks TASK LEVEL SEED\n");
    return 2;
  }
  try {
    uint64_t seed = std::stoull(argv[3]);
    i2a::tasks::EpisodeSpec spec =
        i2a::tasks::FindTask(argv[1]).Sample(i2a::assets::ParseLevel(argv[2]), seed);
    i2a::tasks::Episode episode(spec, {});
    i2a::Json clicks = i2a::Json::array();
    for (const i2a::perception::Point& p : i2a::agent::SimulatedClicks(
             spec, episode.world().Observe(i2a::world::ViewName::kTop), seed)) {
      clicks.push_back({{"row", p.row}, {"col", p.col}});
    }
    std::printf("%s\n", clicks.dump().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
