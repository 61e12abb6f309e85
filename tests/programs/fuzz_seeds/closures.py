count = 0
def inc():
    global count
    count += 1
def outer():
    n = 0
    def inner():
        nonlocal n
        n += 1
        return n
    inner()
    return inner()
inc()
print(count, outer(), [lambda: i for i in range(3)][0]())
