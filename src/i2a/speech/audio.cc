#include "i2a/speech/audio.h"

#include <soxr.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "i2a/core/error.h"

namespace i2a::speech {
namespace {

constexpr uint16_t kPcm = 1;
constexpr uint16_t kFloat = 3;
constexpr uint16_t kExtensible = 0xFFFE;
constexpr int kMinRate = 8000, kMaxRate = 192000;
constexpr int kMaxChannels = 8;
// 30 s at the largest format accepted that people record (192 kHz stereo, 32 bits) is 46 MB;
// a bigger file is not a spoken instruction and is not read into memory
constexpr uintmax_t kMaxFileBytes = 64u << 20;

const char* const kAccepted =
    "accepted: WAV of integer PCM (8, 16, 24 or 32 bits) or float (32 or 64 bits)";

[[noreturn]] void Refuse(const std::string& name, const std::string& why) {
  throw InputError(name + ": " + why);
}

uint16_t U16(std::string_view b, size_t at) {
  return static_cast<uint16_t>(static_cast<unsigned char>(b[at]) |
                               static_cast<unsigned char>(b[at + 1]) << 8);
}

uint32_t U32(std::string_view b, size_t at) {
  return static_cast<uint32_t>(U16(b, at)) | static_cast<uint32_t>(U16(b, at + 2)) << 16;
}

struct Format {
  uint16_t encoding = 0;  // kPcm or kFloat (an extensible file's sub-format)
  int channels = 0;
  int rate = 0;
  int bits = 0;
  int frame_bytes() const { return channels * bits / 8; }
};

std::string EncodingName(uint16_t tag) {
  switch (tag) {
    case 2:
      return "ADPCM (format 2)";
    case 6:
      return "A-law (format 6)";
    case 7:
      return "mu-law (format 7)";
    case 0x55:
      return "MP3 (format 85)";
    default:
      return "format " + std::to_string(tag);
  }
}

// the fmt chunk's body, checked against what this reads
Format ParseFormat(std::string_view body, const std::string& name) {
  if (body.size() < 16) Refuse(name, "the WAV fmt chunk is cut short");
  Format f;
  f.encoding = U16(body, 0);
  f.channels = U16(body, 2);
  f.rate = static_cast<int>(std::min<uint32_t>(U32(body, 4), 1u << 30));
  f.bits = U16(body, 14);
  // WAVE_FORMAT_EXTENSIBLE names the encoding in the first two bytes of its sub-format GUID
  if (f.encoding == kExtensible) {
    if (body.size() < 26) Refuse(name, "the WAV extensible fmt chunk is cut short");
    f.encoding = U16(body, 24);
  }
  bool pcm = f.encoding == kPcm && (f.bits == 8 || f.bits == 16 || f.bits == 24 || f.bits == 32);
  bool real = f.encoding == kFloat && (f.bits == 32 || f.bits == 64);
  if (!pcm && !real) {
    std::string what =
        f.encoding == kPcm || f.encoding == kFloat
            ? std::to_string(f.bits) + "-bit " + (f.encoding == kPcm ? "integer PCM" : "float")
            : EncodingName(f.encoding);
    Refuse(name, "WAV encoding " + what + " is not supported; " + kAccepted);
  }
  if (f.channels < 1 || f.channels > kMaxChannels) {
    Refuse(name, std::to_string(f.channels) + " channels; accepted: 1 to " +
                     std::to_string(kMaxChannels));
  }
  if (f.rate < kMinRate || f.rate > kMaxRate) {
    Refuse(name, "sample rate " + std::to_string(f.rate) + " Hz; accepted: " +
                     std::to_string(kMinRate) + " to " + std::to_string(kMaxRate) + " Hz");
  }
  return f;
}

// one sample at `p` as a float in [-1, 1]
float Sample(const char* p, const Format& f) {
  if (f.encoding == kFloat) {
    if (f.bits == 32) {
      float v;
      std::memcpy(&v, p, 4);
      return std::isfinite(v) ? std::clamp(v, -1.0f, 1.0f) : 0.0f;
    }
    double v;
    std::memcpy(&v, p, 8);
    return std::isfinite(v) ? static_cast<float>(std::clamp(v, -1.0, 1.0)) : 0.0f;
  }
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  switch (f.bits) {
    case 8:  // unsigned, centred on 128
      return (static_cast<int>(u[0]) - 128) / 128.0f;
    case 16:
      return static_cast<int16_t>(u[0] | u[1] << 8) / 32768.0f;
    case 24: {
      int32_t v = static_cast<int32_t>(static_cast<uint32_t>(u[0]) << 8 |
                                       static_cast<uint32_t>(u[1]) << 16 |
                                       static_cast<uint32_t>(u[2]) << 24);
      return static_cast<float>(v / 2147483648.0);
    }
    default: {
      int32_t v =
          static_cast<int32_t>(u[0] | u[1] << 8 | u[2] << 16 | static_cast<uint32_t>(u[3]) << 24);
      return static_cast<float>(v / 2147483648.0);
    }
  }
}

// the frames of `data`, their channels averaged
std::vector<float> MixToMono(std::string_view data, const Format& f) {
  size_t frames = data.size() / f.frame_bytes();
  std::vector<float> out(frames);
  const int sample_bytes = f.bits / 8;
  for (size_t i = 0; i < frames; ++i) {
    const char* frame = data.data() + i * f.frame_bytes();
    float sum = 0;
    for (int c = 0; c < f.channels; ++c) sum += Sample(frame + c * sample_bytes, f);
    out[i] = sum / static_cast<float>(f.channels);
  }
  return out;
}

std::vector<float> Resample(const std::vector<float>& in, int rate, const std::string& name) {
  if (rate == kSampleRate) return in;
  std::vector<float> out(
      static_cast<size_t>(std::ceil(static_cast<double>(in.size()) * kSampleRate / rate) + 16));
  size_t done = 0;
  soxr_io_spec_t io = soxr_io_spec(SOXR_FLOAT32_I, SOXR_FLOAT32_I);
  soxr_quality_spec_t quality = soxr_quality_spec(SOXR_HQ, 0);
  soxr_error_t error = soxr_oneshot(rate, kSampleRate, 1, in.data(), in.size(), nullptr, out.data(),
                                    out.size(), &done, &io, &quality, nullptr);
  if (error) throw Error("resampling " + name + " failed: " + error);
  out.resize(done);
  return out;
}

std::vector<int16_t> ToInt16(const std::vector<float>& in) {
  std::vector<int16_t> out(in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    out[i] = static_cast<int16_t>(std::lround(std::clamp(in[i], -1.0f, 32767.0f / 32768) * 32768));
  }
  return out;
}

void PutU16(std::string& out, uint16_t v) {
  out += static_cast<char>(v & 0xFF);
  out += static_cast<char>(v >> 8);
}

void PutU32(std::string& out, uint32_t v) {
  PutU16(out, static_cast<uint16_t>(v & 0xFFFF));
  PutU16(out, static_cast<uint16_t>(v >> 16));
}

}  // namespace

Audio ParseWav(std::string_view bytes, const std::string& name) {
  if (bytes.empty()) throw InputError(name + " is empty (0 bytes); " + kAccepted);
  if (bytes.size() < 12 || bytes.substr(0, 4) != "RIFF" || bytes.substr(8, 4) != "WAVE") {
    throw InputError(name + " is not a WAV file (it does not start with RIFF....WAVE); " +
                     kAccepted);
  }
  std::optional<Format> format;
  std::optional<std::string_view> data;
  for (size_t at = 12; at + 8 <= bytes.size() && !data;) {
    std::string_view id = bytes.substr(at, 4);
    size_t size = U32(bytes, at + 4);
    // a writer that streams to a pipe cannot know the data size and writes a placeholder: the
    // bytes the file holds are taken
    std::string_view body = bytes.substr(at + 8, std::min(size, bytes.size() - at - 8));
    if (id == "fmt ") format = ParseFormat(body, name);
    if (id == "data") {
      if (!format) Refuse(name, "the WAV data chunk comes before its fmt chunk");
      data = body;
    }
    at += 8 + size + (size & 1);  // chunks are padded to an even size
  }
  if (!format) Refuse(name, "the WAV file has no fmt chunk");
  if (!data) Refuse(name, "the WAV file has no data chunk");
  size_t frames = data->size() / format->frame_bytes();
  if (frames == 0) throw InputError(name + " holds no audio (0 samples)");
  double seconds = static_cast<double>(frames) / format->rate;
  if (seconds > kMaxSeconds) {
    std::ostringstream s;
    s.precision(1);
    s << std::fixed << seconds;
    throw InputError(name + " is " + s.str() + " s long; a spoken instruction may be at most " +
                     std::to_string(static_cast<int>(kMaxSeconds)) + " s");
  }
  return {ToInt16(Resample(MixToMono(*data, *format), format->rate, name))};
}

Audio ReadWav(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError("cannot read audio file '" + path + "' (it is a folder)");
  }
  uintmax_t size = std::filesystem::file_size(path, error);
  if (error) throw InputError("cannot read audio file '" + path + "' (" + error.message() + ")");
  if (size > kMaxFileBytes) {
    throw InputError(path + " is " + std::to_string(size >> 20) +
                     " MiB; a spoken instruction of at most 30 s is far smaller");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read audio file '" + path + "'");
  std::stringstream bytes;
  bytes << in.rdbuf();
  return ParseWav(bytes.str(), path);
}

std::string EncodeWav(const Audio& audio) {
  const uint32_t data_bytes = static_cast<uint32_t>(audio.samples.size() * 2);
  std::string out = "RIFF";
  PutU32(out, 36 + data_bytes);
  out += "WAVEfmt ";
  PutU32(out, 16);
  PutU16(out, kPcm);
  PutU16(out, 1);  // channels
  PutU32(out, kSampleRate);
  PutU32(out, kSampleRate * 2);  // bytes per second
  PutU16(out, 2);                // bytes per frame
  PutU16(out, 16);               // bits per sample
  out += "data";
  PutU32(out, data_bytes);
  for (int16_t s : audio.samples) PutU16(out, static_cast<uint16_t>(s));
  return out;
}

}  // namespace i2a::speech
