def f(a, b=2, *args, c, d=4, **kw):
    return (a, b, args, c, d, kw)

def g(x, /, y=1):
    return x + y

print(f(1, c=3), f(1, 5, 6, c=3, e=9), g(1), g(1, y=2))
h = lambda v, w=3: v * w
print(h(2), Apply(h, 5), Only(1, b=2))
def fact(n):
    return 1 if n <= 1 else n * fact(n - 1)
print(fact(10))
