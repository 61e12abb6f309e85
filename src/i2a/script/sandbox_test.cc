// Escape and abuse: each attempt is refused with its own error, the process is unharmed, and
// the interpreter runs the next program normally.

#include <gtest/gtest.h>

#include <string>

#include "i2a/script/interpreter.h"
#include "i2a/script/test_helpers.h"

namespace i2a::script {
namespace {

using testing::Error;

// runs an abusive program, then checks the same interpreter still works
std::string RefusedThenUsable(const std::string& source, const Limits& limits = {}) {
  Interpreter interp(limits);
  RunResult bad = interp.Run(source);
  EXPECT_FALSE(bad.ok) << "not refused:\n" << source;
  RunResult good = interp.Run("x = [i * 2 for i in range(3)]\nprint(sum(x))\n");
  EXPECT_TRUE(good.ok) << good.error;
  EXPECT_EQ(good.output, "6\n");
  return bad.error;
}

TEST(Sandbox, NoReflection) {
  EXPECT_EQ(RefusedThenUsable("x = ().__class__.__bases__"),
            "line 1: SandboxError: access to '__class__' is not allowed");
  EXPECT_EQ(RefusedThenUsable("x = {}\ny = x.__dict__"),
            "line 2: SandboxError: access to '__dict__' is not allowed");
  EXPECT_EQ(RefusedThenUsable("def f():\n    pass\nf.__globals__"),
            "line 3: SandboxError: access to '__globals__' is not allowed");
  EXPECT_EQ(RefusedThenUsable("'a'._private"),
            "line 1: SandboxError: access to '_private' is not allowed");
  EXPECT_EQ(RefusedThenUsable("from math import _private"),
            "line 1: SandboxError: access to '_private' is not allowed");
  // refused before anything runs, even in code that would never run
  EXPECT_EQ(RefusedThenUsable("print('first')\nif False:\n    x = [].__class__\n"),
            "line 3: SandboxError: access to '__class__' is not allowed");
  // and inside f-string fields
  EXPECT_EQ(RefusedThenUsable("x = f'{().__class__}'"),
            "line 1: SandboxError: access to '__class__' is not allowed");
  EXPECT_EQ(RefusedThenUsable("'{0.__class__}'.format(1)"),
            "line 1: SandboxError: attribute access in format fields is not allowed");
}

// __name__ reads a str and nothing else: what lies behind it, and every other dunder of the
// values that have one, stay refused
TEST(Sandbox, NameIsTheOnlyDunder) {
  for (const char* attribute :
       {"__qualname__", "__module__", "__class__", "__self__", "__objclass__", "__globals__",
        "__code__", "__closure__", "__dict__", "__mro__", "__bases__", "__subclasses__",
        "__builtins__", "__func__", "__wrapped__", "__call__"}) {
    for (const char* object : {"len", "str", "str.lower", "[].append", "f", "ValueError",
                               "type(None)", "math", "f.__name__"}) {
      EXPECT_EQ(RefusedThenUsable(std::string("import math\ndef f():\n    pass\nx = ") + object +
                                  "." + attribute),
                std::string("line 4: SandboxError: access to '") + attribute + "' is not allowed");
    }
  }
  EXPECT_EQ(RefusedThenUsable("def f():\n    pass\nf.__name__ = 'g'"),
            "line 3: AttributeError: 'function' object attribute '__name__' is read-only");
  EXPECT_EQ(RefusedThenUsable("def f():\n    pass\ndel f.__name__"),
            "line 3: AttributeError: 'function' object attribute '__name__' is read-only");
  EXPECT_EQ(RefusedThenUsable("from math import __name__"),
            "line 1: SandboxError: access to '__name__' is not allowed");
  EXPECT_EQ(RefusedThenUsable("def f():\n    pass\n'{0.__name__}'.format(f)"),
            "line 3: SandboxError: attribute access in format fields is not allowed");
  // an unbound method is as closed as a bound one: it runs the method on its argument only
  EXPECT_EQ(RefusedThenUsable("str.lower.__self__"),
            "line 1: SandboxError: access to '__self__' is not allowed");
  EXPECT_EQ(RefusedThenUsable("x = str.mro()"),
            "line 1: AttributeError: type object 'str' has no attribute 'mro'");
  EXPECT_EQ(RefusedThenUsable("x = type.__subclasses__"),
            "line 1: SandboxError: access to '__subclasses__' is not allowed");
}

TEST(Sandbox, DangerousNamesDoNotExist) {
  for (const char* name :
       {"eval",       "exec",         "compile",    "open",     "input",   "getattr",
        "setattr",    "delattr",      "globals",    "locals",   "vars",    "dir",
        "__import__", "breakpoint",   "exit",       "quit",     "help",    "memoryview",
        "object",     "__builtins__", "__loader__", "__spec__", "__file__"}) {
    EXPECT_EQ(RefusedThenUsable(std::string("x = ") + name),
              std::string("line 1: NameError: name '") + name + "' is not defined");
  }
  EXPECT_EQ(RefusedThenUsable("open('/etc/passwd').read()"),
            "line 1: NameError: name 'open' is not defined");
  EXPECT_EQ(RefusedThenUsable("eval('1')"), "line 1: NameError: name 'eval' is not defined");
  EXPECT_EQ(RefusedThenUsable("exec('import os')"),
            "line 1: NameError: name 'exec' is not defined");
  EXPECT_EQ(RefusedThenUsable("__import__('os').system('ls')"),
            "line 1: NameError: name '__import__' is not defined");
  EXPECT_EQ(RefusedThenUsable("print('x', file=None)"),
            "line 1: TypeError: print() got an unexpected keyword argument 'file'");
}

TEST(Sandbox, NoModulesBeyondTheHostOnes) {
  for (const char* module : {"os", "sys", "subprocess", "socket", "shutil", "pathlib", "io",
                             "importlib", "builtins", "ctypes", "pickle", "random", "threading"}) {
    EXPECT_EQ(RefusedThenUsable(std::string("import ") + module),
              std::string("line 1: ModuleNotFoundError: No module named '") + module + "'");
  }
  EXPECT_EQ(RefusedThenUsable("import time\nt = time.time()"),
            "line 2: AttributeError: module 'time' has no attribute 'time'");
}

TEST(Sandbox, RefusedConstructs) {
  EXPECT_EQ(RefusedThenUsable("class A:\n    pass\n"),
            "line 1: SandboxError: class definitions are not allowed");
  EXPECT_EQ(RefusedThenUsable("@decorator\ndef f():\n    pass\n"),
            "line 1: SandboxError: decorators are not allowed");
  EXPECT_EQ(RefusedThenUsable("with open('x') as f:\n    pass\n"),
            "line 1: SandboxError: 'with' statements are not allowed");
  EXPECT_EQ(RefusedThenUsable("def g():\n    yield 1\n"),
            "line 2: SandboxError: 'yield' is not allowed (no generators)");
  EXPECT_EQ(RefusedThenUsable("async def f():\n    pass\n"),
            "line 1: SandboxError: 'async' is not allowed");
  EXPECT_EQ(RefusedThenUsable("def f():\n    await x\n"),
            "line 2: SandboxError: 'await' is not allowed");
}

TEST(Sandbox, StepLimit) {
  Limits limits;
  limits.max_steps = 10'000;
  EXPECT_EQ(RefusedThenUsable("while True:\n    pass\n", limits),
            "line 2: ResourceError: step limit 10000 exceeded");
  // with the default limits too
  EXPECT_EQ(RefusedThenUsable("while True: pass"),
            "line 1: ResourceError: step limit 1000000 exceeded");
  // work without loops: exponential recursion
  EXPECT_EQ(
      RefusedThenUsable("def f(n):\n    return 1 if n == 0 else f(n - 1) + f(n - 1)\nf(40)\n"),
      "line 2: ResourceError: step limit 1000000 exceeded");
  // the limit cannot be caught
  EXPECT_EQ(RefusedThenUsable("while True:\n    try:\n        while True:\n            pass\n"
                              "    except:\n        pass\n",
                              limits),
            "line 3: ResourceError: step limit 10000 exceeded");
  EXPECT_EQ(
      RefusedThenUsable("try:\n    while True:\n        pass\nfinally:\n    print('no')\n", limits),
      "line 2: ResourceError: step limit 10000 exceeded");
}

TEST(Sandbox, LoopIterationLimit) {
  Limits limits;
  limits.max_loop_iterations = 1000;
  EXPECT_EQ(RefusedThenUsable("for i in range(10**6):\n    pass\n", limits),
            "line 1: ResourceError: loop iteration limit 1000 exceeded");
  EXPECT_EQ(RefusedThenUsable("i = 0\nwhile i >= 0:\n    i += 1\n", limits),
            "line 2: ResourceError: loop iteration limit 1000 exceeded");
  EXPECT_EQ(RefusedThenUsable("x = [i for i in range(5000)]", limits),
            "line 1: ResourceError: loop iteration limit 1000 exceeded");
  // a limit per loop: many short loops are fine
  Interpreter interp(limits);
  EXPECT_TRUE(interp.Run("for i in range(300):\n    for j in range(900):\n        pass\n").ok);
}

TEST(Sandbox, RecursionLimit) {
  EXPECT_EQ(RefusedThenUsable("def f():\n    return f()\nf()\n"),
            "line 2: ResourceError: recursion depth limit 100 exceeded");
  EXPECT_EQ(RefusedThenUsable("def a(n):\n    return b(n)\ndef b(n):\n    return a(n)\na(1)\n"),
            "line 4: ResourceError: recursion depth limit 100 exceeded");
  Limits limits;
  limits.max_recursion_depth = 10;
  EXPECT_EQ(RefusedThenUsable("f = lambda n: f(n + 1)\nf(0)\n", limits),
            "line 1: ResourceError: recursion depth limit 10 exceeded");
  // the recursion limit cannot be caught either
  EXPECT_EQ(RefusedThenUsable("def f():\n    try:\n        return f()\n    except Exception:\n"
                              "        return 0\nf()\n"),
            "line 3: ResourceError: recursion depth limit 100 exceeded");
}

TEST(Sandbox, HugeAllocationsAreRefusedBeforeAllocating) {
  EXPECT_EQ(RefusedThenUsable("x = [0] * 10**9"),
            "line 1: ResourceError: list size limit 100000 exceeded");
  EXPECT_EQ(RefusedThenUsable("x = [0] * 10**18"),
            "line 1: ResourceError: list size limit 100000 exceeded");
  EXPECT_EQ(RefusedThenUsable("x = 'a' * 10**9"),
            "line 1: ResourceError: string size limit 1000000 exceeded");
  EXPECT_EQ(RefusedThenUsable("x = 'ab' * 9223372036854775807"),
            "line 1: ResourceError: string size limit 1000000 exceeded");
  EXPECT_EQ(RefusedThenUsable("x = (1, 2) * 10**6"),
            "line 1: ResourceError: tuple size limit 100000 exceeded");
  EXPECT_EQ(RefusedThenUsable("x = list(range(10**9))"),
            "line 1: ResourceError: list size limit 100000 exceeded");
  EXPECT_EQ(RefusedThenUsable("x = f'{1:>1000000000}'"),
            "line 1: ResourceError: string size limit 1000000 exceeded");
  EXPECT_EQ(RefusedThenUsable("x = '{:>999999999}'.format(1)"),
            "line 1: ResourceError: string size limit 1000000 exceeded");
  EXPECT_EQ(RefusedThenUsable("x = '%999999999d' % 1"),
            "line 1: ResourceError: string size limit 1000000 exceeded");
  EXPECT_EQ(RefusedThenUsable("x = 'a'.zfill(10**9)"),
            "line 1: ResourceError: string size limit 1000000 exceeded");
  EXPECT_EQ(RefusedThenUsable("x = ('x' * 1000).replace('x', 'y' * 10000)"),
            "line 1: ResourceError: string size limit 1000000 exceeded");
  Limits small_memory;
  small_memory.max_memory_bytes = 16 << 20;
  EXPECT_EQ(RefusedThenUsable("x = [[0] * 100000 for i in range(100000)]", small_memory),
            "line 1: ResourceError: memory limit 16777216 bytes exceeded");
  EXPECT_EQ(RefusedThenUsable("x = ['a' * 1000000 for i in range(100000)]", small_memory),
            "line 1: ResourceError: memory limit 16777216 bytes exceeded");
}

TEST(Sandbox, GrowingContainersHitTheirLimits) {
  EXPECT_EQ(RefusedThenUsable("x = []\nwhile True:\n    x.append(1)\n"),
            "line 3: ResourceError: list size limit 100000 exceeded");
  EXPECT_EQ(RefusedThenUsable("d = {}\ni = 0\nwhile True:\n    d[i] = i\n    i += 1\n"),
            "line 4: ResourceError: dict size limit 100000 exceeded");
  EXPECT_EQ(RefusedThenUsable("s = 'x'\nwhile True:\n    s = s + s\n"),
            "line 3: ResourceError: string size limit 1000000 exceeded");
  EXPECT_EQ(RefusedThenUsable("x = [1]\nwhile True:\n    x += x\n"),
            "line 3: ResourceError: list size limit 100000 exceeded");
  EXPECT_EQ(RefusedThenUsable("x = [1]\nwhile True:\n    x.extend(x)\n"),
            "line 3: ResourceError: list size limit 100000 exceeded");
}

TEST(Sandbox, HugeIntegersOverflowInsteadOfGrowing) {
  EXPECT_EQ(RefusedThenUsable("x = 2**10**10"),
            "line 1: OverflowError: integer result too large (ints are 64-bit)");
  EXPECT_EQ(RefusedThenUsable("x = 9223372036854775807 + 1"),
            "line 1: OverflowError: integer result too large (ints are 64-bit)");
  EXPECT_EQ(RefusedThenUsable("x = -9223372036854775807 - 2"),
            "line 1: OverflowError: integer result too large (ints are 64-bit)");
  EXPECT_EQ(RefusedThenUsable("x = (-9223372036854775807 - 1) // -1"),
            "line 1: OverflowError: integer result too large (ints are 64-bit)");
  EXPECT_EQ(RefusedThenUsable("x = 1 << 64"),
            "line 1: OverflowError: integer result too large (ints are 64-bit)");
  EXPECT_EQ(RefusedThenUsable("x = 10.0 ** 400"),
            "line 1: OverflowError: (34, 'Numerical result out of range')");
  EXPECT_EQ(RefusedThenUsable("x = int(1e300)"),
            "line 1: OverflowError: integer result too large (ints are 64-bit)");
  EXPECT_EQ(RefusedThenUsable("x = int('9' * 30)"),
            "line 1: OverflowError: int too large (ints are 64-bit)");
  // results that fit are exact
  EXPECT_EQ(
      testing::Eval("(-9223372036854775807 - 1) % -1, 3 ** 39, -(2 ** 62) * 2, 1 ** 10 ** 18"),
      "(0, 4052555153018976267, -9223372036854775808, 1)");
}

TEST(Sandbox, ExtremeIntegersNeverReachUndefinedBehaviour) {
  // each of these once divided by -1 in 64 bits, stepped past the end of an index, or cast an
  // out-of-range float to an int
  EXPECT_EQ(testing::Eval("pow(-9223372036854775807 - 1, 3, -1), pow(3, 200, 1000), pow(-7, 3, 5)"),
            "(0, 1, 2)");
  EXPECT_EQ(
      testing::Eval("[1, 2, 3, 4, 5, 6][5::9223372036854775807], 'abcdef'[1::9223372036854775807], "
                    "[1, 2, 3][::-9223372036854775807 - 1]"),
      "([6], 'b', [3])");
  EXPECT_EQ(
      testing::Output(
          "import numpy as np\nprint(np.array([2**62]) * 4, np.sum(np.array([2**62, 2**62])))\n"),
      "[1.8446744073709552e+19] 9.223372036854776e+18\n");
  EXPECT_EQ(RefusedThenUsable("range(-9223372036854775807 - 1, 9223372036854775807)"),
            "line 1: OverflowError: range() has more than 2**63 - 1 items");
  EXPECT_EQ(RefusedThenUsable("'a'.center(2**62)"),
            "line 1: ResourceError: string size limit 1000000 exceeded");
  EXPECT_EQ(RefusedThenUsable("'a'.ljust(9223372036854775807, 'é')"),
            "line 1: ResourceError: string size limit 1000000 exceeded");
}

TEST(Sandbox, TimeLimit) {
  Limits limits;
  limits.max_seconds = 0.05;
  limits.max_steps = 1'000'000'000;
  limits.max_loop_iterations = 1'000'000'000;
  EXPECT_EQ(RefusedThenUsable("while True:\n    pass\n", limits),
            "line 1: ResourceError: time limit 0.05 s exceeded");
}

TEST(Sandbox, OutputLimit) {
  Limits limits;
  limits.max_output_bytes = 100;
  EXPECT_EQ(RefusedThenUsable("for i in range(100):\n    print('0123456789')\n", limits),
            "line 2: ResourceError: output size limit 100 exceeded");
}

TEST(Sandbox, SourceSizeLimit) {
  Limits limits;
  limits.max_source_bytes = 1000;
  EXPECT_EQ(RefusedThenUsable(std::string(1001, '#'), limits),
            "ResourceError: source size limit 1000 bytes exceeded");
}

TEST(Sandbox, DeepNestingInTheParser) {
  Limits limits;
  limits.max_source_bytes = 10'000'000;
  EXPECT_EQ(RefusedThenUsable("x = " + std::string(100'000, '('), limits),
            "line 1: SyntaxError: too many nested parentheses");
  EXPECT_EQ(RefusedThenUsable("x = " + std::string(100'000, '['), limits),
            "line 1: SyntaxError: too many nested parentheses");
  EXPECT_EQ(RefusedThenUsable("x = " + std::string(100'000, '-') + "1", limits),
            "line 1: SyntaxError: expression is nested too deeply");
  std::string nots;
  for (int i = 0; i < 50'000; ++i) nots += "not ";
  EXPECT_EQ(RefusedThenUsable("x = " + nots + "1", limits),
            "line 1: SyntaxError: expression is nested too deeply");
  std::string sum = "x = 1";
  for (int i = 0; i < 50'000; ++i) sum += "+1";
  EXPECT_EQ(RefusedThenUsable(sum, limits), "line 1: SyntaxError: expression is nested too deeply");
  std::string attributes = "x = y";
  for (int i = 0; i < 50'000; ++i) attributes += ".a";
  EXPECT_EQ(RefusedThenUsable(attributes, limits),
            "line 1: SyntaxError: expression is nested too deeply");
  std::string calls = "x = f";
  for (int i = 0; i < 50'000; ++i) calls += "()";
  EXPECT_EQ(RefusedThenUsable(calls, limits),
            "line 1: SyntaxError: expression is nested too deeply");
  std::string powers = "x = 2";
  for (int i = 0; i < 50'000; ++i) powers += "**2";
  EXPECT_EQ(RefusedThenUsable(powers, limits),
            "line 1: SyntaxError: expression is nested too deeply");
  std::string ternary = "x = 1";
  for (int i = 0; i < 50'000; ++i) ternary += " if 1 else 1";
  EXPECT_EQ(RefusedThenUsable(ternary, limits),
            "line 1: SyntaxError: expression is nested too deeply");
  std::string lambdas = "x = ";
  for (int i = 0; i < 50'000; ++i) lambdas += "lambda: ";
  EXPECT_EQ(RefusedThenUsable(lambdas + "1", limits),
            "line 1: SyntaxError: expression is nested too deeply");
  std::string blocks;
  for (int i = 0; i < 150; ++i) blocks += std::string(i, ' ') + "if True:\n";
  EXPECT_EQ(RefusedThenUsable(blocks + std::string(150, ' ') + "pass\n", limits),
            "line 101: IndentationError: too many levels of indentation");
  // a long flat program, and a long elif chain, are fine
  std::string flat;
  for (int i = 0; i < 20'000; ++i) flat += "x = 1\n";
  std::string elifs = "x = 3\nif x == 0:\n    pass\n";
  for (int i = 1; i < 5'000; ++i) elifs += "elif x == " + std::to_string(i) + ":\n    pass\n";
  Interpreter interp(limits);
  EXPECT_TRUE(interp.Run(flat).ok);
  EXPECT_TRUE(interp.Run(elifs).ok);
}

TEST(Sandbox, DeepValuesDoNotExhaustTheStack) {
  // deeply nested values: repr, ==, hash and destruction neither recurse without bound
  EXPECT_EQ(RefusedThenUsable("x = []\nfor i in range(50000):\n    x = [x]\nprint(x)\n"),
            "line 4: RecursionError: maximum recursion depth exceeded while getting the repr of an "
            "object");
  EXPECT_EQ(RefusedThenUsable("x = []\ny = []\nfor i in range(50000):\n    x = [x]\n    y = [y]\n"
                              "print(x == y)\n"),
            "line 6: RecursionError: maximum recursion depth exceeded in comparison");
  EXPECT_EQ(RefusedThenUsable("t = ()\nfor i in range(50000):\n    t = (t,)\nd = {t: 1}\n"),
            "line 4: RecursionError: maximum recursion depth exceeded while hashing");
  // a long chain is freed at the end of the run without recursing
  Interpreter interp;
  EXPECT_TRUE(interp.Run("x = {}\nfor i in range(90000):\n    x = {'next': x}\nx = None\n").ok);
  EXPECT_TRUE(interp.Run("x = ()\nfor i in range(90000):\n    x = (x,)\n").ok);
}

TEST(Sandbox, ExponentialValuesCostSteps) {
  // a value shared 2**60 times over: printing or comparing it runs out of steps, not forever
  EXPECT_EQ(RefusedThenUsable("x = [0]\ny = [0]\nfor i in range(60):\n    x = [x, x]\n"
                              "    y = [y, y]\nx == y\n"),
            "line 6: ResourceError: step limit 1000000 exceeded");
  EXPECT_EQ(RefusedThenUsable("x = [0]\nfor i in range(60):\n    x = [x, x]\ns = str(x)\n"),
            "line 4: ResourceError: string size limit 1000000 exceeded");
  EXPECT_EQ(RefusedThenUsable("t = (0,)\nfor i in range(60):\n    t = (t, t)\nhash(t)\n"),
            "line 4: ResourceError: step limit 1000000 exceeded");
}

TEST(Sandbox, NativeStackLimitBacksUpRecursion) {
  Limits limits;
  limits.max_recursion_depth = 100'000;
  limits.max_stack_bytes = 256 << 10;
  EXPECT_EQ(RefusedThenUsable("def f(n):\n    return f(n + 1)\nf(0)\n", limits),
            "line 2: ResourceError: stack limit 262144 bytes exceeded (expressions or calls "
            "nested too deeply)");
}

TEST(Sandbox, CyclesDoNotBreakRepr) {
  EXPECT_EQ(testing::Output("x = [1]\nx.append(x)\nprint(x, x == x)\nd = {'a': 1}\nd['d'] = d\n"
                            "print(d)\nt = ([],)\nt[0].append(t)\nprint(t)\n"),
            "[1, [...]] True\n{'a': 1, 'd': {...}}\n([(...)],)\n");
}

TEST(Sandbox, LimitsAreSettable) {
  Limits limits;
  limits.max_container_size = 10;
  limits.max_string_bytes = 10;
  Interpreter interp(limits);
  EXPECT_EQ(interp.Run("x = list(range(11))").error,
            "line 1: ResourceError: list size limit 10 exceeded");
  EXPECT_EQ(interp.Run("x = 'a' * 11").error,
            "line 1: ResourceError: string size limit 10 exceeded");
  limits.max_container_size = 100;
  interp.set_limits(limits);
  EXPECT_TRUE(interp.Run("x = list(range(11))").ok);
  EXPECT_EQ(interp.limits().max_container_size, 100);
}

}  // namespace
}  // namespace i2a::script
