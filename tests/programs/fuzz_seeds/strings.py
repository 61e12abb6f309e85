s = "  Hello, World  "
print(s.strip().lower().split(', '), s.replace('l', 'L', 2), '-'.join(['a', 'b']))
print(f"{3.14159:.2f} {s!r:>20} {{x}} {len(s)=}", "{} {name}".format(1, name='n'), '%5.1f%%' % 12.34)
print('héllo'[1], 'abc'[::-1], 'a' * 3, 'x'.zfill(4), 'ab'.center(6, '*'), 'A1'.isalnum())
print(r'\d', '\x41\u00e9\101', '''tri
ple''', "it's", 'say "hi"')
