a, b = 1, 2
a, b = b, a
x = y = [1, 2, 3]
del x[1], y[0]
d = {'a': 1}
del d['a']
for i, *r in [(1, 2, 3)]:
    print(i, r)
print(a, b, x, d)
del a
