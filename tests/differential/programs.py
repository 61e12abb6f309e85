#!/usr/bin/python3
"""Programs for the differential test of the interpreter against CPython.

Generates small programs in the interpreter's subset (expressions, comprehensions, string methods
and formatting, slicing, sets, exceptions, recursion), or reads program files, runs each here in
CPython and writes one JSON line per program: {"id", "source", "output", "error"}, where error
is the name of the exception that ended the program (null when none). The C++ side
(tests/differential_test.cc) runs the same sources in the interpreter and compares.

  programs.py generate --seed 1 --count 3000         # programs 1-0 ... 1-2999
  programs.py generate --seed 1 --only 17 --show     # program 1-17's text, to replay a mismatch
  programs.py replay DIR...                          # files CPython parses and may run safely

Run with PYTHONHASHSEED=0: the interpreter hashes str as CPython does with that seed, so sets of
strings print in the same order.
"""

import argparse
import ast
import io
import json
import os
import random
import resource
import signal
import sys

# ---------------------------------------------------------------- the generator

WORDS = ["apple", "Banana", "cherry", "kiwi", "Mango", "fig", "b", "", "a b", "z"]
TEXTS = ["hello world", "  padded  ", "a,b,,c", "Mississippi", "CamelCaseText", "x-y-z",
         "123", "3.5", "Tab\there", "line1\nline2", "ÄÖü straße", "", "ab", "The Quick Fox"]
SEPARATORS = [",", " ", "-", "ss", "", "x"]
SHORT_NUMERALS = ["'ff'", "'101'", "'zz'", "'Q'", "'-7f'", "'0x1f'", "'12'", "' 7 '", "s[:4]"]


class Generator:
    """One program from one seed: a few variables of known types, then statements on them."""

    def __init__(self, seed):
        self.r = random.Random(seed)
        self.lines = []
        self.functions = []

    # -- leaves

    def int_literal(self):
        r = self.r
        return str(r.choice([0, 1, 2, 3, 5, 7, 10, 42, 100, -1, -3, -8, 255, 1000, 12345]))

    def float_literal(self):
        return self.r.choice(["0.5", "1.25", "-2.5", "3.0", "0.1", "2.675", "1e3", "-0.0",
                              "1.5e-5", "123.456", "7.0", "0.3"])

    def str_literal(self):
        return repr(self.r.choice(WORDS + TEXTS))

    # -- expressions by type; depth bounds nesting

    def int_expr(self, d=2):
        r = self.r
        if d <= 0 or r.random() < 0.25:
            return r.choice([self.int_literal(), "i", "j", "k"])
        a, b = self.int_expr(d - 1), self.int_expr(d - 1)
        choices = [
            lambda: f"({a} + {b})", lambda: f"({a} - {b})", lambda: f"({a} * {b})",
            lambda: f"({a} // {b})", lambda: f"({a} % {b})", lambda: f"(-{a})",
            lambda: f"({a} & {b})", lambda: f"({a} | {b})", lambda: f"({a} ^ {b})",
            lambda: f"(~{a})", lambda: f"({a} >> {r.randint(0, 4)})",
            lambda: f"({a} << {r.randint(0, 6)})", lambda: f"{r.randint(-4, 9)} ** {r.randint(0, 5)}",
            lambda: f"abs({a})", lambda: f"len({self.str_expr(d - 1)})",
            lambda: f"len({self.list_expr(d - 1)})", lambda: f"len({self.set_expr(d - 1)})",
            lambda: f"max({a}, {b})", lambda: f"min({self.list_expr(d - 1)})",
            lambda: f"sum({self.list_expr(d - 1)})", lambda: f"int({self.float_expr(d - 1)})",
            lambda: f"round({self.float_expr(d - 1)})", lambda: f"int({r.choice(['7', '-12', ' 42 ', '0x1f', '3.5', 'abc', '1_000'])!r})",
            lambda: f"ord({self.str_expr(d - 1)}[0])", lambda: f"{self.str_expr(d - 1)}.count({self.sep()})",
            lambda: f"{self.str_expr(d - 1)}.find({self.sep()})",
            lambda: f"{self.list_expr(d - 1)}.index({a})", lambda: f"divmod({a}, {b})[{r.randint(0, 1)}]",
            lambda: f"pow({a}, {r.randint(0, 3)}, {r.choice(['7', '10', '-3', '1'])})",
            lambda: f"({a} if {self.bool_expr(d - 1)} else {b})", lambda: f"hash({a})",
            # short texts: a long one in base 36 passes 64 bits
            lambda: f"int({r.choice(SHORT_NUMERALS)}, {r.choice(['16', '2', '36', '0'])})",
            lambda: f"{self.list_expr(d - 1)}[{a}]", lambda: f"D.get({self.str_expr(d - 1)}, {b})",
            lambda: f"sorted({self.set_expr(d - 1)})[{r.randint(-2, 2)}]",
            lambda: f"int({r.choice(['True', 'False'])}) + {a}",
        ]
        return r.choice(choices)()

    def float_expr(self, d=2):
        r = self.r
        if d <= 0 or r.random() < 0.3:
            return r.choice([self.float_literal(), "x", "y"])
        a, b = self.float_expr(d - 1), self.float_expr(d - 1)
        i = self.int_expr(d - 1)
        choices = [
            lambda: f"({a} + {b})", lambda: f"({a} * {b})", lambda: f"({a} / {b})",
            lambda: f"({i} / {self.int_expr(d - 1)})", lambda: f"({a} // {b})",
            lambda: f"({a} % {b})", lambda: f"float({i})", lambda: f"round({a}, {r.randint(-1, 3)})",
            lambda: f"abs({a})", lambda: f"({a} ** 2)", lambda: f"float({self.str_literal()})",
            lambda: f"math.sqrt(abs({a}))", lambda: f"math.floor({a}) + 0.5",
            lambda: f"max({a}, {i})", lambda: f"sum([{a}, {b}, {i}])",
        ]
        return r.choice(choices)()

    def sep(self):
        return repr(self.r.choice(SEPARATORS))

    def str_expr(self, d=2):
        r = self.r
        if d <= 0 or r.random() < 0.25:
            return r.choice([self.str_literal(), "s", "t"])
        s = self.str_expr(d - 1)
        i = self.int_expr(d - 1)
        spec = r.choice(["", ">8", "<6", "^9", "*^7", "05d", "+d", ",", "x", "#x", "08b", "o",
                         ".2f", "10.3f", ".1e", "g", ".3g", "%", ".1%", "e", "_", "=+8"])
        choices = [
            lambda: f"{s}.upper()", lambda: f"{s}.lower()", lambda: f"{s}.strip()",
            lambda: f"{s}.title()", lambda: f"{s}.capitalize()", lambda: f"{s}.replace({self.sep()}, {self.str_literal()})",
            lambda: f"{s}[{i}]", lambda: f"{s}[{self.slice()}]", lambda: f"({s} + {self.str_expr(d - 1)})",
            lambda: f"({s} * {r.randint(0, 3)})", lambda: f"str({i})", lambda: f"str({self.float_expr(d - 1)})",
            lambda: f"repr({s})", lambda: f"repr({self.list_expr(d - 1)})", lambda: f"str({self.set_expr(d - 1)})",
            lambda: f"{self.sep()}.join({self.strlist_expr(d - 1)})",
            lambda: f"{s}.center({r.randint(0, 12)}, {r.choice(['*', '-', ' '])!r})",
            lambda: f"{s}.ljust({r.randint(0, 10)})", lambda: f"{s}.rjust({r.randint(0, 10)}, '.')",
            lambda: f"{s}.zfill({r.randint(0, 8)})", lambda: f"hex({i})", lambda: f"bin({i})",
            lambda: f"oct({i})", lambda: f"chr(65 + abs({i}) % 50)",
            # f-strings hold only leaves without backslashes: 3.11 allows neither nested quotes
            # of the same kind nor backslashes there (the interpreter allows both)
            lambda: (f'f"{{{self.int_expr(0)}:{spec}}}"' if self.int_spec(spec)
                     else f'f"{{{self.float_expr(0)}:{spec}}}"'),
            lambda: f'f"[{{{self.fstring_str()}!r:>12}}] {{{self.int_expr(0)}}}"',
            lambda: f'f"{{{self.fstring_str()}=}} {{S}} {{{self.float_expr(0)}=:.3f}}"',
            lambda: f"'%s-%d' % ({s}, {i})", lambda: f"'%5.2f|%-4s|%x' % ({self.float_expr(d - 1)}, {s}, abs({i}))",
            lambda: f"'{{}} and {{!r}}'.format({s}, {i})", lambda: f"'{{0:>{r.randint(1, 9)}}}'.format({s})",
            lambda: f"{s}.removeprefix({self.str_literal()})", lambda: f"{s}.partition({self.sep()})[{r.randint(0, 2)}]",
            lambda: f"({s} if {self.bool_expr(d - 1)} else {self.str_expr(d - 1)})",
            lambda: f"''.join(sorted({s}))", lambda: f"''.join(reversed({s}))",
            lambda: f"{s}.split({self.sep()})[{r.randint(-1, 1)}]",
            lambda: f"type({self.any_expr(d - 1)}).__name__", lambda: f"str.upper({s})",
            lambda: f"str.join({self.sep()}, {self.strlist_expr(d - 1)})",
            lambda: f"{r.choice(['len', 'sorted', 'str.lower', 'abs', 'f', 'g'])}.__name__",
        ]
        return r.choice(choices)()

    def fstring_str(self):
        return self.r.choice(["s", "t", repr(self.r.choice(WORDS))])

    @staticmethod
    def int_spec(spec):
        return any(c in spec for c in "dxbo") or spec in ("", ",", "_", ">8", "<6", "^9", "*^7", "=+8")

    def slice(self):
        r = self.r
        parts = [r.choice(["", str(r.randint(-6, 8))]) for _ in range(2)]
        text = ":".join(parts)
        if r.random() < 0.4:
            text += ":" + r.choice(["", "-1", "2", "-2", "3"])
        return text

    def list_expr(self, d=2):
        r = self.r
        if d <= 0 or r.random() < 0.25:
            return r.choice(["L", "M", "[3, 1, 2]", "[]", "[5, -2, 5, 0]", "list(range(6))"])
        xs = self.list_expr(d - 1)
        choices = [
            lambda: f"sorted({xs})", lambda: f"sorted({xs}, reverse=True)", lambda: f"{xs}[{self.slice()}]",
            lambda: f"({xs} + {self.list_expr(d - 1)})", lambda: f"({xs} * {r.randint(0, 2)})",
            lambda: f"[v * {self.int_expr(0)} for v in {xs}]", lambda: f"[v for v in {xs} if v % 2]",
            lambda: f"[v + w for v in {xs} for w in range(2)]", lambda: f"list(reversed({xs}))",
            lambda: f"list(map(abs, {xs}))", lambda: f"list(filter(None, {xs}))",
            lambda: f"sorted({xs}, key=lambda v: (v % 3, -v))", lambda: f"list({self.set_expr(d - 1)})",
            lambda: f"sorted({self.set_expr(d - 1)})", lambda: f"[len(w) for w in {self.strlist_expr(d - 1)}]",
            lambda: f"list(range({self.int_expr(0)}, {self.int_expr(0)}, {r.choice(['1', '2', '-1', '3'])}))",
            lambda: f"[p[0] * p[1] for p in zip({xs}, {self.list_expr(d - 1)})]",
            lambda: f"[i2 for i2, v in enumerate({xs}) if v > 0]", lambda: f"list(divmod({self.int_expr(0)}, {self.int_expr(0)}))",
            lambda: f"[f(v) for v in {xs}]",
        ]
        return r.choice(choices)()

    def strlist_expr(self, d=2):
        r = self.r
        if d <= 0 or r.random() < 0.3:
            return r.choice(["W", repr(r.sample(WORDS, 3)), "[]"])
        ws = self.strlist_expr(d - 1)
        choices = [
            lambda: f"sorted({ws})", lambda: f"sorted({ws}, key=str.lower)", lambda: f"sorted({ws}, key=len)",
            lambda: f"list(map(str.upper, {ws}))", lambda: f"{self.str_expr(d - 1)}.split()",
            lambda: f"{self.str_expr(d - 1)}.split({self.sep()})", lambda: f"[w.strip() for w in {ws} if w]",
            lambda: f"[str(v) for v in {self.list_expr(d - 1)}]", lambda: f"sorted({self.strset_expr(d - 1)})",
            lambda: f"list(map(str.title, {ws}))", lambda: f"{ws}[::-1]",
            lambda: f"{self.str_expr(d - 1)}.splitlines()", lambda: f"list({self.str_expr(0)})",
        ]
        return r.choice(choices)()

    def set_expr(self, d=2):
        r = self.r
        if d <= 0 or r.random() < 0.25:
            return r.choice(["S", "U", "{1, 2, 3}", "set()", "{9, 17, 1, 33, 8}", "{-1, -2, 0}",
                             "set(range(5))", "{2.5, 1, 1.0, True}", "{100, 36, 4}", "set(L)",
                             "{(1, 2), (2, 1)}", "{n * 8 for n in range(6)}"])
        a = self.set_expr(d - 1)
        b = self.set_expr(d - 1)
        choices = [
            lambda: f"({a} | {b})", lambda: f"({a} & {b})", lambda: f"({a} - {b})", lambda: f"({a} ^ {b})",
            lambda: f"{a}.union({self.list_expr(d - 1)})", lambda: f"{a}.intersection({self.list_expr(d - 1)})",
            lambda: f"{a}.difference({b}, {self.list_expr(d - 1)})", lambda: f"{a}.symmetric_difference({self.list_expr(d - 1)})",
            lambda: f"{{v % 7 for v in {self.list_expr(d - 1)}}}", lambda: f"set({self.list_expr(d - 1)})",
            lambda: f"{{v for v in {a} if v != 1}}", lambda: f"{{*{a}, {self.int_expr(0)}}}",
            lambda: f"{a}.copy()", lambda: f"{{len(w) for w in {self.strlist_expr(d - 1)}}}",
        ]
        return r.choice(choices)()

    def strset_expr(self, d=2):
        r = self.r
        if d <= 0 or r.random() < 0.4:
            return r.choice(["T", "{'a', 'b', 'c'}", "set('hello')", "set(W)", "{'x', 'apple', ''}"])
        a, b = self.strset_expr(d - 1), self.strset_expr(d - 1)
        return r.choice([f"({a} | {b})", f"({a} & {b})", f"({a} - {b})", f"({a} ^ {b})",
                         f"{{w.lower() for w in {self.strlist_expr(d - 1)}}}",
                         f"set({self.str_expr(d - 1)}.split())"])

    def dict_expr(self, d=2):
        r = self.r
        if d <= 0 or r.random() < 0.3:
            return r.choice(["D", "{'a': 1, 'b': 2}", "{}", "dict(x=1, y=2)"])
        return r.choice([
            f"{{w: len(w) for w in {self.strlist_expr(d - 1)}}}",
            f"dict(zip({self.strlist_expr(d - 1)}, {self.list_expr(d - 1)}))",
            f"{{**{self.dict_expr(d - 1)}, 'z': {self.int_expr(0)}}}",
            f"{{v: v * v for v in {self.set_expr(d - 1)}}}",
            f"({self.dict_expr(d - 1)} | {self.dict_expr(d - 1)})",
        ])

    def bool_expr(self, d=2):
        r = self.r
        if d <= 0 or r.random() < 0.2:
            return r.choice(["True", "False", "(i > j)", "bool(s)"])
        choices = [
            lambda: f"({self.int_expr(d - 1)} < {self.int_expr(d - 1)})",
            lambda: f"({self.int_expr(d - 1)} == {self.float_expr(d - 1)})",
            lambda: f"({self.str_expr(d - 1)} in {self.str_expr(d - 1)})",
            lambda: f"({self.int_expr(d - 1)} in {self.set_expr(d - 1)})",
            lambda: f"({self.int_expr(d - 1)} not in {self.list_expr(d - 1)})",
            lambda: f"({self.set_expr(d - 1)} <= {self.set_expr(d - 1)})",
            lambda: f"({self.set_expr(d - 1)} < {self.set_expr(d - 1)})",
            lambda: f"({self.set_expr(d - 1)} == {self.set_expr(d - 1)})",
            lambda: f"{self.set_expr(d - 1)}.issubset({self.list_expr(d - 1)})",
            lambda: f"{self.set_expr(d - 1)}.issuperset({self.list_expr(d - 1)})",
            lambda: f"{self.set_expr(d - 1)}.isdisjoint({self.set_expr(d - 1)})",
            lambda: f"isinstance({self.any_expr(d - 1)}, {r.choice(['int', 'str', 'set', '(list, tuple)', 'float', 'dict'])})",
            lambda: f"any({self.list_expr(d - 1)})", lambda: f"all({self.list_expr(d - 1)})",
            lambda: f"{self.str_expr(d - 1)}.startswith({self.sep()})",
            lambda: f"{self.str_expr(d - 1)}.isdigit()", lambda: f"not {self.bool_expr(d - 1)}",
            lambda: f"({self.bool_expr(d - 1)} and {self.bool_expr(d - 1)})",
            lambda: f"({self.list_expr(d - 1)} < {self.list_expr(d - 1)})",
            lambda: f"({self.str_expr(d - 1)} >= {self.str_expr(d - 1)})",
            lambda: f"type({self.any_expr(d - 1)}) == {r.choice(['set', 'list', 'int', 'str'])}",
        ]
        return r.choice(choices)()

    def any_expr(self, d=2):
        kinds = [self.int_expr, self.float_expr, self.str_expr, self.list_expr, self.set_expr,
                 self.strset_expr, self.dict_expr, self.bool_expr, self.strlist_expr]
        return self.r.choice(kinds)(d)

    # -- statements

    def emit(self, text, indent=0):
        for line in text.split("\n"):
            self.lines.append("    " * indent + line)

    def guarded(self, statement):
        """`statement` inside try/except printing the exception's type (as models do)."""
        body = "\n".join("    " + line for line in statement.split("\n"))
        return f"try:\n{body}\nexcept Exception as e:\n    print('error', type(e).__name__)"

    def statement(self):
        r = self.r
        d = r.randint(1, 3)
        kind = r.random()
        if kind < 0.45:
            expr = self.any_expr(d)
            stmt = f"print({expr})"
            return self.guarded(stmt) if r.random() < 0.9 else stmt
        if kind < 0.55:
            target, expr = r.choice([("i", self.int_expr), ("j", self.int_expr), ("s", self.str_expr),
                                     ("L", self.list_expr), ("S", self.set_expr), ("T", self.strset_expr),
                                     ("x", self.float_expr)])
            return self.guarded(f"{target} = {expr(d)}")
        if kind < 0.7:
            return self.guarded(r.choice([
                f"S.add({self.int_expr(1)})", f"S.discard({self.int_expr(1)})",
                f"S.remove({self.int_expr(1)})", f"print(S.pop(), S)", f"S |= {self.set_expr(1)}",
                f"S &= {self.set_expr(1)}", f"S -= {self.set_expr(1)}", f"S ^= {self.set_expr(1)}",
                f"S.update({self.list_expr(1)}, {self.set_expr(1)})",
                f"S.intersection_update({self.list_expr(1)})", f"S.difference_update({self.set_expr(1)})",
                f"S.symmetric_difference_update({self.list_expr(1)})", f"T.add({self.str_expr(1)})",
                f"T.discard({self.str_expr(1)})", f"L.append({self.int_expr(1)})", f"print(L.pop({self.int_expr(0)}))",
                f"L.sort(key=lambda v: -v)", f"L.insert({self.int_expr(0)}, {self.int_expr(1)})",
                f"L[{self.slice()}] = {self.list_expr(1)}", f"del L[{self.int_expr(0)}]",
                f"W.sort(key=str.lower)", f"D[{self.str_expr(1)}] = {self.int_expr(1)}",
                f"print(D.pop({self.str_expr(1)}))", f"S.clear()",
            ]) + "\nprint(S, T, L, W, D)")
        if kind < 0.78:
            iterable = r.choice([self.list_expr, self.set_expr, self.str_expr, self.strset_expr,
                                 self.dict_expr, self.strlist_expr])(d)
            return (f"for v in {iterable}:\n"
                    f"    if {self.bool_expr(1)}:\n        continue\n"
                    f"    print(v, end={r.choice([repr(' '), repr(','), repr(chr(10))])})\n"
                    f"else:\n    print('done')")
        if kind < 0.85:
            exc = r.choice(["ValueError", "KeyError", "TypeError", "IndexError", "RuntimeError",
                            "ZeroDivisionError"])
            catch = r.choice([exc, "Exception", "LookupError", "ArithmeticError", "(KeyError, ValueError)"])
            return (f"try:\n    print({self.any_expr(1)})\n    raise {exc}({self.str_literal()})\n"
                    f"except {catch} as e:\n    print(type(e).__name__, repr(str(e)))\n"
                    f"finally:\n    print('finally')")
        if kind < 0.92:
            n = r.randint(0, 12)
            return self.guarded(r.choice([f"print(fact({n}), fib({n}), digits({self.int_expr(1)}))",
                                          f"print(hanoi({min(n, 8)}), power_set({self.list_expr(0)}[:4]))",
                                          f"print(flatten([1, [2, [3, [{self.int_expr(0)}]]], []]))"]))
        if kind < 0.96:
            return (f"n = 0\nwhile n < {r.randint(0, 6)}:\n    n += 1\n"
                    f"    if n == {r.randint(1, 5)}:\n        break\nprint('n', n)")
        # uncaught: the program ends here with an exception (or not)
        return f"print({self.any_expr(d)})"

    PRELUDE = '''import math

def f(v):
    return v * 2 + 1

def g(*args, **kwargs):
    return len(args), sorted(kwargs)

def fact(n):
    return 1 if n <= 1 else n * fact(n - 1)

def fib(n):
    return n if n < 2 else fib(n - 1) + fib(n - 2)

def digits(n):
    n = abs(n)
    return [n] if n < 10 else digits(n // 10) + [n % 10]

def hanoi(n, a='A', b='B', c='C'):
    return 0 if n == 0 else hanoi(n - 1, a, c, b) + 1 + hanoi(n - 1, c, b, a)

def power_set(xs):
    if not xs:
        return [[]]
    rest = power_set(xs[1:])
    return rest + [[xs[0]] + p for p in rest]

def flatten(xs):
    out = []
    for v in xs:
        if isinstance(v, list):
            out.extend(flatten(v))
        else:
            out.append(v)
    return out
'''

    def program(self):
        r = self.r
        self.emit(self.PRELUDE)
        self.emit(f"i, j, k = {self.int_literal()}, {self.int_literal()}, {self.int_literal()}")
        self.emit(f"x, y = {self.float_literal()}, {self.float_literal()}")
        self.emit(f"s, t = {self.str_literal()}, {self.str_literal()}")
        self.emit(f"L = {[r.randint(-5, 40) for _ in range(r.randint(0, 6))]}")
        self.emit(f"M = {[r.randint(-3, 9) for _ in range(r.randint(1, 5))]}")
        self.emit(f"W = {r.sample(WORDS, r.randint(0, 5))}")
        self.emit(f"S = {{{', '.join(str(r.randint(-4, 70)) for _ in range(r.randint(1, 9)))}}}")
        self.emit(f"U = set({[r.randint(0, 40) for _ in range(r.randint(0, 12))]})")
        self.emit(f"T = {set(r.sample(WORDS, r.randint(1, 6)))!r}")
        self.emit(f"D = {{{', '.join(f'{w!r}: {n}' for n, w in enumerate(r.sample(WORDS, 3)))}}}")
        for _ in range(r.randint(4, 12)):
            self.emit(self.statement())
        return "\n".join(self.lines) + "\n"


# ---------------------------------------------------------------- running in CPython


class Timeout(BaseException):
    pass


def on_alarm(signum, frame):
    raise Timeout()


def run(source, builtins, seconds):
    """(output, name of the exception that ended it or None) of `source` run as a program."""
    out = io.StringIO()
    saved = sys.stdout
    error = None
    sys.stdout = out
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        exec(compile(source, "<program>", "exec"), {"__name__": "__main__", "__builtins__": builtins})
    except Timeout:
        error = "Timeout"
    except BaseException as e:  # noqa: B902 - what ended the program, whatever it was
        error = type(e).__name__
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        sys.stdout = saved
    return out.getvalue(), error


def write_record(record):
    try:
        sys.stdout.write(json.dumps(record, ensure_ascii=False) + "\n")
    except UnicodeEncodeError:  # lone surrogates cannot cross as UTF-8: not comparable
        pass


# ---------------------------------------------------------------- replaying program files

# what the interpreter's programs see, and nothing that reaches out of CPython's sandbox-less
# exec: no open, eval, getattr, vars, __import__ of anything but math
SAFE_NAMES = """print len range enumerate zip min max abs round sum sorted reversed map filter any all int
float str bool list tuple dict set repr isinstance type divmod pow chr ord format hash hex bin oct
BaseException Exception ArithmeticError OverflowError ZeroDivisionError AssertionError
AttributeError ImportError ModuleNotFoundError LookupError IndexError KeyError NameError
UnboundLocalError RuntimeError NotImplementedError RecursionError StopIteration TypeError
ValueError True False None""".split()


def safe_import(name, globals=None, locals=None, fromlist=(), level=0):
    if name in ("math", "typing", "__future__") and level == 0:
        return __import__(name, globals, locals, fromlist, level)
    raise ModuleNotFoundError(f"No module named {name!r}")


def safe_builtins():
    import builtins
    table = {name: getattr(builtins, name) for name in SAFE_NAMES}
    table["__import__"] = safe_import
    return table


def safe_to_run(tree):
    """No name or attribute starting with '_' (but __name__), no '__' in any string (format
    fields reach attributes), imports of math only: what cannot reach out of exec."""
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and node.attr.startswith("_") and node.attr != "__name__":
            return False
        if isinstance(node, ast.Name) and node.id.startswith("_") and node.id != "__name__":
            return False
        if isinstance(node, ast.Constant) and isinstance(node.value, (str, bytes)):
            if (b"__" if isinstance(node.value, bytes) else "__") in node.value:
                return False
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            names = [node.module] if isinstance(node, ast.ImportFrom) else [a.name for a in node.names]
            if any(n not in ("math", "typing", "__future__") for n in names):
                return False
        if isinstance(node, (ast.ClassDef, ast.With, ast.Yield, ast.YieldFrom, ast.Await,
                             ast.AsyncFunctionDef)):
            return False
    return True


def replay(paths, limit):
    files = []
    for path in paths:
        if os.path.isdir(path):
            files += sorted(os.path.join(path, name) for name in os.listdir(path))
        elif os.path.isfile(path):
            files.append(path)
    if limit >= 0:
        files = files[:limit]
    builtins = safe_builtins()
    for path in files:
        try:
            with open(path, "rb") as f:
                source = f.read().decode("utf-8")
            tree = ast.parse(source)
        except (UnicodeDecodeError, SyntaxError, ValueError, RecursionError, MemoryError):
            continue  # CPython does not parse it: nothing to compare
        if not safe_to_run(tree):
            continue
        output, error = run(source, builtins, 0.5)
        if error in ("Timeout", "MemoryError") or len(output) > 100000:
            continue
        write_record({"id": path, "source": source, "output": output, "error": error})


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    gen = sub.add_parser("generate")
    gen.add_argument("--seed", type=int, default=1)
    gen.add_argument("--start", type=int, default=0, help="the first program's number")
    gen.add_argument("--count", type=int, default=1000)
    gen.add_argument("--only", type=int, default=None, help="just program SEED-ONLY")
    gen.add_argument("--show", action="store_true", help="print the program text only")
    rep = sub.add_parser("replay")
    rep.add_argument("paths", nargs="+")
    rep.add_argument("--limit", type=int, default=-1, help="at most this many files")
    args = parser.parse_args()

    resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))
    signal.signal(signal.SIGALRM, on_alarm)
    sys.setrecursionlimit(1000)
    if args.command == "replay":
        replay(args.paths, args.limit)
        return
    numbers = [args.only] if args.only is not None else range(args.start, args.start + args.count)
    import builtins
    for n in numbers:
        source = Generator(f"{args.seed}-{n}").program()
        if args.show:
            sys.stdout.write(source)
            continue
        output, error = run(source, builtins, 5)
        write_record({"id": f"{args.seed}-{n}", "source": source, "output": output, "error": error})


if __name__ == "__main__":
    main()
