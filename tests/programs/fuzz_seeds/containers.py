a = [3, 1, 2]
b = a
b.append(4)
a.sort()
d = {'k': [1], 'z': (1,), 1: None}
d['k'][0] += 5
d.update(x=1)
print(a, b[::-1], a[1:3], d, d.get('q', 0), list(d.items()), d.pop('x'))
del a[0]
a[0:1] = [9, 9]
print(a, sorted(d.keys(), key=str), len(d), 'k' in d, {**d})
x = [1]
x.append(x)
print(x, x == x)
