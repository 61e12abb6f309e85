// Animated GIFs (giflib): frames of the same size, each reduced to its own 256-colour palette,
// looping forever; what a browser plays without any script.
//
//   trace::WriteGif("episode.gif", frames, /*delay_cs=*/8);
//   int n = trace::CountGifFrames("episode.gif");
#pragma once

#include <string>
#include <vector>

#include "i2a/core/image.h"

namespace i2a::trace {

// writes RGB frames (all of one size, at least one) shown `delay_cs` hundredths of a second each,
// the last one `last_delay_cs`; throws Error naming the path when it cannot
void WriteGif(const std::string& path, const std::vector<Image>& frames, int delay_cs,
              int last_delay_cs);
// the number of frames of a GIF file; throws InputError naming the path when it is not one
int CountGifFrames(const std::string& path);

}  // namespace i2a::trace
