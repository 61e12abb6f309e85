for i, (a, b) in enumerate(zip('xy', [1, 2])):
    if i == 0:
        continue
    print(i, a, b)
else:
    print('done')
n = 0
while True:
    n += 1
    if n > 5:
        break
try:
    1 / 0
except ZeroDivisionError as e:
    print('caught', e)
except (ValueError, KeyError):
    pass
else:
    print('no')
finally:
    print('finally')
assert n == 6, 'n'
x = 5 if n else 6
