// The trace page of one episode: DIR/index.html with its images beside it (PNGs and the
// animation, episode.gif), self-contained: no script, no style or image from elsewhere. It shows
// the outcome and failure reason, the instruction with its prompt images inline, the first top
// and front views, each attempt's program with the result of every API call beside its line and
// the error that sent it back, each segmentation's masks numbered as the program got them, each
// retrieval's crops with their scores and the one chosen, each check with the masks it looked at
// and its verdict, the program's verify() verdict with what the robot saw and the follow-up the
// writer got (the replan), each action's pick and place drawn on
// the top view it was planned from with the top and front views after it, the animation, the
// program's failure images and the timings. docs/trace.md says how to read it.
//
//   trace::WriteTrace("out/trace", recorder.trace());
//   std::string html = trace::PageHtml(trace, files);   // files: what WriteTrace wrote
#pragma once

#include <string>
#include <string_view>

#include "i2a/trace/recorder.h"

namespace i2a::trace {

// text fit for HTML element content and quoted attribute values: & < > " ' escaped
std::string EscapeHtml(std::string_view text);

// writes DIR/index.html and its images, replacing a page already there; throws Error naming
// what could not be written
void WriteTrace(const std::string& dir, const Trace& trace);

}  // namespace i2a::trace
