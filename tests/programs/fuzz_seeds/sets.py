s = {3, 1, 2, 1.0, (1, 2)}
t = set([5, 1, 9]) | {x * 8 for x in range(4)}
s |= t
s &= {1, 2, 3, 8, 16}
s ^= {100, 36, 4}
s -= {4}
print(s, t, s <= t, s.isdisjoint(t), sorted(s.union([7]).difference({1})), s.pop(), len(s))
for v in {9, 17, 1, 33, 8}.intersection(range(20)):
    s.discard(v)
print(sorted(['b', 'A'], key=str.lower), list(map(str.upper, 'ab')), str.join('-', 'xy'))
print(hex(-255), bin(5), oct(8), type(s).__name__, len.__name__, (lambda: 0).__name__)
try:
    {[1]}
except TypeError as e:
    print(type(e).__name__, e)
