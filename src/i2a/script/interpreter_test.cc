// The language as programs use it: small programs and what they print.

#include "i2a/script/interpreter.h"

#include <gtest/gtest.h>

#include "i2a/script/test_helpers.h"

namespace i2a::script {
namespace {

using testing::Error;
using testing::Eval;
using testing::Output;

TEST(Language, ArithmeticFollowsPython) {
  EXPECT_EQ(Eval("7 / 2"), "3.5");
  EXPECT_EQ(Eval("4 / 2"), "2.0");
  EXPECT_EQ(Eval("-7 // 2"), "-4");
  EXPECT_EQ(Eval("7 // -2"), "-4");
  EXPECT_EQ(Eval("-7 % 3"), "2");
  EXPECT_EQ(Eval("7 % -3"), "-2");
  EXPECT_EQ(Eval("-7.5 // 2"), "-4.0");
  EXPECT_EQ(Eval("-7.5 % 2"), "0.5");
  EXPECT_EQ(Eval("2 ** 10"), "1024");
  EXPECT_EQ(Eval("2 ** -1"), "0.5");
  EXPECT_EQ(Eval("(-8) ** 2"), "64");
  EXPECT_EQ(Eval("-2 ** 2"), "-4");
  EXPECT_EQ(Eval("2 ** 3 ** 2"), "512");
  EXPECT_EQ(Eval("True + 1"), "2");
  EXPECT_EQ(Eval("True + True"), "2");
  EXPECT_EQ(Eval("1 + 2 * 3 - 4"), "3");
  EXPECT_EQ(Eval("10 - 2 - 3"), "5");
  EXPECT_EQ(Eval("-(3)"), "-3");
  EXPECT_EQ(Eval("+True"), "1");
  EXPECT_EQ(Eval("~5"), "-6");
  EXPECT_EQ(Eval("5 & 3, 5 | 3, 5 ^ 3, 1 << 4, -16 >> 2"), "(1, 7, 6, 16, -4)");
  EXPECT_EQ(Eval("0.1 + 0.2"), "0.30000000000000004");
  EXPECT_EQ(Eval("1e16"), "1e+16");
  EXPECT_EQ(Eval("1e15"), "1000000000000000.0");
  EXPECT_EQ(Eval("0.0001"), "0.0001");
  EXPECT_EQ(Eval("0.00001"), "1e-05");
  EXPECT_EQ(Eval("-0.0"), "-0.0");
  EXPECT_EQ(Eval("1.5e300 * 1e10"), "inf");
  EXPECT_EQ(Eval("9223372036854775807"), "9223372036854775807");
  EXPECT_EQ(Eval("0x1F + 0o17 + 0b11 + 1_000"), "1049");
  EXPECT_EQ(Eval("divmod(-7, 2)"), "(-4, 1)");
  EXPECT_EQ(Eval("pow(2, 10, 1000)"), "24");
}

TEST(Language, ComparisonsChainAndMixNumbers) {
  EXPECT_EQ(Eval("1 < 2 < 3, 1 < 3 < 2, 3 > 2 >= 2"), "(True, False, True)");
  EXPECT_EQ(Eval("1 == 1.0, 1 == True, 0 == False, 2 != 2.0"), "(True, True, True, False)");
  EXPECT_EQ(Eval("2**53 + 1 == 2.0**53"), "False");
  EXPECT_EQ(Eval("[1, 2] < [1, 3], (1, 2) < (1,), 'abc' < 'abd'"), "(True, False, True)");
  EXPECT_EQ(Eval("[1, [2, 3]] == [1, [2, 3]], {'a': [1]} == {'a': [1]}"), "(True, True)");
  EXPECT_EQ(Eval("(1, 2) == [1, 2]"), "False");
  EXPECT_EQ(Eval("None is None, None is not None, [] is []"), "(True, False, False)");
  EXPECT_EQ(Eval("2 in [1, 2], 'b' in 'abc', 'k' in {'k': 1}, 3 not in (1, 2)"),
            "(True, True, True, True)");
  EXPECT_EQ(Eval("float('nan') == float('nan')"), "False");
  EXPECT_EQ(Eval("5 in range(0, 10, 5), 3 in range(0, 10, 5)"), "(True, False)");
}

TEST(Language, TruthinessAndShortCircuit) {
  EXPECT_EQ(Eval("bool([]), bool([0]), bool(''), bool('0'), bool({}), bool(0.0), bool(None)"),
            "(False, True, False, True, False, False, False)");
  EXPECT_EQ(Eval("0 or 'x', 1 and 'y', [] and 1, None or [] or 5"), "('x', 'y', [], 5)");
  EXPECT_EQ(Output("def boom():\n    raise ValueError('evaluated')\n"
                   "print(False and boom(), True or boom())\n"),
            "False True\n");
  EXPECT_EQ(Eval("not [], not 1"), "(True, False)");
  EXPECT_EQ(Eval("'yes' if [] else 'no'"), "'no'");
}

TEST(Language, StringsQuotesEscapesAndReprs) {
  EXPECT_EQ(Eval("'a' \"b\" '''c'''"), "'abc'");
  EXPECT_EQ(Eval("\"it's\""), "\"it's\"");
  EXPECT_EQ(Eval("'say \"hi\"'"), "'say \"hi\"'");
  EXPECT_EQ(Eval("'both \\' and \"'"), "'both \\' and \"'");
  EXPECT_EQ(Eval("'tab\\there\\n'"), "'tab\\there\\n'");
  EXPECT_EQ(Eval("'\\x41\\u00e9\\101'"), "'AéA'");
  EXPECT_EQ(Eval("r'\\d+'"), "'\\\\d+'");
  EXPECT_EQ(Eval("len('héllo'), 'héllo'[1], 'héllo'[::-1]"), "(5, 'é', 'olléh')");
  EXPECT_EQ(Output("print('''line one\nline two''')"), "line one\nline two\n");
  EXPECT_EQ(Eval("'abc' * 2 + 'd'"), "'abcabcd'");
  EXPECT_EQ(Eval("'abcdef'[1:4], 'abcdef'[-2:], 'abcdef'[::2], 'abc'[5:]"),
            "('bcd', 'ef', 'ace', '')");
  EXPECT_EQ(Eval("str(1.0), str(10), str(None), str(True), str([1, 'a'])"),
            "('1.0', '10', 'None', 'True', \"[1, 'a']\")");
}

TEST(Language, ContainersHaveReferenceSemantics) {
  EXPECT_EQ(Output("a = [1]\nb = a\nb.append(2)\nprint(a)\n"), "[1, 2]\n");
  EXPECT_EQ(Output("d = {}\ne = d\ne['k'] = 1\nprint(d)\n"), "{'k': 1}\n");
  EXPECT_EQ(Output("a = [1]\nb = a.copy()\nb.append(2)\nprint(a, b)\n"), "[1] [1, 2]\n");
  EXPECT_EQ(Output("def add(l):\n    l.append(3)\nx = []\nadd(x)\nprint(x)\n"), "[3]\n");
  EXPECT_EQ(Output("a = [1, 2]\na += [3]\nb = a\nb += (4,)\nprint(a)\n"), "[1, 2, 3, 4]\n");
  EXPECT_EQ(Output("t = (1, 2)\nu = t\nt += (3,)\nprint(t, u)\n"), "(1, 2, 3) (1, 2)\n");
}

TEST(Language, IndexingAndSlicing) {
  EXPECT_EQ(Eval("[1, 2, 3][-1], (4, 5)[0], [1, 2, 3][-3]"), "(3, 4, 1)");
  EXPECT_EQ(Eval("[0, 1, 2, 3, 4][1:-1], [0, 1, 2, 3][::-1], [0, 1, 2, 3][-100:100]"),
            "([1, 2, 3], [3, 2, 1, 0], [0, 1, 2, 3])");
  EXPECT_EQ(Eval("[0, 1, 2, 3, 4, 5][5:0:-2], (0, 1, 2)[:1]"), "([5, 3, 1], (0,))");
  EXPECT_EQ(Output("a = [0, 1, 2, 3]\na[1:3] = ['x']\nprint(a)\na[::2] = [8, 9]\nprint(a)\n"
                   "del a[0]\nprint(a)\ndel a[:]\nprint(a)\n"),
            "[0, 'x', 3]\n[8, 'x', 9]\n['x', 9]\n[]\n");
  EXPECT_EQ(Output("a = [1, 2]\na[-1] = 5\nd = {'k': [1]}\nd['k'][0] += 10\na[0] *= 3\n"
                   "print(a, d)\n"),
            "[3, 5] {'k': [11]}\n");
  EXPECT_EQ(Output("d = {'n': 1}\nd['n'] += 1\nd['s'] = 'a'\nd['s'] += 'b'\nprint(d)\n"),
            "{'n': 2, 's': 'ab'}\n");
  EXPECT_EQ(Eval("range(10)[2:5], range(10)[-1], len(range(0, 10, 3))"), "(range(2, 5), 9, 4)");
}

TEST(Language, DictsKeepInsertionOrder) {
  EXPECT_EQ(Output("d = {'b': 1, 'a': 2}\nd['c'] = 3\nd['b'] = 4\nprint(d)\n"
                   "for k in d:\n    print(k, d[k])\n"
                   "for k, v in d.items():\n    print(k, v)\n"),
            "{'b': 4, 'a': 2, 'c': 3}\nb 4\na 2\nc 3\nb 4\na 2\nc 3\n");
  EXPECT_EQ(Eval("{1: 'a', 1.0: 'b', True: 'c'}"), "{1: 'c'}");
  EXPECT_EQ(Eval("{(1, 2): 'x', None: 0, 2.5: 1}[(1, 2)]"), "'x'");
  EXPECT_EQ(Output("d = {'a': 1}\nd.update({'b': 2}, c=3)\nd.update([('d', 4)])\nprint(d)\n"
                   "print(d.pop('a'), d.pop('zz', 'none'), d.setdefault('e', 5), d)\n"
                   "print(list(d.keys()), list(d.values()), d.get('b'), d.get('q', 0))\n"),
            "{'a': 1, 'b': 2, 'c': 3, 'd': 4}\n1 none 5 {'b': 2, 'c': 3, 'd': 4, 'e': 5}\n"
            "['b', 'c', 'd', 'e'] [2, 3, 4, 5] 2 0\n");
  EXPECT_EQ(Output("d = {}\nfor i in range(100):\n    d[i] = i\nfor i in range(95):\n"
                   "    del d[i]\nprint(d, len(d))\n"),
            "{95: 95, 96: 96, 97: 97, 98: 98, 99: 99} 5\n");
  EXPECT_EQ(Eval("{**{'a': 1}, 'b': 2}, dict(a=1, b=2), dict([(1, 2)]), {'a': 1} | {'b': 2}"),
            "({'a': 1, 'b': 2}, {'a': 1, 'b': 2}, {1: 2}, {'a': 1, 'b': 2})");
}

TEST(Language, ListMethods) {
  EXPECT_EQ(Output("l = [3, 1, 2]\nl.append(4)\nl.extend([5, 6])\nl.insert(0, 0)\n"
                   "l.insert(-1, 9)\nl.insert(100, 7)\nprint(l)\n"
                   "print(l.pop(), l.pop(0), l.index(2), l.count(9))\nl.remove(9)\nl.sort()\n"
                   "print(l)\nl.sort(reverse=True)\nprint(l)\nl.reverse()\nprint(l)\n"
                   "l.clear()\nprint(l)\n"),
            "[0, 3, 1, 2, 4, 5, 9, 6, 7]\n7 0 2 1\n[1, 2, 3, 4, 5, 6]\n[6, 5, 4, 3, 2, 1]\n"
            "[1, 2, 3, 4, 5, 6]\n[]\n");
  EXPECT_EQ(Output("pairs = [(2, 'b'), (1, 'a'), (2, 'a')]\npairs.sort(key=lambda p: p[0])\n"
                   "print(pairs)\nprint(sorted(pairs), sorted(pairs, key=lambda p: p[1], "
                   "reverse=True))\n"),
            "[(1, 'a'), (2, 'b'), (2, 'a')]\n[(1, 'a'), (2, 'a'), (2, 'b')] "
            "[(2, 'b'), (1, 'a'), (2, 'a')]\n");
}

TEST(Language, StringMethods) {
  EXPECT_EQ(Eval("'Hello World'.lower(), 'abc'.upper(), 'hello world'.title(), 'aBC'.capitalize()"),
            "('hello world', 'ABC', 'Hello World', 'Abc')");
  EXPECT_EQ(Eval("'  a b  '.split(), 'a,b,,c'.split(','), 'a b c'.split(None, 1), "
                 "'a,b,c'.rsplit(',', 1)"),
            "(['a', 'b'], ['a', 'b', '', 'c'], ['a', 'b c'], ['a,b', 'c'])");
  EXPECT_EQ(Eval("'  x  '.strip(), 'xxhixx'.strip('x'), '  x'.lstrip(), 'x\\n'.rstrip()"),
            "('x', 'hi', 'x', 'x')");
  EXPECT_EQ(Eval("'a-b-c'.replace('-', '+'), 'aaa'.replace('a', 'b', 2), 'ab'.replace('', '.')"),
            "('a+b+c', 'bba', '.a.b.')");
  EXPECT_EQ(Eval("', '.join(['x', 'y']), ''.join('abc')"), "('x, y', 'abc')");
  EXPECT_EQ(Eval("'red block'.startswith('red'), 'x.png'.endswith(('.jpg', '.png'))"),
            "(True, True)");
  EXPECT_EQ(Eval("'hello'.find('l'), 'hello'.rfind('l'), 'hello'.find('z'), 'héllo'.find('l')"),
            "(2, 3, -1, 2)");
  EXPECT_EQ(Eval("'{} is {}'.format('x', 1), '{0}{1}{0}'.format('a', 'b'), "
                 "'{name}: {v:.1f}'.format(name='pi', v=3.14159)"),
            "('x is 1', 'aba', 'pi: 3.1')");
  EXPECT_EQ(Eval("'42'.isdigit(), 'ab'.isalpha(), 'a1'.isalnum(), ' '.isspace(), 'AB'.isupper()"),
            "(True, True, True, True, True)");
  EXPECT_EQ(Eval("'7'.zfill(3), '-7'.zfill(3), 'ab'.center(6, '*'), 'ab'.ljust(4) + '|', "
                 "'ab'.rjust(4)"),
            "('007', '-07', '**ab**', 'ab  |', '  ab')");
  EXPECT_EQ(Eval("'a\\nb\\r\\nc'.splitlines(), 'banana'.count('an'), 'k=v'.partition('=')"),
            "(['a', 'b', 'c'], 2, ('k', '=', 'v'))");
}

TEST(Language, FStrings) {
  EXPECT_EQ(Output("x = 3.14159\nn = 'box'\nprint(f'{n}: {x:.2f} {x!r} {n!r:>7} {{x}}')\n"),
            "box: 3.14 3.14159   'box' {x}\n");
  EXPECT_EQ(Output("w = 6\nprint(f'[{\"ab\":^{w}}] {10:05d} {1234567:,} {0.25:.0%} {255:#x}')\n"),
            "[  ab  ] 00010 1,234,567 25% 0xff\n");
  EXPECT_EQ(Output("items = [1, 2]\nprint(f'{len(items)} items: {items[0] + items[1]}, "
                   "{\"yes\" if items else \"no\"}, {items=}')\n"),
            "2 items: 3, yes, items=[1, 2]\n");
  EXPECT_EQ(Output("print(f'''multi\n{1 +\n 1}''')\n"), "multi\n2\n");
}

TEST(Language, PercentFormatting) {
  EXPECT_EQ(Eval("'%d items' % 3"), "'3 items'");
  EXPECT_EQ(Eval("'%s and %r' % ('a', 'b')"), "\"a and 'b'\"");
  EXPECT_EQ(Eval("'%.2f|%5d|%-4s|%x|%%' % (3.14159, 42, 'ab', 255)"), "'3.14|   42|ab  |ff|%'");
  EXPECT_EQ(Eval("'%(name)s=%(v)d' % {'name': 'n', 'v': 1}"), "'n=1'");
}

TEST(Language, Functions) {
  EXPECT_EQ(Output("def f(a, b=2, *args, c, d=4, **kw):\n    return (a, b, args, c, d, kw)\n"
                   "print(f(1, c=3))\nprint(f(1, 5, 6, 7, c=3, e=9))\n"),
            "(1, 2, (), 3, 4, {})\n(1, 5, (6, 7), 3, 4, {'e': 9})\n");
  EXPECT_EQ(Output("def f(x: int, y: 'str' = 'a') -> List[int]:\n    '''Docstring.'''\n"
                   "    return [x, y]\nprint(f(1), f(y='b', x=2), f(*[3, 'c']), f(**{'x': 4}))\n"),
            "[1, 'a'] [2, 'b'] [3, 'c'] [4, 'a']\n");
  EXPECT_EQ(Output("def f():\n    pass\nprint(f())\ndef g():\n    return\nprint(g())\n"),
            "None\nNone\n");
  EXPECT_EQ(Output("def fact(n):\n    return 1 if n <= 1 else n * fact(n - 1)\nprint(fact(20))\n"),
            "2432902008176640000\n");
  EXPECT_EQ(Output("def f(a, b, /, c):\n    return a + b + c\nprint(f(1, 2, c=3))\n"), "6\n");
  EXPECT_EQ(Output("def f(x, acc=[]):\n    acc.append(x)\n    return acc\nf(1)\nprint(f(2))\n"),
            "[1, 2]\n");
}

TEST(Language, ScopesClosuresAndGlobals) {
  EXPECT_EQ(Output("x = 1\ndef f():\n    return x + 1\nx = 5\nprint(f())\n"), "6\n");
  EXPECT_EQ(Output("x = 1\ndef f():\n    x = 2\n    return x\nprint(f(), x)\n"), "2 1\n");
  EXPECT_EQ(Output("count = 0\ndef inc():\n    global count\n    count += 1\ninc()\ninc()\n"
                   "print(count)\n"),
            "2\n");
  EXPECT_EQ(Output("def outer():\n    n = 0\n    def inner():\n        nonlocal n\n"
                   "        n += 1\n        return n\n    inner()\n    return inner()\n"
                   "print(outer())\n"),
            "2\n");
  EXPECT_EQ(Output("def make(k):\n    return lambda v: v * k\ndouble = make(2)\n"
                   "print(double(21))\n"),
            "42\n");
  EXPECT_EQ(
      Output("def outer():\n    def helper(n):\n        return 0 if n == 0 else helper(n - 1) + 1\n"
             "    return helper(5)\nprint(outer())\n"),
      "5\n");
  EXPECT_EQ(
      Output("x = 'global'\nfs = [lambda: x for x in range(3)]\nprint(x, [f() for f in fs])\n"),
      "global [2, 2, 2]\n");
  EXPECT_EQ(Output("if __name__ == '__main__':\n    print('as a script')\n"), "as a script\n");
}

TEST(Language, Loops) {
  EXPECT_EQ(Output("for i in range(3):\n    print(i)\nelse:\n    print('done')\n"),
            "0\n1\n2\ndone\n");
  EXPECT_EQ(Output("for c in 'ab':\n    print(c)\nfor k in {'x': 1}:\n    print(k)\n"
                   "for t in (1, 2):\n    print(t)\n"),
            "a\nb\nx\n1\n2\n");
  EXPECT_EQ(Output("i = 0\nwhile True:\n    i += 1\n    if i < 3:\n        continue\n"
                   "    if i == 5:\n        break\nelse:\n    print('never')\nprint(i)\n"),
            "5\n");
  EXPECT_EQ(Output("for i, (a, b) in enumerate(zip('xy', [1, 2]), 1):\n    print(i, a, b)\n"),
            "1 x 1\n2 y 2\n");
  EXPECT_EQ(Output("for a, *rest in [(1, 2, 3), (4,)]:\n    print(a, rest)\n"), "1 [2, 3]\n4 []\n");
  EXPECT_EQ(Output("l = [1]\nfor x in l:\n    if x < 4:\n        l.append(x + 1)\nprint(l)\n"),
            "[1, 2, 3, 4]\n");
  EXPECT_EQ(Output("for i in range(10, 0, -3):\n    pass\nprint(i)\n"), "1\n");
}

TEST(Language, Comprehensions) {
  EXPECT_EQ(Eval("[x * x for x in range(6) if x % 2 if x > 1]"), "[9, 25]");
  EXPECT_EQ(Eval("[(i, j) for i in range(3) for j in range(i)]"), "[(1, 0), (2, 0), (2, 1)]");
  EXPECT_EQ(Eval("[[c for c in w] for w in ['ab', 'c']]"), "[['a', 'b'], ['c']]");
  EXPECT_EQ(Eval("{k: len(k) for k in ['a', 'bbb']}"), "{'a': 1, 'bbb': 3}");
  EXPECT_EQ(Eval("sum(x for x in range(5)), any(x > 3 for x in [1, 5]), all([])"),
            "(10, True, True)");
  EXPECT_EQ(Output("x = 10\n[x for x in range(3)]\nprint(x)\n"), "10\n");
}

TEST(Language, Unpacking) {
  EXPECT_EQ(Output("a, b = 1, 2\na, b = b, a\nprint(a, b)\n"), "2 1\n");
  EXPECT_EQ(Output("def f():\n    return 'img', [1, 2]\nobjs, masks = f()\nprint(objs, masks)\n"),
            "img [1, 2]\n");
  EXPECT_EQ(Output("(a, b), c = [1, 2], 3\nfirst, *middle, last = range(5)\n"
                   "print(a, b, c, first, middle, last)\n"),
            "1 2 3 0 [1, 2, 3] 4\n");
  EXPECT_EQ(Output("x = y = []\nx.append(1)\nprint(y)\na, b = 'hi'\nprint(a, b)\n"), "[1]\nh i\n");
}

TEST(Language, Builtins) {
  EXPECT_EQ(Eval("len([1, 2]), len('abc'), len({'a': 1}), len(range(5)), len((1,))"),
            "(2, 3, 1, 5, 1)");
  EXPECT_EQ(Eval("list(range(3)), list(range(5, 0, -2)), list('ab'), list({'k': 1})"),
            "([0, 1, 2], [5, 3, 1], ['a', 'b'], ['k'])");
  EXPECT_EQ(Eval("min([3, 1, 2]), max(3, 7, 5), max('ab', 'b', key=len), min([], default=0)"),
            "(1, 7, 'ab', 0)");
  EXPECT_EQ(Eval("abs(-3), abs(-2.5), sum([1, 2, 3]), sum([0.5, 0.25], 1), sum([[1], [2]], [])"),
            "(3, 2.5, 6, 1.75, [1, 2])");
  EXPECT_EQ(Eval("round(2.5), round(3.5), round(-0.5), round(2.675, 2), round(1234, -2), "
                 "round(1250, -2), round(0.125, 2), round(7)"),
            "(2, 4, 0, 2.67, 1200, 1200, 0.12, 7)");
  EXPECT_EQ(Eval("int('42'), int(' -7 '), int(3.9), int(-3.9), int('ff', 16), int(True), int()"),
            "(42, -7, 3, -3, 255, 1, 0)");
  EXPECT_EQ(Eval("float('1.5'), float(2), float('inf'), float(' -1e3 ')"),
            "(1.5, 2.0, inf, -1000.0)");
  EXPECT_EQ(Eval("tuple([1, 2]), list((1,)), dict(zip(['a', 'b'], [1, 2]))"),
            "((1, 2), [1], {'a': 1, 'b': 2})");
  EXPECT_EQ(Eval("list(enumerate('ab')), list(zip([1, 2, 3], 'ab')), list(reversed([1, 2]))"),
            "([(0, 'a'), (1, 'b')], [(1, 'a'), (2, 'b')], [2, 1])");
  EXPECT_EQ(Eval("list(map(str, [1, 2])), list(filter(None, [0, 1, 2])), "
                 "list(map(lambda a, b: a + b, [1, 2], [10, 20]))"),
            "(['1', '2'], [1, 2], [11, 22])");
  EXPECT_EQ(Eval("isinstance(1, int), isinstance(True, int), isinstance(1.0, (int, float)), "
                 "isinstance('a', list), type([]) == list, type(1) is int"),
            "(True, True, True, False, True, True)");
  EXPECT_EQ(Eval("repr('a'), chr(65), ord('A'), format(3.14159, '.3f'), repr(repr)"),
            "(\"'a'\", 'A', 65, '3.142', '<built-in function repr>')");
  EXPECT_EQ(Output("print('a', 1, None, [1.0])\nprint('x', 'y', sep='-', end='!\\n')\nprint()\n"),
            "a 1 None [1.0]\nx-y!\n\n");
}

TEST(Language, TryExceptFinally) {
  EXPECT_EQ(Output("try:\n    {}['k']\nexcept KeyError as e:\n    print('missing', e, repr(e))\n"),
            "missing 'k' KeyError('k')\n");
  EXPECT_EQ(Output("try:\n    int('x')\nexcept (TypeError, ValueError) as e:\n    print(type(e) == "
                   "ValueError)\n"),
            "True\n");
  EXPECT_EQ(
      Output("try:\n    [][1]\nexcept LookupError:\n    print('lookup')\nelse:\n    print('no')\n"
             "finally:\n    print('finally')\n"),
      "lookup\nfinally\n");
  EXPECT_EQ(
      Output("def f():\n    try:\n        return 'try'\n    finally:\n        print('cleanup')\n"
             "print(f())\n"),
      "cleanup\ntry\n");
  EXPECT_EQ(Output("try:\n    raise RuntimeError('boom')\nexcept Exception as e:\n    print(e)\n"
                   "try:\n    try:\n        1 / 0\n    except ZeroDivisionError:\n        raise\n"
                   "except Exception as e:\n    print('re-raised:', e)\n"),
            "boom\nre-raised: division by zero\n");
  EXPECT_EQ(Output("try:\n    pass\nexcept:\n    print('no')\nelse:\n    print('else')\n"),
            "else\n");
  EXPECT_EQ(Output("e = ValueError('a', 2)\nprint(e, repr(e), isinstance(e, Exception))\n"),
            "('a', 2) ValueError('a', 2) True\n");
}

TEST(Language, ImportsResolveToHostModules) {
  EXPECT_EQ(Output("import numpy as np\nimport math\nimport time\nfrom typing import List, Dict, "
                   "Tuple, Any, Optional\nfrom math import pi, sqrt as root\n"
                   "time.sleep(5)\nprint(np.pi == math.pi == pi, root(16))\n"),
            "True 4.0\n");
  EXPECT_EQ(
      Output(
          "from __future__ import annotations\nfrom math import *\nprint(floor(2.7), ceil(2.1))\n"),
      "2 3\n");
  EXPECT_EQ(Output("def f():\n    import math\n    return math.degrees(math.pi)\nprint(f())\n"),
            "180.0\n");
}

TEST(Language, TopLevelAndMainInteract) {
  Interpreter interp;
  RunResult r = interp.RunMain("def main():\n    print('in main')\n    return {'success': True}\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.output, "in main\n");
  EXPECT_EQ(Repr(r.value), "{'success': True}");
  EXPECT_FALSE(r.entry_called_by_program);

  Interpreter again;
  r = again.RunMain("def main():\n    print('once')\nmain()\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.output, "once\n");  // not called a second time
  EXPECT_TRUE(r.entry_called_by_program);
  EXPECT_TRUE(again.WasCalled("main"));

  Interpreter no_main;
  r = no_main.RunMain("x = 1\n");
  EXPECT_TRUE(r.ok);
  EXPECT_TRUE(r.value.is_none());
}

TEST(Language, GlobalsPersistBetweenRunAndCall) {
  Interpreter interp;
  ASSERT_TRUE(
      interp.Run("total = 0\ndef add(n):\n    global total\n    total += n\n    return total\n")
          .ok);
  EXPECT_TRUE(interp.HasGlobal("add"));
  EXPECT_FALSE(interp.WasCalled("add"));
  RunResult r = interp.Call("add", {Value::Int(5)});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.value.AsInt(), 5);
  EXPECT_EQ(interp.Call("add", {Value::Int(2)}).value.AsInt(), 7);
  EXPECT_EQ(interp.GetGlobal("total")->AsInt(), 7);
  EXPECT_EQ(interp.Call("missing").error, "NameError: name 'missing' is not defined");
  EXPECT_EQ(interp.Call("add").error,
            "TypeError: add() missing 1 required positional argument: 'n'");
}

TEST(Language, CommentsSemicolonsAndLineJoining) {
  EXPECT_EQ(Output("# comment\nx = 1  # trailing\ny = (x +\n     2)\nz = [1,\n 2,\n]\n"
                   "w = 1 + \\\n    3\nprint(x, y, z, w); print('two')\n"),
            "1 3 [1, 2] 4\ntwo\n");
  EXPECT_EQ(Output("if True: print('inline')\nfor i in range(2): print(i)\n"), "inline\n0\n1\n");
  EXPECT_EQ(Output("x = 1\r\nif x:\r\n    print('crlf')\r\n"), "crlf\n");
  EXPECT_EQ(Output("def f():\n\tif True:\n\t\treturn 'tabs'\nprint(f())\n"), "tabs\n");
  EXPECT_EQ(Output(""), "");
  EXPECT_EQ(Output("\n\n# only comments\n\n"), "");
}

TEST(Language, EllipsisAndPassBodies) {
  EXPECT_EQ(Output("def todo():\n    ...\nclass_ = 1\nprint(todo(), class_)\n"), "None 1\n");
}

// differences the differential test found against CPython 3.11, now as CPython does them
TEST(Language, AsCPythonWhereTheDifferentialTestDisagreed) {
  // module-level annotations are evaluated, after the value; those inside functions are not
  EXPECT_EQ(Error("x: int = 1\ny: undefined_name\n"),
            "line 2: NameError: name 'undefined_name' is not defined");
  EXPECT_EQ(Output("def f():\n    w: undefined_name = 4\n    return w\nprint(f())\n"), "4\n");
  EXPECT_EQ(Output("from __future__ import annotations\nz: undefined_name = 3\nprint(z)\n"), "3\n");
  EXPECT_EQ(Error("d = {}\nd[k]: int\n"), "line 2: NameError: name 'k' is not defined");
  // range slices keep the bounds CPython computes, empty or not
  EXPECT_EQ(Output("print(range(10)[5:2], range(10)[1:8:3], range(10)[::-1], range(5)[10:])\n"),
            "range(5, 2) range(1, 8, 3) range(9, -1, -1) range(5, 5)\n");
  // a nested format field may have a spec of its own; a backslash in a field's string may not
  EXPECT_EQ(Output("print(f'{5:{4:>3}x}|' if False else f'{5:{3}}|')\n"), "  5|\n");
  EXPECT_EQ(Error("x = f'{5:{4:{3}}}'"),
            "line 1: SyntaxError: f-string: expressions nested too deeply");
  EXPECT_EQ(Error("x = f\"{'a\\tb'}\""),
            "line 1: SyntaxError: f-string expression part cannot include a backslash");
  // str.format's field names
  EXPECT_EQ(Error("'{a[0]b{} [k]}'.format(a=[1])"),
            "line 1: ValueError: unexpected '{' in field name");
  EXPECT_EQ(Output("print('{0[a:b]}'.format({'a:b': 5}))\n"), "5\n");
  EXPECT_EQ(Error("'{0[0]x}'.format([1])"),
            "line 1: ValueError: Only '.' or '[' may follow ']' in format field specifier");
  EXPECT_EQ(Error("'{a[0 {b[k]}'.format(a=[1])"),
            "line 1: TypeError: list indices must be integers or slices, not str");
  EXPECT_EQ(Error("'{a[]}'.format(a=[1])"), "line 1: ValueError: Empty attribute in format string");
  EXPECT_EQ(Error("'%(a' % (1,)"), "line 1: TypeError: format requires a mapping");
  EXPECT_EQ(Error("'x{'.format(1)"), "line 1: ValueError: Single '{' encountered in format string");
  EXPECT_EQ(Error("'{a'.format(1)"), "line 1: ValueError: expected '}' before end of string");
  EXPECT_EQ(Error("'{0:{}'.format(1)"), "line 1: ValueError: unmatched '{' in format spec");
  // a set display evaluates its elements (up to a starred one) before it hashes any
  EXPECT_EQ(Error("t = {1}\ns = {1, t, undefined_name}"),
            "line 2: NameError: name 'undefined_name' is not defined");
  EXPECT_EQ(Error("t = {1}\ns = {1, t, *[2]}"), "line 2: TypeError: unhashable type: 'set'");
  // `a.f op= v` reads, evaluates and operates before it fails to store
  EXPECT_EQ(Error("a = [1]\na.sort &= ()"),
            "line 2: TypeError: unsupported operand type(s) for &=: 'builtin_function_or_method' "
            "and 'tuple'");
  // '%' after a width or precision takes an argument and is then refused as a conversion
  EXPECT_EQ(Output("print('%5%' % () if False else '%%|%s' % 1)\n"), "%|1\n");
  EXPECT_EQ(Error("'%5%' % ()"), "line 1: TypeError: not enough arguments for format string");
  EXPECT_EQ(Error("'%5%' % (1,)"),
            "line 1: ValueError: unsupported format character '%' (0x25) at index 2");
  // a slice inside a tuple index has its bounds evaluated before it is refused
  EXPECT_EQ(Error("x = [][:undefined_name, 1]"),
            "line 1: NameError: name 'undefined_name' is not defined");
  // rounding past 64 bits overflows instead of giving 0
  EXPECT_EQ(Error("round(-9223372036854775807, -19)"),
            "line 1: OverflowError: integer result too large (ints are 64-bit)");
  EXPECT_EQ(Output("print(round(4999999999999999999, -19), round(123, -20))\n"), "0 0\n");
}

}  // namespace
}  // namespace i2a::script
