// The options of an episode from Python keyword arguments, by the command line's names with
// '_' for '-' (`prompt_style` for --prompt-style, `llm_url` for --llm-url, `preprocess=False`
// for --no-preprocess); an unknown name or a value out of the command line's range is an
// InputError that says so.
//
//   agent::EpisodeOptions o = EpisodeOptionsFrom(kwargs);   // kwargs: {"task": "rotate", ...}
#pragma once

#include <pybind11/pybind11.h>

#include "i2a/agent/episode_runner.h"

namespace i2a::python {

namespace py = pybind11;

// every name EpisodeOptionsFrom accepts
std::vector<std::string> EpisodeOptionNames();

// `kwargs` as episode options; the names in `others` are left for the caller (bench's grid)
agent::EpisodeOptions EpisodeOptionsFrom(const py::dict& kwargs,
                                         const std::vector<std::string>& others = {});

}  // namespace i2a::python
