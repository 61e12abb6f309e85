// Sets, hex/bin/oct, unbound methods of the built-in types and __name__: what CPython 3.11
// prints for the same expressions (with PYTHONHASHSEED=0, which the interpreter's str hash
// follows). The differential test (tests/differential_test.cc) covers them at random; these pin
// the cases that decide the order of a set's elements.

#include <gtest/gtest.h>

#include "i2a/script/test_helpers.h"

namespace i2a::script {
namespace {

using testing::Error;
using testing::Eval;
using testing::Output;

TEST(Sets, PrintAndComputeAsInCPython) {
  EXPECT_EQ(Eval(R"py({3, 1, 2})py"), R"py({1, 2, 3})py");
  EXPECT_EQ(Eval(R"py({9, 17, 1, 33, 8})py"), R"py({33, 1, 17, 8, 9})py");
  EXPECT_EQ(Eval(R"py([v for v in {9, 17, 1, 33, 8}])py"), R"py([33, 1, 8, 9, 17])py");
  EXPECT_EQ(Eval(R"py({'kiwi', 'b', 'cherry'})py"), R"py({'kiwi', 'cherry', 'b'})py");
  EXPECT_EQ(Eval(R"py({'', 'z', 'b', 'a b'})py"), R"py({'', 'z', 'b', 'a b'})py");
  EXPECT_EQ(Eval(R"py({'', 'x y', 'a b', 'q r s'})py"), R"py({'', 'a b', 'x y', 'q r s'})py");
  EXPECT_EQ(Eval(R"py(set())py"), R"py(set())py");
  EXPECT_EQ(Eval(R"py(set([5, 1, 5, 3]))py"), R"py({1, 3, 5})py");
  EXPECT_EQ(Eval(R"py(set('hello') == {'h', 'e', 'l', 'o'})py"), R"py(True)py");
  EXPECT_EQ(Eval(R"py({1, 1.0, True})py"), R"py({1})py");
  EXPECT_EQ(Eval(R"py({x % 4 for x in range(10)})py"), R"py({0, 1, 2, 3})py");
  EXPECT_EQ(Eval(R"py({*[1, 2], *(2, 3), 4})py"), R"py({1, 2, 3, 4})py");
  EXPECT_EQ(Eval(R"py({1, 2, 3} | {3, 4})py"), R"py({1, 2, 3, 4})py");
  EXPECT_EQ(Eval(R"py({1, 2, 3} & {2, 3, 4})py"), R"py({2, 3})py");
  EXPECT_EQ(Eval(R"py({1, 2, 3} - {2})py"), R"py({1, 3})py");
  EXPECT_EQ(Eval(R"py({1, 2, 3} ^ {3, 4})py"), R"py({1, 2, 4})py");
  EXPECT_EQ(Eval(R"py({1, 2} <= {1, 2, 3})py"), R"py(True)py");
  EXPECT_EQ(Eval(R"py({1, 2} < {1, 2})py"), R"py(False)py");
  EXPECT_EQ(Eval(R"py({1, 2, 3} > {1})py"), R"py(True)py");
  EXPECT_EQ(Eval(R"py({1, 2} == {2, 1})py"), R"py(True)py");
  EXPECT_EQ(Eval(R"py(2 in {1, 2})py"), R"py(True)py");
  EXPECT_EQ(Eval(R"py(len({1, 2, 2}))py"), R"py(2)py");
  EXPECT_EQ(Eval(R"py({1, 2}.union([3], (4,)))py"), R"py({1, 2, 3, 4})py");
  EXPECT_EQ(Eval(R"py({1, 2, 3}.intersection([2, 3], {3}))py"), R"py({3})py");
  EXPECT_EQ(Eval(R"py({1, 2, 3}.difference([1], {2}))py"), R"py({3})py");
  EXPECT_EQ(Eval(R"py({1, 2}.symmetric_difference([2, 3]))py"), R"py({1, 3})py");
  EXPECT_EQ(Eval(R"py({1, 2}.issubset([1, 2, 5]))py"), R"py(True)py");
  EXPECT_EQ(Eval(R"py({1, 2}.issuperset([1]))py"), R"py(True)py");
  EXPECT_EQ(Eval(R"py({1, 2}.isdisjoint({3}))py"), R"py(True)py");
  EXPECT_EQ(Eval(R"py(sorted({3, -1, 2}))py"), R"py([-1, 2, 3])py");
  EXPECT_EQ(Eval(R"py({(1, 2), (2, 1)})py"), R"py({(1, 2), (2, 1)})py");
  EXPECT_EQ(Eval(R"py({-1, -2, 0})py"), R"py({0, -1, -2})py");
  EXPECT_EQ(Eval(R"py({100, 36, 4}.symmetric_difference(list(range(6))))py"),
            R"py({0, 1, 2, 3, 36, 5, 100})py");
  EXPECT_EQ(Eval(R"py(hex(255), hex(-255), hex(0), bin(5), bin(-5), oct(8), oct(-8))py"),
            R"py(('0xff', '-0xff', '0x0', '0b101', '-0b101', '0o10', '-0o10'))py");
  EXPECT_EQ(Eval(R"py(hex(-9223372036854775807 - 1))py"), R"py('-0x8000000000000000')py");
  EXPECT_EQ(Eval(R"py(hex(True))py"), R"py('0x1')py");
  EXPECT_EQ(Eval(R"py(sorted(['b', 'A', 'c'], key=str.lower))py"), R"py(['A', 'b', 'c'])py");
  EXPECT_EQ(Eval(R"py(list(map(str.upper, ['a', 'b'])))py"), R"py(['A', 'B'])py");
  EXPECT_EQ(Eval(R"py(str.join(',', ['x', 'y']))py"), R"py('x,y')py");
  EXPECT_EQ(Eval(R"py(list.append)py"), R"py(<method 'append' of 'list' objects>)py");
  EXPECT_EQ(Eval(R"py(str.lower)py"), R"py(<method 'lower' of 'str' objects>)py");
  EXPECT_EQ(Eval(R"py(type(str.lower))py"), R"py(<class 'method_descriptor'>)py");
  EXPECT_EQ(Eval(R"py(dict.get({'a': 1}, 'a'))py"), R"py(1)py");
  EXPECT_EQ(Eval(R"py(set.union({1}, [2]))py"), R"py({1, 2})py");
  EXPECT_EQ(Eval(R"py(len.__name__, str.__name__, ValueError.__name__, type(None).__name__)py"),
            R"py(('len', 'str', 'ValueError', 'NoneType'))py");
  EXPECT_EQ(Eval(R"py((lambda: 0).__name__)py"), R"py('<lambda>')py");
  EXPECT_EQ(Eval(R"py(str.lower.__name__, [].append.__name__)py"), R"py(('lower', 'append'))py");
  EXPECT_EQ(Eval(R"py(type({1}), type({1}) == set, isinstance({1}, set))py"),
            R"py((<class 'set'>, True, True))py");
  EXPECT_EQ(Eval(R"py(hash(-1), hash(1.5), hash((1, 2)), hash('a'), hash(2 ** 61))py"),
            R"py((-2, 1152921504606846977, -3550055125485641917, 4644417185603328019, 1))py");
  EXPECT_EQ(Eval(R"py('straße'.upper(), 'ßa'.title(), 'ärger'.capitalize(), 'ß'.capitalize())py"),
            R"py(('STRASSE', 'Ssa', 'Ärger', 'Ss'))py");
  EXPECT_EQ(Eval(R"py(f'{ {1, 2} }')py"), R"py('{1, 2}')py");
  EXPECT_EQ(Eval(R"py(str({1}), repr(set()), '%s' % ({1},))py"), R"py(('{1}', 'set()', '{1}'))py");
}

TEST(Sets, OrderFollowsHowTheSetWasBuilt) {
  // a display of constants, the same constants walked by a loop, and the elements added one by
  // one take different paths through CPython's table, and so print in different orders
  EXPECT_EQ(Output("print({11, 38, 43, 3})\n"
                   "print([v for v in {11, 38, 43, 3}])\n"
                   "s = set()\n"
                   "for v in [11, 38, 43, 3]:\n"
                   "    s.add(v)\n"
                   "print(s)\n"),
            "{11, 43, 3, 38}\n[11, 43, 3, 38]\n{3, 43, 11, 38}\n");
  // removed elements leave slots that later ones reuse, the last on the way
  EXPECT_EQ(Output("s = set(range(6))\ns.discard(4)\ns.add(36)\nprint(s)\n"),
            "{0, 1, 2, 3, 36, 5}\n");
  EXPECT_EQ(Output("s = set(range(8)) | {40, 73}\nfor x in [0, 2, 5]:\n    s.discard(x)\n"
                   "s.add(32)\nprint(s)\n"),
            "{1, 3, 4, 32, 6, 7, 40, 73}\n");
  EXPECT_EQ(Output("s = {1, 2, 3}\nprint(s.pop(), s.pop(), s)\n"), "1 2 {3}\n");
}

TEST(Sets, MutationInPlace) {
  EXPECT_EQ(Output("s = {1, 2}\nt = s\ns |= {3}\ns &= {2, 3, 4}\ns -= {9}\ns ^= {5}\n"
                   "print(s, t is s)\n"),
            "{2, 3, 5} True\n");
  EXPECT_EQ(Output("s = {1, 2, 3}\ns.intersection_update([2, 3], {3})\ns.update([7], {8})\n"
                   "s.difference_update([8])\ns.symmetric_difference_update([3, 9])\n"
                   "s.discard(100)\ns.remove(7)\nprint(s, s.copy() == s, s.copy() is s)\n"),
            "{9} True False\n");
  EXPECT_EQ(Output("s = {1}\ns.clear()\nprint(s, len(s), bool(s))\n"), "set() 0 False\n");
}

TEST(Sets, ErrorsAsInCPython) {
  EXPECT_EQ(Error("{[1]}"), "line 1: TypeError: unhashable type: 'list'");
  EXPECT_EQ(Error("{{1}}"), "line 1: TypeError: unhashable type: 'set'");
  EXPECT_EQ(Error("x = {1: 2}\nx[{1}] = 3"), "line 2: TypeError: unhashable type: 'set'");
  EXPECT_EQ(Error("set().pop()"), "line 1: KeyError: 'pop from an empty set'");
  EXPECT_EQ(Error("{1}.remove(2)"), "line 1: KeyError: 2");
  EXPECT_EQ(Error("[1] in {1}"), "line 1: TypeError: unhashable type: 'list'");
  EXPECT_EQ(Error("{1}[0]"), "line 1: TypeError: 'set' object is not subscriptable");
  EXPECT_EQ(Error("{1} | [2]"),
            "line 1: TypeError: unsupported operand type(s) for |: 'set' and 'list'");
  EXPECT_EQ(Error("{1} < [2]"),
            "line 1: TypeError: '<' not supported between instances of 'set' and 'list'");
  EXPECT_EQ(Error("s = {1, 2}\nfor x in s:\n    s.add(x + 10)\n"),
            "line 2: RuntimeError: Set changed size during iteration");
  EXPECT_EQ(Error("set(1)"), "line 1: TypeError: 'int' object is not iterable");
  EXPECT_EQ(Error("set([1], [2])"), "line 1: TypeError: set expected at most 1 argument, got 2");
  EXPECT_EQ(Error("{1, 2} = 3"),
            "line 1: SyntaxError: cannot assign to set display here. Maybe you meant '==' "
            "instead of '='?");
}

TEST(UnboundMethods, CheckTheirFirstArgument) {
  EXPECT_EQ(Error("str.lower(5)"),
            "line 1: TypeError: descriptor 'lower' for 'str' objects doesn't apply to a 'int' "
            "object");
  EXPECT_EQ(Error("str.lower()"),
            "line 1: TypeError: unbound method str.lower() needs an argument");
  EXPECT_EQ(Error("str.nothing"),
            "line 1: AttributeError: type object 'str' has no attribute "
            "'nothing'");
  EXPECT_EQ(Output("xs = [3, 1]\nlist.sort(xs, key=lambda v: v)\nlist.append(xs, 5)\nprint(xs)\n"),
            "[1, 3, 5]\n");
}

TEST(Name, ReadsTheNameOfClassesFunctionsAndModules) {
  EXPECT_EQ(Output("def f():\n    pass\n"
                   "try:\n    int('x')\nexcept Exception as e:\n"
                   "    print(type(e).__name__, f.__name__, print.__name__, int.__name__)\n"
                   "import math\nprint(math.__name__, math.sqrt.__name__, type(f).__name__)\n"
                   "print(f'{type(1.5).__name__}')\n"),
            "ValueError f print int\nmath sqrt function\nfloat\n");
  EXPECT_EQ(Error("(1).__name__"),
            "line 1: AttributeError: 'int' object has no attribute "
            "'__name__'");
  EXPECT_EQ(Error("try:\n    1 / 0\nexcept Exception as e:\n    e.__name__\n"),
            "line 4: AttributeError: 'ZeroDivisionError' object has no attribute '__name__'");
}

}  // namespace
}  // namespace i2a::script
