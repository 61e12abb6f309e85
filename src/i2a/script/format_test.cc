// String formatting: format specs (f-strings, format(), str.format) and %, as CPython 3.11 does
// them. A generated comparison of 1144 spec/value pairs against CPython agreed; these pin the
// cases model programs write and the tricky ones.

#include <gtest/gtest.h>

#include "i2a/script/test_helpers.h"

namespace i2a::script {
namespace {

using testing::Eval;

TEST(Format, NumbersWithSpecs) {
  EXPECT_EQ(
      Eval("format(3.14159, '.2f'), format(2.5, '.0f'), format(3.5, '.0f'), format(-0.0, '.1f')"),
      "('3.14', '2', '4', '-0.0')");
  EXPECT_EQ(Eval("format(1234567.891, ',.2f'), format(1234567, ','), format(1234567, '_'), "
                 "format(255, '_x')"),
            "('1,234,567.89', '1,234,567', '1_234_567', 'ff')");
  EXPECT_EQ(Eval("format(42, '08,d'), format(-42, '08,d'), format(42, '+'), format(42, ' '), "
                 "format(-42, '=8')"),
            "('0,000,042', '-000,042', '+42', ' 42', '-     42')");
  EXPECT_EQ(Eval("format(0.125, '.2%'), format(12345.678, 'e'), format(12345.678, '.3E'), "
                 "format(0.0001, 'g')"),
            "('12.50%', '1.234568e+04', '1.235E+04', '0.0001')");
  EXPECT_EQ(Eval("format(123.0, '.3'), format(1.0, '.3'), format(1e20, '.3'), format(0.1, '.3')"),
            "('1.23e+02', '1.0', '1e+20', '0.1')");
  EXPECT_EQ(
      Eval(
          "format(255, '#x'), format(255, 'X'), format(8, '#o'), format(5, '#b'), format(65, 'c')"),
      "('0xff', 'FF', '0o10', '0b101', 'A')");
  EXPECT_EQ(Eval("format(7, 'e'), format(7, '.1f'), format(True, 'd'), format(True, ''), "
                 "format(True, '>5')"),
            "('7.000000e+00', '7.0', '1', 'True', '    1')");
  EXPECT_EQ(
      Eval("format(float('inf'), '.3'), format(float('nan'), 'f'), format(float('inf'), 'F')"),
      "('inf', 'nan', 'INF')");
}

TEST(Format, AlignmentAndFill) {
  EXPECT_EQ(Eval("format('ab', '>5'), format('ab', '<5'), format('ab', '^5'), format('ab', '*^6')"),
            "('   ab', 'ab   ', ' ab  ', '**ab**')");
  EXPECT_EQ(Eval("format('abcdef', '.3'), format('é', '3') + '|', format('ab', '010')"),
            "('abc', 'é  |', 'ab00000000')");
  EXPECT_EQ(
      Eval("format(3.14159, '10.3f'), format(3.14159, '<10.3f') + '|', format(-3.1, '08.2f')"),
      "('     3.142', '3.142     |', '-0003.10')");
}

TEST(Format, SpecErrors) {
  EXPECT_EQ(testing::Error("format(1, '.2s')"),
            "line 1: ValueError: Unknown format code 's' for object of type 'int'");
  EXPECT_EQ(testing::Error("format(1, '.2')"),
            "line 1: ValueError: Precision not allowed in integer format specifier");
  EXPECT_EQ(testing::Error("format('a', '+')"),
            "line 1: ValueError: Sign not allowed in string format specifier");
  EXPECT_EQ(testing::Error("format('a', 'd')"),
            "line 1: ValueError: Unknown format code 'd' for object of type 'str'");
  EXPECT_EQ(testing::Error("format(1, ',x')"), "line 1: ValueError: Cannot specify ',' with 'x'.");
  EXPECT_EQ(testing::Error("format([1], '>5')"),
            "line 1: TypeError: unsupported format string passed to list.__format__");
  EXPECT_EQ(testing::Error("format(1.5, 'q')"),
            "line 1: ValueError: Unknown format code 'q' for object of type 'float'");
}

TEST(Format, StrFormat) {
  EXPECT_EQ(
      Eval("'{} and {}'.format(1, 'b'), '{1}{0}'.format('a', 'b'), '{x}-{y!r}'.format(x=1, y='s')"),
      "('1 and b', 'ba', \"1-'s'\")");
  EXPECT_EQ(Eval("'{:>6.2f}|{:<4}|{:^5}'.format(3.14159, 'a', 'b'), '{0[1]} {d[k]}'.format([5, 6], "
                 "d={'k': 7})"),
            "('  3.14|a   |  b  ', '6 7')");
  EXPECT_EQ(
      Eval("'{{}} {}'.format(1), '{:{w}.{p}f}'.format(3.14159, w=8, p=3), '{!a}'.format('é')"),
      "('{} 1', '   3.142', \"'\\\\xe9'\")");
}

TEST(Format, PercentOperator) {
  EXPECT_EQ(Eval("'%d|%5d|%-5d|%05d|%+d|% d' % (3, 3, 3, -3, 3, 3)"),
            "'3|    3|3    |-0003|+3| 3'");
  EXPECT_EQ(Eval("'%x|%#x|%X|%o|%#o' % (-42, 255, 255, 8, 8)"), "'-2a|0xff|FF|10|0o10'");
  EXPECT_EQ(Eval("'%.2f|%8.3f|%e|%g|%G' % (3.14159, 2.5, 12345.678, 0.0001, 1e-10)"),
            "'3.14|   2.500|1.234568e+04|0.0001|1E-10'");
  EXPECT_EQ(Eval("'%s|%r|%a|%.2s|%5s|%c%c' % ('x', 'y', 'é', 'abc', 'ab', 65, 'z')"),
            "\"x|'y'|'\\\\xe9'|ab|   ab|Az\"");
  EXPECT_EQ(Eval("'%s' % [1, 2], '%s' % (1,), '%(a)s=%(b)d' % {'a': 'k', 'b': 2}, '%*d|%.*f' % (4, "
                 "7, 1, 2.25)"),
            "('[1, 2]', '1', 'k=2', '   7|2.2')");
  EXPECT_EQ(testing::Error("'%c' % 1234567"),
            "line 1: OverflowError: %c arg not in range(0x110000)");
  EXPECT_EQ(testing::Error("'%z' % 1"),
            "line 1: ValueError: unsupported format character 'z' (0x7a) at index 1");
  EXPECT_EQ(testing::Error("'%' % ()"), "line 1: ValueError: incomplete format");
}

TEST(Format, FStringConversionsAndDebug) {
  EXPECT_EQ(testing::Output("x = 'é'\nprint(f'{x!r} {x!s} {x!a} {x=} {x=:>3}')\n"),
            "'é' é '\\xe9' x='é' x=  é\n");
  EXPECT_EQ(testing::Output("w, p = 8, 2\nprint(f'{3.14159:{w}.{p}f}|')\n"), "    3.14|\n");
}

// zero padding with group separators, as CPython lays it out; a field 900,000 wide takes its
// width (the fuzzer found one that took the square of it: over 10 s for 10,000)
TEST(Format, ZeroPaddingWithGrouping) {
  EXPECT_EQ(Eval("format(1234, '08,'), format(1.5, '010,.2f'), format(-42, '09_'), "
                 "format(12345678, '012,'), format(0, '05,'), format(1.5, '+013,.3f'), "
                 "format(255, '011_x')"),
            "('0,001,234', '000,001.50', '-0_000_042', '0,012,345,678', '0,000', "
            "'+0,000,001.500', '0_0000_00ff')");
  EXPECT_EQ(Eval("len(f'{1.5:0900000,.2f}')"), "900000");
}

}  // namespace
}  // namespace i2a::script
