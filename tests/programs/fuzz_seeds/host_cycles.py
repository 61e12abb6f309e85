a = [1]
a.append(a)
d = {'self': None}
d['self'] = d
PickPlace(a, d, tool='suction')
Apply(lambda v: v, a)
Make(1, a, d, tag=a)
