// Error messages go back to a language model for repair, so each is pinned exactly, with its
// line. Unless a comment says otherwise, each is what CPython 3.11 reports for the program.

#include <gtest/gtest.h>

#include "i2a/script/interpreter.h"
#include "i2a/script/test_helpers.h"

namespace i2a::script {
namespace {

using testing::Error;

TEST(Errors, NamesAttributesAndCalls) {
  EXPECT_EQ(Error("x = 1\n\n\n\n\n\ny = RerrangeActions(x)\n"),
            "line 7: NameError: name 'RerrangeActions' is not defined");
  EXPECT_EQ(Error("x = None\nx.extend([1])\n"),
            "line 2: AttributeError: 'NoneType' object has no attribute 'extend'");
  EXPECT_EQ(Error("x = [1]\nx.foo\n"),
            "line 2: AttributeError: 'list' object has no attribute 'foo'");
  EXPECT_EQ(Error("import math\nmath.foo\n"),
            "line 2: AttributeError: module 'math' has no attribute 'foo'");
  EXPECT_EQ(Error("x = 5\nx()\n"), "line 2: TypeError: 'int' object is not callable");
  EXPECT_EQ(Error("None()"), "line 1: TypeError: 'NoneType' object is not callable");
  EXPECT_EQ(Error("def f():\n    print(y)\n    y = 1\nf()\n"),
            "line 2: UnboundLocalError: cannot access local variable 'y' where it is not "
            "associated with a value");
  EXPECT_EQ(Error("x = 1\ndel x\nprint(x)\n"), "line 3: NameError: name 'x' is not defined");
}

TEST(Errors, ArgumentBindingUsesCPythonWording) {
  const char* pick_place =
      "def PickPlace(pick, place, bounds, yaw_angle_degree=None, tool='suction'):\n"
      "    pass\n";
  EXPECT_EQ(Error(std::string(pick_place) + "PickPlace(1, 2, 3, yaw=4)\n"),
            "line 3: TypeError: PickPlace() got an unexpected keyword argument 'yaw'");
  EXPECT_EQ(Error(std::string(pick_place) + "\nPickPlace(1, bounds=3)\n"),
            "line 4: TypeError: PickPlace() missing 1 required positional argument: 'place'");
  EXPECT_EQ(Error(std::string(pick_place) + "PickPlace(1, 2, 3, 4, 5, 6)\n"),
            "line 3: TypeError: PickPlace() takes from 3 to 5 positional arguments but 6 were "
            "given");
  EXPECT_EQ(Error("def f(a, b):\n    pass\nf(1, 2, 3)\n"),
            "line 3: TypeError: f() takes 2 positional arguments but 3 were given");
  EXPECT_EQ(Error("def f(a):\n    pass\nf(1, 2)\n"),
            "line 3: TypeError: f() takes 1 positional argument but 2 were given");
  EXPECT_EQ(Error("def f():\n    pass\nf(1)\n"),
            "line 3: TypeError: f() takes 0 positional arguments but 1 was given");
  EXPECT_EQ(Error("def f(a, *, k):\n    pass\nf(1, 2, k=3)\n"),
            "line 3: TypeError: f() takes 1 positional argument but 2 positional arguments (and 1 "
            "keyword-only argument) were given");
  EXPECT_EQ(Error("def f(a, *, k):\n    pass\nf(1)\n"),
            "line 3: TypeError: f() missing 1 required keyword-only argument: 'k'");
  EXPECT_EQ(Error("def f(a, b, c, d):\n    pass\nf()\n"),
            "line 3: TypeError: f() missing 4 required positional arguments: 'a', 'b', 'c', and "
            "'d'");
  EXPECT_EQ(Error("def f(a, b, c):\n    pass\nf(1, c=3)\n"),
            "line 3: TypeError: f() missing 1 required positional argument: 'b'");
  EXPECT_EQ(Error("def f(a, b):\n    pass\nf()\n"),
            "line 3: TypeError: f() missing 2 required positional arguments: 'a' and 'b'");
  EXPECT_EQ(Error("def f(a):\n    pass\nf(1, a=2)\n"),
            "line 3: TypeError: f() got multiple values for argument 'a'");
  EXPECT_EQ(Error("def f(a, /):\n    pass\nf(a=2)\n"),
            "line 3: TypeError: f() got some positional-only arguments passed as keyword "
            "arguments: 'a'");
  EXPECT_EQ(Error("def f(**kw):\n    pass\nf(**{1: 2})\n"),
            "line 3: TypeError: keywords must be strings");
  // CPython names these __main__.f(); the module prefix is left out here
  EXPECT_EQ(Error("def f(a):\n    pass\nf(**[1])\n"),
            "line 3: TypeError: f() argument after ** must be a mapping, not list");
  EXPECT_EQ(Error("def f(a):\n    pass\nf(*5)\n"),
            "line 3: TypeError: f() argument after * must be an iterable, not int");
}

TEST(Errors, ErrorsInsideFunctionsReportTheirOwnLine) {
  EXPECT_EQ(Error("def helper(d):\n    return d['dragged_obj']\n\ndef main():\n"
                  "    return helper({})\nmain()\n"),
            "line 2: KeyError: 'dragged_obj'");
  // the binding error of a call is the caller's
  EXPECT_EQ(Error("def f(a):\n    return a\n\nf()\n"),
            "line 4: TypeError: f() missing 1 required positional argument: 'a'");
  // an error after a call returns is the caller's line again
  EXPECT_EQ(Error("def f():\n    return 1\n\nx = f() + 'a'\n"),
            "line 4: TypeError: unsupported operand type(s) for +: 'int' and 'str'");
  // an argument on a later line of a call
  EXPECT_EQ(Error("x = max(\n    1,\n    missing_name,\n)\n"),
            "line 3: NameError: name 'missing_name' is not defined");
}

TEST(Errors, OperatorsAndTypes) {
  EXPECT_EQ(Error("1 + 'a'"),
            "line 1: TypeError: unsupported operand type(s) for +: 'int' and 'str'");
  EXPECT_EQ(Error("'a' + 1"), "line 1: TypeError: can only concatenate str (not \"int\") to str");
  EXPECT_EQ(Error("[1] + (1,)"),
            "line 1: TypeError: can only concatenate list (not \"tuple\") to list");
  EXPECT_EQ(Error("'a' * 'b'"),
            "line 1: TypeError: can't multiply sequence by non-int of type 'str'");
  EXPECT_EQ(Error("[1] * 2.0"),
            "line 1: TypeError: can't multiply sequence by non-int of type 'float'");
  EXPECT_EQ(Error("-'a'"), "line 1: TypeError: bad operand type for unary -: 'str'");
  EXPECT_EQ(Error("x = 1\nx += 'a'\n"),
            "line 2: TypeError: unsupported operand type(s) for +=: 'int' and 'str'");
  EXPECT_EQ(Error("'a' ** 2"),
            "line 1: TypeError: unsupported operand type(s) for ** or pow(): 'str' and 'int'");
  EXPECT_EQ(Error("1 < 'a'"),
            "line 1: TypeError: '<' not supported between instances of 'int' and 'str'");
  EXPECT_EQ(Error("None > None"),
            "line 1: TypeError: '>' not supported between instances of 'NoneType' and 'NoneType'");
  EXPECT_EQ(Error("sorted([1, 'a'])"),
            "line 1: TypeError: '<' not supported between instances of 'str' and 'int'");
  EXPECT_EQ(Error("1 in 5"), "line 1: TypeError: argument of type 'int' is not iterable");
  EXPECT_EQ(Error("1 in 'abc'"),
            "line 1: TypeError: 'in <string>' requires string as left operand, not int");
  EXPECT_EQ(Error("{}[[1]]"), "line 1: TypeError: unhashable type: 'list'");
  EXPECT_EQ(Error("len(5)"), "line 1: TypeError: object of type 'int' has no len()");
  EXPECT_EQ(Error("for x in None:\n    pass\n"),
            "line 1: TypeError: 'NoneType' object is not iterable");
  EXPECT_EQ(Error("isinstance(1, 5)"),
            "line 1: TypeError: isinstance() arg 2 must be a type, a tuple of types, or a union");
}

TEST(Errors, DivisionByZero) {
  EXPECT_EQ(Error("1/0"), "line 1: ZeroDivisionError: division by zero");
  EXPECT_EQ(Error("1//0"), "line 1: ZeroDivisionError: integer division or modulo by zero");
  EXPECT_EQ(Error("1%0"), "line 1: ZeroDivisionError: integer modulo by zero");
  EXPECT_EQ(Error("divmod(1, 0)"), "line 1: ZeroDivisionError: integer division or modulo by zero");
  EXPECT_EQ(Error("1.0/0"), "line 1: ZeroDivisionError: float division by zero");
  EXPECT_EQ(Error("1.0//0"), "line 1: ZeroDivisionError: float floor division by zero");
  EXPECT_EQ(Error("1.0%0"), "line 1: ZeroDivisionError: float modulo");
  EXPECT_EQ(Error("0.0 ** -1"),
            "line 1: ZeroDivisionError: 0.0 cannot be raised to a negative power");
}

TEST(Errors, Subscripts) {
  EXPECT_EQ(Error("[1, 2][5]"), "line 1: IndexError: list index out of range");
  EXPECT_EQ(Error("(1,)[3]"), "line 1: IndexError: tuple index out of range");
  EXPECT_EQ(Error("'ab'[9]"), "line 1: IndexError: string index out of range");
  EXPECT_EQ(Error("x = [1]\nx[2] = 0\n"), "line 2: IndexError: list assignment index out of range");
  EXPECT_EQ(Error("d = {}\nd['dragged_obj']\n"), "line 2: KeyError: 'dragged_obj'");
  EXPECT_EQ(Error("None[0]"), "line 1: TypeError: 'NoneType' object is not subscriptable");
  EXPECT_EQ(Error("x = 5\nx[0] = 1\n"),
            "line 2: TypeError: 'int' object does not support item assignment");
  EXPECT_EQ(Error("t = (1,)\nt[0] = 2\n"),
            "line 2: TypeError: 'tuple' object does not support item assignment");
  EXPECT_EQ(Error("[1]['a']"),
            "line 1: TypeError: list indices must be integers or slices, not str");
  EXPECT_EQ(Error("[1, 2, 3][1:2:0]"), "line 1: ValueError: slice step cannot be zero");
  EXPECT_EQ(Error("x = [1, 2, 3]\nx[::2] = [1]\n"),
            "line 2: ValueError: attempt to assign sequence of size 1 to extended slice of size 2");
}

TEST(Errors, ValuesAndMethods) {
  EXPECT_EQ(Error("int('abc')"),
            "line 1: ValueError: invalid literal for int() with base 10: 'abc'");
  EXPECT_EQ(Error("int('3.5')"),
            "line 1: ValueError: invalid literal for int() with base 10: '3.5'");
  EXPECT_EQ(Error("float('abc')"), "line 1: ValueError: could not convert string to float: 'abc'");
  EXPECT_EQ(Error("int(None)"),
            "line 1: TypeError: int() argument must be a string, a bytes-like object or a real "
            "number, not 'NoneType'");
  EXPECT_EQ(Error("[1, 2].index(3)"), "line 1: ValueError: 3 is not in list");
  EXPECT_EQ(Error("[1, 2].remove(3)"), "line 1: ValueError: list.remove(x): x not in list");
  EXPECT_EQ(Error("[].pop()"), "line 1: IndexError: pop from empty list");
  EXPECT_EQ(Error("[1].pop(5)"), "line 1: IndexError: pop index out of range");
  EXPECT_EQ(Error("'abc'.index('z')"), "line 1: ValueError: substring not found");
  EXPECT_EQ(Error("{}.pop('k')"), "line 1: KeyError: 'k'");
  EXPECT_EQ(Error("max([])"), "line 1: ValueError: max() arg is an empty sequence");
  EXPECT_EQ(Error("range(1, 2, 0)"), "line 1: ValueError: range() arg 3 must not be zero");
  EXPECT_EQ(Error("range(1.5)"),
            "line 1: TypeError: 'float' object cannot be interpreted as an integer");
  EXPECT_EQ(Error("'a'.join([1, 2])"),
            "line 1: TypeError: sequence item 0: expected str instance, int found");
  EXPECT_EQ(Error("''.split('')"), "line 1: ValueError: empty separator");
  EXPECT_EQ(Error("sum(['a', 'b'], '')"),
            "line 1: TypeError: sum() can't sum strings [use ''.join(seq) instead]");
  EXPECT_EQ(
      Error("dict([(1, 2, 3)])"),
      "line 1: ValueError: dictionary update sequence element #0 has length 3; 2 is required");
  EXPECT_EQ(Error("x = {'a': 1}\nfor k in x:\n    x['b'] = 2\n"),
            "line 2: RuntimeError: dictionary changed size during iteration");
}

TEST(Errors, Unpacking) {
  EXPECT_EQ(Error("a, b = [1, 2, 3]"),
            "line 1: ValueError: too many values to unpack (expected 2)");
  EXPECT_EQ(Error("a, b, c = [1, 2]"),
            "line 1: ValueError: not enough values to unpack (expected 3, got 2)");
  EXPECT_EQ(Error("a, b = 5"), "line 1: TypeError: cannot unpack non-iterable int object");
  EXPECT_EQ(Error("a, b = None"), "line 1: TypeError: cannot unpack non-iterable NoneType object");
  EXPECT_EQ(Error("a, *b, c = [1]"),
            "line 1: ValueError: not enough values to unpack (expected at least 2, got 1)");
  EXPECT_EQ(Error("for i, x in [1, 2]:\n    pass\n"),
            "line 1: TypeError: cannot unpack non-iterable int object");
}

TEST(Errors, FormattingErrors) {
  EXPECT_EQ(Error("'{} {}'.format(1)"),
            "line 1: IndexError: Replacement index 1 out of range for positional args tuple");
  EXPECT_EQ(Error("'{0} {}'.format(1, 2)"),
            "line 1: ValueError: cannot switch from manual field specification to automatic field "
            "numbering");
  EXPECT_EQ(Error("'{x}'.format()"), "line 1: KeyError: 'x'");
  EXPECT_EQ(Error("'%d' % 'a'"),
            "line 1: TypeError: %d format: a real number is required, not str");
  EXPECT_EQ(Error("'%d %d' % (1,)"), "line 1: TypeError: not enough arguments for format string");
  EXPECT_EQ(Error("'%d' % (1, 2)"),
            "line 1: TypeError: not all arguments converted during string formatting");
  EXPECT_EQ(Error("f'{3:d}' if False else f'{1.5:d}'"),
            "line 1: ValueError: Unknown format code 'd' for object of type 'float'");
  EXPECT_EQ(Error("f'{None:>5}'"),
            "line 1: TypeError: unsupported format string passed to NoneType.__format__");
}

TEST(Errors, RaisedAndAsserted) {
  EXPECT_EQ(Error("raise ValueError('bad value')"), "line 1: ValueError: bad value");
  EXPECT_EQ(Error("raise ValueError"), "line 1: ValueError");
  EXPECT_EQ(Error("raise KeyError('k')"), "line 1: KeyError: 'k'");
  EXPECT_EQ(Error("x = 1\nassert x == 2, 'nope'\n"), "line 2: AssertionError: nope");
  EXPECT_EQ(Error("assert False"), "line 1: AssertionError");
  EXPECT_EQ(Error("raise 5"), "line 1: TypeError: exceptions must derive from BaseException");
  EXPECT_EQ(Error("raise"), "line 1: RuntimeError: No active exception to reraise");
  EXPECT_EQ(Error("try:\n    1/0\nexcept 5:\n    pass\n"),
            "line 3: TypeError: catching classes that do not inherit from BaseException is not "
            "allowed");
  // a re-raised error keeps the line it was first raised at
  EXPECT_EQ(Error("try:\n    [][0]\nexcept IndexError:\n    raise\n"),
            "line 2: IndexError: list index out of range");
  // an exception no handler matches goes on
  EXPECT_EQ(Error("try:\n    {}['k']\nexcept ValueError:\n    pass\n"), "line 2: KeyError: 'k'");
}

TEST(Errors, Imports) {
  EXPECT_EQ(Error("import os"), "line 1: ModuleNotFoundError: No module named 'os'");
  EXPECT_EQ(Error("import subprocess"),
            "line 1: ModuleNotFoundError: No module named 'subprocess'");
  EXPECT_EQ(Error("from os import path"), "line 1: ModuleNotFoundError: No module named 'os'");
  EXPECT_EQ(Error("import os.path"), "line 1: ModuleNotFoundError: No module named 'os'");
  EXPECT_EQ(Error("import numpy.random"),
            "line 1: ModuleNotFoundError: No module named 'numpy.random'");
  // CPython also names the file the module was loaded from
  EXPECT_EQ(Error("from math import foo"),
            "line 1: ImportError: cannot import name 'foo' from 'math'");
  EXPECT_EQ(Error("from . import x"),
            "line 1: ImportError: attempted relative import with no known parent package");
}

TEST(Errors, Syntax) {
  EXPECT_EQ(Error("x = (1"), "line 1: SyntaxError: '(' was never closed");
  EXPECT_EQ(Error("x = [1,\n2,\ny = 3\n"), "line 1: SyntaxError: '[' was never closed");
  EXPECT_EQ(Error("x = )"), "line 1: SyntaxError: unmatched ')'");
  EXPECT_EQ(Error("x = (]"),
            "line 1: SyntaxError: closing parenthesis ']' does not match opening parenthesis '('");
  EXPECT_EQ(Error("if x\n  pass\n"), "line 1: SyntaxError: expected ':'");
  EXPECT_EQ(Error("def f()\n    return 1\n"), "line 1: SyntaxError: expected ':'");
  EXPECT_EQ(Error("x = 1 +"), "line 1: SyntaxError: invalid syntax");
  EXPECT_EQ(Error("f(a b)"), "line 1: SyntaxError: invalid syntax. Perhaps you forgot a comma?");
  EXPECT_EQ(
      Error("print 'hello'"),
      "line 1: SyntaxError: Missing parentheses in call to 'print'. Did you mean print(...)?");
  EXPECT_EQ(Error("if x = 1:\n    pass\n"),
            "line 1: SyntaxError: invalid syntax. Maybe you meant '==' or ':=' instead of '='?");
  EXPECT_EQ(Error("x = 'abc"),
            "line 1: SyntaxError: unterminated string literal (detected at line 1)");
  EXPECT_EQ(Error("x = '''abc\ndef\n"),
            "line 1: SyntaxError: unterminated triple-quoted string literal (detected at line 2)");
  EXPECT_EQ(Error("return 5"), "line 1: SyntaxError: 'return' outside function");
  EXPECT_EQ(Error("break"), "line 1: SyntaxError: 'break' outside loop");
  EXPECT_EQ(Error("continue"), "line 1: SyntaxError: 'continue' not properly in loop");
  EXPECT_EQ(Error("f() = 1"),
            "line 1: SyntaxError: cannot assign to function call here. Maybe you meant '==' "
            "instead of '='?");
  EXPECT_EQ(Error("None = 1"), "line 1: SyntaxError: cannot assign to None");
  EXPECT_EQ(Error("for f() in x:\n    pass\n"),
            "line 1: SyntaxError: cannot assign to function call");
  EXPECT_EQ(Error("(a, b) += 1"),
            "line 1: SyntaxError: 'tuple' is an illegal expression for augmented assignment");
  EXPECT_EQ(Error("def f(a, a):\n    pass\n"),
            "line 1: SyntaxError: duplicate argument 'a' in function definition");
  EXPECT_EQ(Error("def f(a=1, b):\n    pass\n"),
            "line 1: SyntaxError: non-default argument follows default argument");
  EXPECT_EQ(Error("f(a=1, 2)"),
            "line 1: SyntaxError: positional argument follows keyword argument");
  EXPECT_EQ(Error("f(a=1, a=2)"), "line 1: SyntaxError: keyword argument repeated: a");
  EXPECT_EQ(Error("x = 1abc"), "line 1: SyntaxError: invalid decimal literal");
  EXPECT_EQ(Error("x = 012"),
            "line 1: SyntaxError: leading zeros in decimal integer literals are not permitted; use "
            "an 0o prefix for octal integers");
  EXPECT_EQ(Error("x = f'{}'"), "line 1: SyntaxError: f-string: empty expression not allowed");
  EXPECT_EQ(Error("x = f'}'"), "line 1: SyntaxError: f-string: single '}' is not allowed");
  EXPECT_EQ(Error("x = f'{x'"), "line 1: SyntaxError: f-string: expecting '}'");
  EXPECT_EQ(Error("x = 1 if 2"), "line 1: SyntaxError: expected 'else' after 'if' expression");
  EXPECT_EQ(Error("try:\n    pass\n"), "line 2: SyntaxError: expected 'except' or 'finally' block");
  EXPECT_EQ(Error("x = 5 $ 3"), "line 1: SyntaxError: invalid syntax");
  EXPECT_EQ(Error("x = \xe2\x80\x9cquoted\xe2\x80\x9d"),
            "line 1: SyntaxError: invalid character '\xe2\x80\x9c' (U+201C)");
  EXPECT_EQ(Error("def f(**k, a):\n    pass\n"),
            "line 1: SyntaxError: arguments cannot follow var-keyword argument");
  EXPECT_EQ(Error("x = {1: 2, 3}"), "line 1: SyntaxError: ':' expected after dictionary key");
  EXPECT_EQ(Error("def f(x):\n    global x\n"),
            "line 2: SyntaxError: name 'x' is parameter and global");
  EXPECT_EQ(Error("nonlocal x"),
            "line 1: SyntaxError: nonlocal declaration not allowed at module level");
  EXPECT_EQ(Error("try:\n    pass\nexcept:\n    pass\nexcept ValueError:\n    pass\n"),
            "line 3: SyntaxError: default 'except:' must be last");
  // not Python's wording: these are things this interpreter does not support
  EXPECT_EQ(Error("x = 1 @ 2"),
            "line 1: SyntaxError: the matrix multiplication operator '@' is not supported");
  EXPECT_EQ(Error("x = 99999999999999999999"),
            "line 1: SyntaxError: integer literal is too large (ints are 64-bit)");
  EXPECT_EQ(Error("x = b'ab'"), "line 1: SyntaxError: bytes literals are not supported");
}

TEST(Errors, Indentation) {
  EXPECT_EQ(Error("  x = 1"), "line 1: IndentationError: unexpected indent");
  EXPECT_EQ(Error("x = 1\n  y = 2\n"), "line 2: IndentationError: unexpected indent");
  EXPECT_EQ(
      Error("def f():\nreturn 1\n"),
      "line 2: IndentationError: expected an indented block after function definition on line 1");
  EXPECT_EQ(Error("if True:\n"),
            "line 1: IndentationError: expected an indented block after 'if' statement on line 1");
  EXPECT_EQ(
      Error("for i in x:\n    pass\nelse:\npass\n"),
      "line 4: IndentationError: expected an indented block after 'else' statement on line 3");
  EXPECT_EQ(Error("for i in range(3):\n    pass\n  x = 1\n"),
            "line 3: IndentationError: unindent does not match any outer indentation level");
  EXPECT_EQ(Error("if x:\n\tpass\n        pass\n"),
            "line 3: TabError: inconsistent use of tabs and spaces in indentation");
}

TEST(Errors, ErrorFieldsAreSeparate) {
  Interpreter interp;
  RunResult r = interp.Run("x = 1\ny = x.missing\n");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error_type, "AttributeError");
  EXPECT_EQ(r.error_message, "'int' object has no attribute 'missing'");
  EXPECT_EQ(r.error_line, 2);
  EXPECT_EQ(r.error, "line 2: AttributeError: 'int' object has no attribute 'missing'");
  EXPECT_TRUE(r.value.is_none());
}

TEST(Errors, OutputBeforeAnErrorIsKept) {
  Interpreter interp;
  RunResult r = interp.Run("print('before')\n1/0\nprint('after')\n");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.output, "before\n");
}

}  // namespace
}  // namespace i2a::script
