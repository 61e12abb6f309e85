print([x * x for x in range(10) if x % 2 if x > 2])
print([(i, j) for i in range(3) for j in range(i)])
print({k: len(k) for k in ['a', 'bb']}, sum(x for x in range(5)), any(x > 3 for x in [1, 5]))
first, *rest = range(4)
(a, b), c = [1, 2], 3
print(first, rest, a, b, c)
