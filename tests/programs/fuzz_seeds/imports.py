import numpy as np
import math
import time
from math import pi, sqrt as root
from typing import List, Dict, Tuple, Any, Optional
from __future__ import annotations
import robot
from robot import go
time.sleep(1)
print(np.pi == pi, root(16), robot.LIMIT, go(3), robot.go(where=1).id)
import os
