t = Make(5, 6, 7, tag=1, extra=2)
print(t, t.id, len(t), t[0], list(t), 5 in t, t == t)
for v in t:
    print(v)
print(templates, templates['dragged_obj'].id, PickPlace(t, t, tool='suction'))
try:
    PickPlace(t, t, tool='gripper')
except ValueError as e:
    print(e)
PickPlace(t)
