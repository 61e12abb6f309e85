// Spoken instructions for tests, synthesised by espeak-ng (Debian's espeak-ng): the text is
// spoken into a temporary WAV file, read back and removed. Header-only; tests only.
//
//   speech::Audio a = speech::Speak("Put the red heart into the green bowl.", "en-gb", 170);
#pragma once

#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "i2a/core/error.h"
#include "i2a/speech/audio.h"

extern char** environ;

namespace i2a::speech {

// `text` spoken by espeak-ng in `voice` ("en-us", "en-gb", "en-us+f3") at `words_per_minute`
inline Audio Speak(const std::string& text, const std::string& voice, int words_per_minute) {
  std::string path = (std::filesystem::temp_directory_path() / "i2a-speak-XXXXXX.wav").string();
  int fd = mkstemps(path.data(), 4);
  if (fd < 0) throw Error("cannot make a temporary file for espeak-ng");
  close(fd);
  std::string speed = std::to_string(words_per_minute);
  std::vector<std::string> args = {"espeak-ng", "-v", voice, "-s", speed, "-w", path, "--", text};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  int status = 0;
  bool ran = posix_spawnp(&pid, "espeak-ng", nullptr, nullptr, argv.data(), environ) == 0 &&
             waitpid(pid, &status, 0) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!ran) {
    std::filesystem::remove(path);
    throw Error("espeak-ng failed to speak '" + text + "' (is espeak-ng installed?)");
  }
  Audio audio = ReadWav(path);
  std::filesystem::remove(path);
  return audio;
}

}  // namespace i2a::speech
