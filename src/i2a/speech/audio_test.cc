#include "i2a/speech/audio.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "i2a/core/error.h"

namespace i2a::speech {
namespace {

using ::testing::HasSubstr;

void PutLe(std::string& out, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFF);
}

// a WAV file of `frames` frames of a 440 Hz tone at half scale, in the given layout
std::string ToneWav(int rate, int channels, int bits, uint16_t tag, size_t frames,
                    bool extensible = false) {
  std::string data;
  for (size_t i = 0; i < frames; ++i) {
    double v = 0.5 * std::sin(2 * M_PI * 440 * static_cast<double>(i) / rate);
    for (int c = 0; c < channels; ++c) {
      if (tag == 3 && bits == 32) {
        float f = static_cast<float>(v);
        uint32_t u;
        std::memcpy(&u, &f, 4);
        PutLe(data, u, 4);
      } else if (tag == 3) {
        uint64_t u;
        std::memcpy(&u, &v, 8);
        PutLe(data, u, 8);
      } else if (bits == 8) {
        PutLe(data, static_cast<uint64_t>(std::lround(128 + v * 127)), 1);
      } else {
        int64_t s = std::llround(v * (std::pow(2.0, bits - 1) - 1));
        PutLe(data, static_cast<uint64_t>(s), bits / 8);
      }
    }
  }
  std::string fmt;
  PutLe(fmt, extensible ? 0xFFFE : tag, 2);
  PutLe(fmt, channels, 2);
  PutLe(fmt, rate, 4);
  PutLe(fmt, static_cast<uint64_t>(rate) * channels * bits / 8, 4);
  PutLe(fmt, channels * bits / 8, 2);
  PutLe(fmt, bits, 2);
  if (extensible) {
    PutLe(fmt, 22, 2);    // extension size
    PutLe(fmt, bits, 2);  // valid bits
    PutLe(fmt, 0, 4);     // channel mask
    PutLe(fmt, tag, 2);   // the sub-format GUID starts with the format tag
    fmt += std::string("\x00\x00\x00\x00\x10\x00\x80\x00\x00\xAA\x00\x38\x9B\x71", 14);
  }
  std::string wav = "RIFF";
  PutLe(wav, 4 + 8 + fmt.size() + 8 + data.size(), 4);
  wav += "WAVEfmt ";
  PutLe(wav, fmt.size(), 4);
  wav += fmt;
  // a chunk this reader skips, of odd size (chunks are padded to even sizes)
  wav += "LIST";
  PutLe(wav, 3, 4);
  wav += std::string("abc\0", 4);
  wav += "data";
  PutLe(wav, data.size(), 4);
  return wav + data;
}

double Rms(const Audio& a) {
  double sum = 0;
  for (int16_t s : a.samples) sum += static_cast<double>(s) * s;
  return std::sqrt(sum / static_cast<double>(a.samples.size())) / 32768;
}

std::string InputErrorOf(const std::string& bytes) {
  try {
    ParseWav(bytes, "x.wav");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Audio, EncodesAndReadsBack16kMono) {
  Audio a;
  for (int i = 0; i < 1600; ++i) a.samples.push_back(static_cast<int16_t>(i * 37 - 30000));
  Audio back = ParseWav(EncodeWav(a), "x.wav");
  EXPECT_EQ(back.samples, a.samples);
  EXPECT_DOUBLE_EQ(back.seconds(), 0.1);
}

TEST(Audio, ConvertsRatesChannelsAndEncodings) {
  struct Case {
    int rate, channels, bits;
    uint16_t tag;
    bool extensible;
  };
  for (const Case& c :
       {Case{16000, 1, 16, 1, false}, Case{22050, 1, 16, 1, false}, Case{44100, 2, 16, 1, false},
        Case{48000, 2, 24, 1, true}, Case{8000, 1, 8, 1, false}, Case{32000, 1, 32, 1, false},
        Case{44100, 1, 32, 3, false}, Case{96000, 6, 64, 3, true}}) {
    SCOPED_TRACE(std::to_string(c.rate) + " Hz, " + std::to_string(c.channels) + " channels, " +
                 std::to_string(c.bits) + " bits");
    Audio a =
        ParseWav(ToneWav(c.rate, c.channels, c.bits, c.tag, c.rate / 2, c.extensible), "tone.wav");
    EXPECT_NEAR(a.seconds(), 0.5, 0.002);
    // a sine of amplitude 0.5 has an RMS of 0.354, whatever the layout it came in
    EXPECT_NEAR(Rms(a), 0.5 / std::sqrt(2.0), 0.01);
  }
}

TEST(Audio, RefusesWhatIsNotAnInstructionRecording) {
  EXPECT_THAT(InputErrorOf(""), HasSubstr("x.wav is empty"));
  EXPECT_THAT(InputErrorOf("ID3\x03 an mp3 file........"), HasSubstr("not a WAV file"));
  std::string tone = ToneWav(16000, 1, 16, 1, 1600);
  EXPECT_THAT(InputErrorOf(tone.substr(0, 12)), HasSubstr("no fmt chunk"));
  EXPECT_THAT(InputErrorOf(tone.substr(0, tone.find("LIST"))), HasSubstr("no data chunk"));
  EXPECT_THAT(InputErrorOf(ToneWav(16000, 1, 16, 1, 0)), HasSubstr("holds no audio"));
  EXPECT_THAT(InputErrorOf(ToneWav(8000, 1, 8, 6, 100)),
              ::testing::AllOf(HasSubstr("A-law"), HasSubstr("accepted")));
  EXPECT_THAT(InputErrorOf(ToneWav(16000, 1, 12, 1, 100)), HasSubstr("12-bit integer PCM"));
  EXPECT_THAT(InputErrorOf(ToneWav(4000, 1, 16, 1, 100)), HasSubstr("sample rate 4000 Hz"));
  EXPECT_THAT(InputErrorOf(ToneWav(16000, 9, 16, 1, 100)), HasSubstr("9 channels"));
  EXPECT_THAT(InputErrorOf(ToneWav(8000, 1, 8, 1, 8000 * 31)),
              ::testing::AllOf(HasSubstr("31.0 s long"), HasSubstr("at most 30 s")));
}

TEST(Audio, TakesTheBytesOfAStreamedDataChunk) {
  // a writer streaming to a pipe puts a placeholder where the data size goes
  std::string wav = ToneWav(16000, 1, 16, 1, 1600);
  size_t size_at = wav.rfind("data") + 4;
  wav.replace(size_at, 4, "\x00\xF0\xFF\x7F", 4);
  EXPECT_NEAR(ParseWav(wav, "x.wav").seconds(), 0.1, 1e-9);
}

TEST(Audio, ReadsFilesAndNamesTheOnesItCannotRead) {
  std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "i2a_audio_test";
  std::filesystem::create_directories(dir);
  std::string path = (dir / "tone.wav").string();
  std::ofstream(path, std::ios::binary) << ToneWav(22050, 2, 16, 1, 22050);
  EXPECT_NEAR(ReadWav(path).seconds(), 1.0, 0.002);
  auto error = [](const std::string& p) {
    try {
      ReadWav(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_THAT(error((dir / "missing.wav").string()), HasSubstr("cannot read audio file"));
  EXPECT_THAT(error(dir.string()), HasSubstr("it is a folder"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace i2a::speech
