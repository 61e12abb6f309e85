import math
print(7 / 2, -7 // 2, -7 % 3, 2 ** -1, 0.1 + 0.2, 1e16, round(2.5), round(2.675, 2), abs(-3))
print(int('42'), float('1.5'), int(3.9), 1 < 2 < 3, 1 == 1.0, True + 1, divmod(-7, 2), pow(2, 10, 7))
print(math.sqrt(2), math.floor(-2.5), math.atan2(1, 1), math.isclose(0.1 + 0.2, 0.3), 5 & 3, 1 << 4, ~5)
print(9223372036854775807, 0x1F, 0o17, 0b11, 1_000, 1.5e-7, float('inf'), -0.0)
