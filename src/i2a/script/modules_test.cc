// The host modules programs import: math, numpy (the part programs use), time and typing.

#include <gtest/gtest.h>

#include "i2a/script/test_helpers.h"

namespace i2a::script {
namespace {

using testing::Error;
using testing::Eval;
using testing::Output;

std::string NumpyEval(const std::string& expression) {
  std::string out = Output("import numpy as np\nprint(repr((" + expression + ")))\n");
  if (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

TEST(MathModule, FunctionsAndConstants) {
  EXPECT_EQ(Output("import math\nprint(math.pi, math.e, math.tau)\n"),
            "3.141592653589793 2.718281828459045 6.283185307179586\n");
  EXPECT_EQ(Output("import math\nprint(math.sqrt(2), math.sin(0), math.cos(0), math.atan2(1, 1), "
                   "math.hypot(3, 4), math.log(8, 2), math.log10(1000), math.exp(0))\n"),
            "1.4142135623730951 0.0 1.0 0.7853981633974483 5.0 3.0 3.0 1.0\n");
  EXPECT_EQ(Output("import math\nprint(math.floor(-2.5), math.ceil(-2.5), math.trunc(2.7), "
                   "math.floor(3), math.fabs(-2), math.radians(180), math.degrees(math.pi))\n"),
            "-3 -2 2 3 2.0 3.141592653589793 180.0\n");
  EXPECT_EQ(
      Output("import math\nprint(math.isclose(0.1 + 0.2, 0.3), math.isclose(1, 1.1), "
             "math.isclose(1, 1.05, rel_tol=0.1), math.isnan(math.nan), math.isinf(math.inf))\n"),
      "True False True True True\n");
  EXPECT_EQ(Error("import math\nmath.sqrt(-1)\n"), "line 2: ValueError: math domain error");
  EXPECT_EQ(Error("import math\nmath.log(0)\n"), "line 2: ValueError: math domain error");
  EXPECT_EQ(Error("import math\nmath.exp(1000)\n"), "line 2: OverflowError: math range error");
  EXPECT_EQ(Error("import math\nmath.sqrt('4')\n"),
            "line 2: TypeError: must be real number, not str");
  EXPECT_EQ(Error("import math\nmath.floor(float('inf'))\n"),
            "line 2: OverflowError: cannot convert float infinity to integer");
}

TEST(NumpyModule, AnglesAndScalars) {
  EXPECT_EQ(
      NumpyEval("np.pi, np.deg2rad(180), np.radians(90), np.rad2deg(np.pi / 2), np.degrees(np.pi)"),
      "(3.141592653589793, 3.141592653589793, 1.5707963267948966, 90.0, 180.0)");
  EXPECT_EQ(
      NumpyEval("np.abs(-3), np.abs(-2.5), np.sqrt(16), np.mean([1, 2, 3, 4]), np.sum([1, 2])"),
      "(3, 2.5, 4.0, 2.5, 3)");
  EXPECT_EQ(NumpyEval("np.arctan2(1, 1), np.cos(0), np.clip(5, 0, 3), np.clip(-1.5, 0, 3)"),
            "(0.7853981633974483, 1.0, 3, 0.0)");
  // what model programs do with angles
  EXPECT_EQ(
      Output("import numpy as np\nrad = 0.5\nyaw = rad * 180 / np.pi\nprint(round(yaw, 2))\n"),
      "28.65\n");
}

TEST(NumpyModule, SmallArrays) {
  EXPECT_EQ(NumpyEval("np.array([1, 2, 3])"), "array([1, 2, 3])");
  EXPECT_EQ(NumpyEval("np.array([1.5, 2])"), "array([1.5, 2.])");
  EXPECT_EQ(NumpyEval("np.array([[1, 2], [3, 4]])"), "array([[1, 2],\n       [3, 4]])");
  EXPECT_EQ(
      NumpyEval(
          "np.array([1, 2]) * 2, np.array([1, 2]) / 2, 1 - np.array([1, 2]), -np.array([1.5])"),
      "(array([2, 4]), array([0.5, 1.]), array([0, -1]), array([-1.5]))");
  EXPECT_EQ(NumpyEval("np.array([1, 2]) + np.array([0.5, 0.5]), np.array([3, 4]) ** 2"),
            "(array([1.5, 2.5]), array([9, 16]))");
  EXPECT_EQ(
      NumpyEval("np.array([[1, 2], [3, 4]]).T, np.array([[1, 2], [3, 4]]).shape, np.zeros(2), "
                "np.ones((2, 1))"),
      "(array([[1, 3],\n       [2, 4]]), (2, 2), array([0., 0.]), array([[1.],\n       [1.]]))");
  EXPECT_EQ(
      NumpyEval(
          "np.array([1, 2])[1], np.array([[1, 2], [3, 4]])[1], np.array([[1, 2], [3, 4]])[1, 0], "
          "len(np.array([4, 5, 6])), list(np.array([1, 2])), np.array([1.5, 2]).tolist()"),
      "(2, array([3, 4]), 3, 3, [1, 2], [1.5, 2.0])");
  EXPECT_EQ(
      NumpyEval(
          "np.mean(np.array([[1, 2], [3, 4]])), np.array([1, 5]).max(), np.linalg.norm([3, 4]), "
          "np.array([1, 2], dtype=float), np.deg2rad(np.array([0, 180]))"),
      "(2.5, 5, 5.0, array([1., 2.]), array([0., 3.141592653589793]))");
  EXPECT_EQ(NumpyEval("isinstance(np.array([1]), np.ndarray), isinstance([1], np.ndarray)"),
            "(True, False)");
  EXPECT_EQ(Output("import numpy as np\nprint(np.array([1, 2]), np.array([0.5, 1.0]))\n"),
            "[1 2] [0.5 1.]\n");
  EXPECT_EQ(Error("import numpy as np\nnp.array([1, 2]) + np.array([1, 2, 3])\n"),
            "line 2: ValueError: operands could not be broadcast together with shapes (2,) (3,)");
  EXPECT_EQ(
      Error("import numpy as np\nnp.array([[1, 2], [3]])\n"),
      "line 2: ValueError: setting an array element with a sequence. The requested array has an "
      "inhomogeneous shape after 1 dimensions.");
  EXPECT_EQ(
      Error("import numpy as np\nif np.array([1, 2]):\n    pass\n"),
      "line 2: ValueError: The truth value of an array with more than one element is ambiguous. "
      "Use a.any() or a.all()");
  EXPECT_EQ(Error("import numpy as np\nnp.array([1, 2])[5]\n"),
            "line 2: IndexError: index 5 is out of bounds for axis 0 with size 2");
  EXPECT_EQ(Error("import numpy as np\nnp.fft\n"),
            "line 2: AttributeError: module 'numpy' has no attribute 'fft'");
}

TEST(NumpyModule, SubmoduleImports) {
  EXPECT_EQ(Output("import numpy.linalg\nprint(numpy.linalg.norm([6, 8]))\n"), "10.0\n");
  EXPECT_EQ(Output("import numpy.linalg as la\nfrom numpy import linalg\nprint(la.norm([1]), "
                   "linalg is la)\n"),
            "1.0 True\n");
}

TEST(TimeModule, SleepReturnsAtOnce) {
  Interpreter interp;
  RunResult r = interp.Run("import time\ntime.sleep(100)\nprint('awake')\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.output, "awake\n");
  EXPECT_LT(r.elapsed_ms, 1000);
  EXPECT_EQ(Error("import time\ntime.sleep(-1)\n"),
            "line 2: ValueError: sleep length must be non-negative");
}

TEST(TypingModule, NamesForAnnotations) {
  EXPECT_EQ(Output("from typing import List, Dict, Tuple, Any, Optional, Union\n"
                   "def f(x: List[int], y: Optional[Dict[str, Any]] = None) -> Tuple[int, ...]:\n"
                   "    return (len(x),)\nv: Union[int, str] = 3\nprint(f([1, 2]), v, List)\n"),
            "(2,) 3 typing.List\n");
  EXPECT_EQ(Error("from typing import Nope"),
            "line 1: ImportError: cannot import name 'Nope' from 'typing'");
}

}  // namespace
}  // namespace i2a::script
