// Internal to script/: UTF-8 helpers, so that str operations count code points like Python.
//
// Decoding is lenient (a stray byte counts as one code point) so that no input can make an
// operation fail or read out of bounds; program text is validated strictly before it runs.
//
//   utf8::Length("héllo");       // 5
//   utf8::Offsets("héllo");      // byte offset of each code point, plus the end
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace i2a::script::utf8 {

// strictly valid UTF-8 (no overlongs, no surrogates, at most U+10FFFF)
bool IsValid(std::string_view s);
// number of code points
size_t Length(std::string_view s);
// the code point starting at byte `pos`, advancing `pos` past it
uint32_t Decode(std::string_view s, size_t& pos);
void Append(std::string& out, uint32_t code_point);
// byte offset where each code point starts, followed by s.size()
std::vector<size_t> Offsets(std::string_view s);

}  // namespace i2a::script::utf8
