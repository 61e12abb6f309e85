#!/usr/bin/python3
"""Every `#include "i2a/MODULE/..."` against the module dependencies the CMakeLists declare.

A module (a folder under src/i2a/ with an i2a_module() call) may include its own headers and
those of the modules it depends on, directly or through them; its tests, benchmarks and fuzz
targets count as the module's. The dependencies themselves must follow the module order of the
top-level CMakeLists.txt (each module depends only on those before it). tests/*.cc and apps/
may include what the libraries their targets link reach.

A header-only include in the wrong direction compiles and links, so only this check finds it.
It first checks itself on a tree it makes (a wrong-way include must be reported), then checks
the source tree given (default: this file's repository).

    /usr/bin/python3 tests/module_includes_test.py [SOURCE_DIR]
"""

import os
import re
import sys
import tempfile

INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]+"i2a/([^"]+)"', re.M)
MODULE_CALL = re.compile(r"i2a_module\(\s*(\w+)(.*?)\)", re.S)
ADD_LIBRARY = re.compile(r"add_library\(\s*(\w+)\s+STATIC", re.S)
ADD_EXECUTABLE = re.compile(r"add_executable\(\s*(\w+)\s+([^)]*)\)", re.S)
LINK = re.compile(r"target_link_libraries\(\s*([\w$]+)\s+([^)]*)\)", re.S)
COMMENT = re.compile(r"#.*$", re.M)
ORDER = re.compile(r"foreach\(m ([a-z_ ]+)\)")
SOURCE_SUFFIXES = (".cc", ".h")


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def targets_named(text):
    """the i2a_* names in a list of link items"""
    return [t for t in re.split(r"\s+", text) if t.startswith("i2a_")]


class Tree:
    """the modules of a source tree, their declared dependencies and their files"""

    def __init__(self, root):
        self.root = root
        top = COMMENT.sub("", read(os.path.join(root, "CMakeLists.txt")))
        self.order = ORDER.search(top).group(1).split()
        self.deps = {}  # target -> the i2a_* targets it links
        self.folder = {}  # target -> the folder its sources are in, relative to src/i2a
        self.executables = {}  # target -> (folder relative to root, its source files)
        folders = [root, os.path.join(root, "tests")]
        folders += [d for d, _, _ in os.walk(os.path.join(root, "src"))]
        for dirpath in folders:
            cmake = os.path.join(dirpath, "CMakeLists.txt")
            if os.path.isfile(cmake):
                self.read_cmake(dirpath, COMMENT.sub("", read(cmake)))
        # i2a_all bundles every module
        self.deps["i2a_all"] = ["i2a_" + m for m in self.order if "i2a_" + m in self.deps]

    def read_cmake(self, dirpath, text):
        rel = os.path.relpath(dirpath, os.path.join(self.root, "src", "i2a"))
        for name, rest in MODULE_CALL.findall(text):
            if name == "name":  # the function's own definition
                continue
            deps = re.search(r"DEPS(.*)", rest, re.S)
            self.deps["i2a_" + name] = targets_named(deps.group(1)) if deps else []
            self.folder["i2a_" + name] = rel
        for name in ADD_LIBRARY.findall(text):
            self.deps.setdefault(name, [])
            self.folder[name] = rel
        for name, sources in ADD_EXECUTABLE.findall(text):
            self.executables[name] = (os.path.relpath(dirpath, self.root), sources.split())
        for target, items in LINK.findall(text):
            self.deps.setdefault(target, []).extend(targets_named(items))

    def reach(self, target):
        """the targets `target` may use: itself and what it links, transitively"""
        seen, todo = set(), [target]
        while todo:
            t = todo.pop()
            if t not in seen:
                seen.add(t)
                todo.extend(self.deps.get(t, []))
        return seen

    def target_of_include(self, path):
        """the library that holds an included header, by the longest folder that matches"""
        best = None
        for target, folder in self.folder.items():
            if path.startswith(folder + "/") and (best is None or len(folder) > len(self.folder[best])):
                best = target
        return best


def order_problems(tree):
    """a module that depends on one at or after itself in the module order"""
    position = {"i2a_" + m: i for i, m in enumerate(tree.order)}
    out = []
    for target in sorted(position):
        for dep in tree.deps.get(target, []):
            if dep in position and position[dep] >= position[target]:
                out.append(f"src/i2a/{tree.folder[target]}/CMakeLists.txt: {target} depends on "
                           f"{dep}, which comes at or after it in the module order "
                           f"({' '.join(tree.order)})")
    return out


def include_problems(tree, path, allowed, owner):
    """each include of `path` that `owner` (whose reach is `allowed`) may not use"""
    out = []
    text = read(os.path.join(tree.root, path))
    for match in INCLUDE.finditer(text):
        included = match.group(1)
        target = tree.target_of_include(included)
        if target is None or target in allowed:
            continue
        line = text.count("\n", 0, match.start()) + 1
        direct = ", ".join(sorted(tree.deps.get(owner, []))) or "nothing"
        out.append(f'{path}:{line}: #include "i2a/{included}" is in {target}, which {owner} '
                   f"does not depend on (it declares: {direct})")
    return out


def module_sources(tree, target):
    """the files in a module's folder (not its sub-modules' folders)"""
    folder = os.path.join(tree.root, "src", "i2a", tree.folder[target])
    own = {os.path.join(tree.root, "src", "i2a", f) for t, f in tree.folder.items() if t != target}
    for dirpath, dirs, files in os.walk(folder):
        dirs[:] = [d for d in dirs if os.path.join(dirpath, d) not in own]
        for f in sorted(files):
            if f.endswith(SOURCE_SUFFIXES):
                yield os.path.relpath(os.path.join(dirpath, f), tree.root)


def problems(tree):
    out = order_problems(tree)
    for target in sorted(tree.folder):
        allowed = tree.reach(target)
        # a module's test binary may link more than the module (target_link_libraries of it)
        allowed |= tree.reach(target + "_tests")
        for path in module_sources(tree, target):
            out += include_problems(tree, path, allowed, target)
    for exe, (folder, sources) in sorted(tree.executables.items()):
        if exe.endswith("_tests") and exe[: -len("_tests")] in tree.folder:
            continue  # a module's tests: checked with the module
        allowed = tree.reach(exe)
        for source in sources:
            path = os.path.normpath(os.path.join(folder, source))
            # a module's own file (a fuzz target built from its sources) is checked as the module's
            in_module = path.startswith(os.path.join("src", "i2a") + os.sep)
            if in_module or not os.path.isfile(os.path.join(tree.root, path)):
                continue
            out += include_problems(tree, path, allowed, exe)
    return out


def make_tree(root, files):
    for path, text in files.items():
        full = os.path.join(root, path)
        os.makedirs(os.path.dirname(full), exist_ok=True)
        with open(full, "w", encoding="utf-8") as f:
            f.write(text)


def check_self():
    """a tree with one include each way round, and a dependency out of order"""
    with tempfile.TemporaryDirectory() as root:
        make_tree(root, {
            "CMakeLists.txt": "foreach(m low high late)\n",
            "src/i2a/low/CMakeLists.txt": "i2a_module(low DEPS i2a_late)\n",
            "src/i2a/low/a.h": "#pragma once\n",
            "src/i2a/low/a_test.cc": '#include "i2a/low/a.h"\n\n#include "i2a/high/b.h"\n',
            "src/i2a/high/CMakeLists.txt": "i2a_module(high DEPS i2a_low)\n",
            "src/i2a/high/b.h": '#include "i2a/low/a.h"\n',
            "src/i2a/late/CMakeLists.txt": "i2a_module(late DEPS)\n",
            "tests/CMakeLists.txt": "add_executable(t t.cc)\ntarget_link_libraries(t PRIVATE i2a_low)\n",
            "tests/t.cc": '#include "i2a/high/b.h"\n',
        })
        found = problems(Tree(root))
        expected = [
            "src/i2a/low/CMakeLists.txt: i2a_low depends on i2a_late",
            'src/i2a/low/a_test.cc:3: #include "i2a/high/b.h" is in i2a_high',
            'tests/t.cc:1: #include "i2a/high/b.h" is in i2a_high',
        ]
        missed = [e for e in expected if not any(f.startswith(e) for f in found)]
        if missed or len(found) != len(expected):
            print("the check itself is wrong: expected", expected, "found", found)
            return False
    return True


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    if not check_self():
        return 1
    found = problems(Tree(root))
    for p in found:
        print(p)
    if found:
        print(f"{len(found)} include(s) against the declared module dependencies")
        return 1
    print("every #include \"i2a/...\" is within its module's declared dependencies")
    return 0


if __name__ == "__main__":
    sys.exit(main())
