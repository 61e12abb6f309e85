#include "i2a/bench/progress.h"

#include <gtest/gtest.h>

#include <sstream>

namespace i2a::bench {
namespace {

TEST(Progress, LineSaysDoneRateSpeedAndTimeLeft) {
  EXPECT_EQ(FormatProgress({.done = 0, .total = 36}, 0), "bench: 0/36 episodes");
  EXPECT_EQ(FormatProgress({.done = 12, .total = 36, .succeeded = 11}, 4),
            "bench: 12/36 episodes, 91.7% success, 3.0 episodes/s, 8 s left");
  EXPECT_EQ(FormatProgress({.done = 36, .total = 36, .succeeded = 36}, 2),
            "bench: 36/36 episodes, 100.0% success, 18 episodes/s, done in 2 s");
  // a slow remote writer: speeds below one a second keep two digits
  EXPECT_EQ(FormatProgress({.done = 3, .total = 100, .succeeded = 0}, 60),
            "bench: 3/100 episodes, 0.0% success, 0.05 episodes/s, 32 min 20 s left");
}

TEST(Progress, DurationsReadAsPeopleSayThem) {
  EXPECT_EQ(FormatDuration(0.4), "0 s");
  EXPECT_EQ(FormatDuration(59.4), "59 s");
  EXPECT_EQ(FormatDuration(185), "3 min 05 s");
  EXPECT_EQ(FormatDuration(2 * 3600 + 4 * 60 + 10), "2 h 04 min");
}

// a clock the test moves by hand
struct FakeClock {
  double now = 100;
  ProgressMeter::Clock Get() {
    return [this] { return now; };
  }
};

TEST(Progress, TerminalRewritesOneLineInPlace) {
  std::ostringstream out;
  FakeClock clock;
  {
    ProgressMeter meter(out, ProgressStyle::kTerminal, 10, clock.Get());
    meter.Update({.done = 0, .total = 4});
    clock.now += 1;
    meter.Update({.done = 1, .total = 4, .succeeded = 1});
    clock.now += 0.01;  // too soon to redraw
    meter.Update({.done = 2, .total = 4, .succeeded = 1});
    clock.now += 1;
    meter.Update({.done = 4, .total = 4, .succeeded = 3});
  }  // the destructor finishes the line
  EXPECT_EQ(out.str(),
            "\rbench: 0/4 episodes"
            "\rbench: 1/4 episodes, 100.0% success, 1.0 episodes/s, 3 s left"
            "\rbench: 4/4 episodes, 75.0% success, 2.0 episodes/s, done in 2 s\n");
}

TEST(Progress, ShorterLinesBlankWhatTheLongerLeft) {
  std::ostringstream out;
  FakeClock clock;
  ProgressMeter meter(out, ProgressStyle::kTerminal, 10, clock.Get());
  clock.now += 1;
  meter.Update({.done = 1, .total = 100, .succeeded = 1});
  std::string first = out.str();
  clock.now += 1;
  meter.Update({.done = 99, .total = 100, .succeeded = 99});
  std::string second = out.str().substr(first.size());
  EXPECT_EQ(second.size(), first.size());
  EXPECT_EQ(second.back(), ' ');
}

TEST(Progress, LogsGetAPlainLineEachIntervalAndAtTheEnd) {
  std::ostringstream out;
  FakeClock clock;
  ProgressMeter meter(out, ProgressStyle::kLines, 10, clock.Get());
  for (int done = 1; done <= 25; ++done) {
    clock.now += 1;
    meter.Update({.done = done, .total = 25, .succeeded = done});
  }
  meter.Finish();
  meter.Finish();  // once only
  EXPECT_EQ(out.str(),
            "bench: 10/25 episodes, 100.0% success, 1.0 episodes/s, 15 s left\n"
            "bench: 20/25 episodes, 100.0% success, 1.0 episodes/s, 5 s left\n"
            "bench: 25/25 episodes, 100.0% success, 1.0 episodes/s, done in 25 s\n");
}

TEST(Progress, NothingToRunPrintsNothing) {
  std::ostringstream out;
  {
    ProgressMeter meter(out, ProgressStyle::kTerminal);
    meter.Update({.done = 0, .total = 0});  // every episode was done before
  }
  { ProgressMeter meter(out, ProgressStyle::kLines); }
  EXPECT_EQ(out.str(), "");
}

}  // namespace
}  // namespace i2a::bench
