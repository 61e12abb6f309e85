// Audio as the recognisers take it: 16 kHz mono 16-bit samples, read from a WAV file.
//
// `ReadWav` accepts RIFF WAVE files of integer PCM (8, 16, 24 or 32 bits) or IEEE float (32 or
// 64 bits), plain or WAVE_FORMAT_EXTENSIBLE, of 1 to 8 channels at 8 to 192 kHz: channels are
// averaged into one and other rates resampled to 16 kHz (libsoxr). Anything else (not WAV,
// another encoding, no samples, longer than 30 s) is refused with an InputError naming the file
// and what is accepted.
//
//   speech::Audio a = speech::ReadWav("put.wav");   // InputError: "put.wav is 41.2 s long ..."
//   a.samples.size() / speech::kSampleRate          // seconds
//   std::string bytes = speech::EncodeWav(a);        // for a transcription server
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace i2a::speech {

inline constexpr int kSampleRate = 16000;
// a spoken instruction is a sentence or two; a longer file is not one
inline constexpr double kMaxSeconds = 30;

struct Audio {
  std::vector<int16_t> samples;  // mono, kSampleRate
  double seconds() const { return static_cast<double>(samples.size()) / kSampleRate; }
};

// reads and converts the WAV file at `path`
Audio ReadWav(const std::string& path);
// the same for the bytes of a WAV file; `name` names it in errors
Audio ParseWav(std::string_view bytes, const std::string& name);
// a 16 kHz mono 16-bit PCM WAV file holding `audio`
std::string EncodeWav(const Audio& audio);

}  // namespace i2a::speech
