import numpy as np
a = np.array([1, 2, 3])
b = np.array([[1.5, 2.0], [3.0, 4.0]])
print(a * 2, a + 1.5, -a, b.T, b.shape, a.tolist(), np.mean(a), np.abs(-a), np.sqrt(4.0))
print(np.deg2rad(180), np.rad2deg(np.pi), np.clip(a, 1, 2), np.linalg.norm([3, 4]), repr(b), a[0], b[1, 0])
