#include "i2a/llm/angles.h"

#include <cmath>
#include <map>
#include <sstream>
#include <utility>

namespace i2a::llm {
namespace {

const std::map<std::string, int>& NumberWords() {
  static const std::map<std::string, int> words = {
      {"zero", 0},     {"one", 1},      {"two", 2},        {"three", 3},     {"four", 4},
      {"five", 5},     {"six", 6},      {"seven", 7},      {"eight", 8},     {"nine", 9},
      {"ten", 10},     {"eleven", 11},  {"twelve", 12},    {"thirteen", 13}, {"fourteen", 14},
      {"fifteen", 15}, {"sixteen", 16}, {"seventeen", 17}, {"eighteen", 18}, {"nineteen", 19},
      {"twenty", 20},  {"thirty", 30},  {"forty", 40},     {"fifty", 50},    {"sixty", 60},
      {"seventy", 70}, {"eighty", 80},  {"ninety", 90}};
  return words;
}

bool IsUnit(const Token& t, bool* radians) {
  if (t.Is("degrees") || t.Is("degree") || t.Is("deg")) {
    *radians = false;
    return true;
  }
  if (t.Is("radians") || t.Is("radian") || t.Is("rad")) {
    *radians = true;
    return true;
  }
  return false;
}

// units of what is no angle: "rotate it 30 meters" names no rotation
bool IsOtherUnit(const Token& t) {
  static const char* const kUnits[] = {
      "meter",  "meters",  "metre",  "metres",  "cm",      "centimeter", "centimeters",
      "mm",     "inch",    "inches", "foot",    "feet",    "ft",         "millimeters",
      "second", "seconds", "minute", "minutes", "percent", "centimetre", "centimetres"};
  return IsWordOf(t, kUnits);
}

std::string Number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

}  // namespace

std::optional<double> NumberInWords(const Tokens& t, size_t i, size_t* used) {
  double value = 0;
  bool any = false;
  size_t k = i;
  for (; k < t.size(); ++k) {
    if (t[k].kind != Token::Kind::kWord) break;
    auto it = NumberWords().find(t[k].text);
    if (it != NumberWords().end()) {
      value += it->second;
    } else if (t[k].text == "hundred") {
      value = (any ? value : 1) * 100;
    } else if (t[k].text == "a" && !any && k + 1 < t.size() && t[k + 1].Is("hundred")) {
      continue;  // "a hundred"
    } else if (t[k].text == "and" && any) {
      continue;
    } else {
      break;
    }
    any = true;
  }
  if (!any) return std::nullopt;
  *used = k - i;
  return value;
}

namespace {

// the fraction a word of parts at t[i] says, with its numerator before it if any ("a third",
// "two thirds"), as numerator and parts, or nothing
std::optional<std::pair<double, double>> PartOf(const Tokens& t, size_t i) {
  static const std::pair<const char*, double> kParts[] = {
      {"half", 2},     {"halves", 2},  {"third", 3},    {"thirds", 3},   {"quarter", 4},
      {"quarters", 4}, {"fifth", 5},   {"fifths", 5},   {"sixth", 6},    {"sixths", 6},
      {"eighth", 8},   {"eighths", 8}, {"twelfth", 12}, {"twelfths", 12}};
  double parts = 0;
  for (const auto& [word, n] : kParts) {
    if (t[i].Is(word)) parts = n;
  }
  if (parts == 0) return std::nullopt;
  double numerator = 1;
  size_t used = 0;
  if (i > 0 && t[i - 1].kind == Token::Kind::kNumber) {
    numerator = t[i - 1].number;
  } else if (i > 0) {
    if (std::optional<double> n = NumberInWords(t, i - 1, &used); n && used == 1) numerator = *n;
  }
  return std::pair{numerator, parts};
}

// "a quarter turn", "a third of a turn", "two thirds of a rotation": a fraction of a full turn at
// t[i] (its numerator, if any, before it), in degrees
std::optional<double> FractionOfTurn(const Tokens& t, size_t i, size_t to) {
  static const char* const kBetween[] = {"of", "a", "an", "full"};
  static const char* const kTurns[] = {"turn", "turns", "rotation", "revolution", "circle"};
  std::optional<std::pair<double, double>> part = PartOf(t, i);
  if (!part) return std::nullopt;
  size_t k = i + 1;
  while (k < to && IsWordOf(t[k], kBetween)) ++k;
  if (k >= to || !IsWordOf(t[k], kTurns)) return std::nullopt;
  return 360.0 * part->first / part->second;
}

}  // namespace

std::optional<Angle> FindAngle(const Tokens& t, size_t from, size_t to, size_t* at) {
  std::optional<Angle> angle;
  for (size_t i = from; i < to && !angle; ++i) {
    size_t used = 0;
    std::optional<double> n;
    if (t[i].kind == Token::Kind::kNumber) {
      n = t[i].number;
      used = 1;
    } else {
      n = NumberInWords(t, i, &used);
    }
    size_t next = i + used;
    bool negative =
        i > 0 && (t[i - 1].IsPunct('-') || t[i - 1].Is("negative") || t[i - 1].Is("minus"));
    if (t[i].Is("pi") || (n && next < to && t[next].Is("pi")) ||
        (n && next + 1 < to && t[next].IsPunct('*') && t[next + 1].Is("pi"))) {
      // a multiple of pi, maybe divided: "2 pi / 3", "pi/2"
      double factor = n.value_or(1);
      size_t k = t[i].Is("pi") ? i + 1 : (t[next].Is("pi") ? next + 1 : next + 2);
      double divisor = 1;
      if (k + 1 < to && (t[k].IsPunct('/') || t[k].Is("over")) &&
          t[k + 1].kind == Token::Kind::kNumber) {
        divisor = t[k + 1].number;
        k += 2;
      }
      if (divisor == 0) CannotRead("an angle divided by zero");
      // "two thirds of pi", "a quarter of pi": the fraction said before "of pi"
      if (t[i].Is("pi") && i >= 2 && t[i - 1].Is("of")) {
        if (std::optional<std::pair<double, double>> part = PartOf(t, i - 2)) {
          factor = part->first;
          divisor = part->second;
          *at = i - 2;
        }
      }
      std::string written = factor == 1 ? "math.pi" : Number(factor) + " * math.pi";
      if (divisor != 1) written += " / " + Number(divisor);
      angle = Angle{factor * M_PI / divisor, true, written};
      *at = i;
    } else if (n) {
      bool radians = false;
      if (next < to && IsOtherUnit(t[next])) {
        CannotRead("'" + Join(t, i, next + 1) + "' is no angle (degrees or radians)");
      }
      if (next < to && IsUnit(t[next], &radians)) {
        angle = Angle{*n, radians, Number(*n)};
      } else if (t[i].kind == Token::Kind::kNumber) {
        angle = Angle{*n, false, Number(*n)};  // VIMA's angles are degrees
      } else {
        continue;
      }
      if (negative) {
        angle->value = -angle->value;
        angle->written = "-" + angle->written;
      }
      *at = negative ? i - 1 : i;
    } else if (std::optional<double> turn = FractionOfTurn(t, i, to)) {
      angle = Angle{*turn, false, Number(*turn)};
      *at = i;
    }
  }
  if (!angle) return std::nullopt;
  for (size_t i = from; i < to; ++i) {
    bool anti = t[i].Is("anticlockwise") || t[i].Is("counterclockwise") ||
                ((t[i].Is("counter") || t[i].Is("anti")) && i + 1 < to && t[i + 1].Is("clockwise"));
    if (anti) {
      angle->value = -angle->value;
      angle->written = angle->written[0] == '-' ? angle->written.substr(1) : "-" + angle->written;
      break;
    }
  }
  return angle;
}

}  // namespace i2a::llm
