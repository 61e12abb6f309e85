def outer():
    def helper(n):
        return 0 if n == 0 else helper(n - 1) + 1
    return helper(5)
d = {}
d['self'] = d
t = ([],)
t[0].append(t)
print(outer(), d, t)
