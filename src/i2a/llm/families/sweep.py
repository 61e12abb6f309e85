# the scene now: the zone, the line (None when it is one mask with the zone: a line is at least
# 10 cm long), the other objects, and those of the swept object's mean colour (its texture
# blurs in the top view; its colour stays)
def look():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image=image, masks=SAM(image=image))
    zone = CLIPRetrieval(objs=objs, query=<<bounds>>)
    line, scrap = None, None
    try:
        line = CLIPRetrieval(objs=objs, query=<<constraint>>, pre_obj1=zone)
        (x0, x1), (y0, y1) = MaskExtent(obj=line, masks=masks)
        if max(x1 - x0, y1 - y0) < 0.1:
            line, scrap = None, line
    except ValueError:
        pass
    others = [i for i in range(len(masks)) if i not in [zone, line, scrap]]
    shown = <<swept_obj>>
    if isinstance(shown, str):
        shown = masks[CLIPRetrieval(objs=objs, query=shown, pre_obj1=zone, pre_obj2=line)]
    else:
        shown = SAM(image=shown)[0]
    colour = MaskColor(mask=shown)
    apart = [sum([(a - b) ** 2 for a, b in zip(MaskColor(mask=masks[i]), colour)]) for i in others]
    swept = [others[k] for k in range(len(others)) if apart[k] <= 4 * min(apart) + 300]
    return masks, zone, line, others, swept


# places 6 cm apart across the zone: its open side faces from the mask's centroid towards its
# box's centre; past a line across it (or one mask with it) they are 4 cm inside the open side,
# else in its middle
def places_in(masks, zone, line):
    box = MaskExtent(obj=zone, masks=masks)
    mid = Pixel2Loc(obj=zone, masks=masks)
    centre = [(box[0][0] + box[0][1]) / 2, (box[1][0] + box[1][1]) / 2]
    axis = 0 if abs(centre[0] - mid.x) > abs(centre[1] - mid.y) else 1
    sign = 1 if centre[axis] > [mid.x, mid.y][axis] else -1
    depth = box[axis][1 if sign > 0 else 0] - sign * 0.04
    if line is not None:
        ends = MaskExtent(obj=line, masks=masks)[axis]
        if not box[axis][0] < (ends[0] + ends[1]) / 2 < box[axis][1]:
            depth = centre[axis]
    places = []
    for offset in [0, -0.06, 0.06]:
        p = [depth, depth]
        p[1 - axis] = centre[1 - axis] + offset
        places.append(p)
    return places


def <<function>>() -> dict:
    """<<instruction>>"""
    info = {'success': True}
    count = <<count>>
    for look_again in range(8):
        masks, zone, line, others, swept = look()
        places = places_in(masks, zone, line)
        at = [Pixel2Loc(obj=j, masks=masks) for j in range(len(masks))]
        def near(j, p, d):
            return abs(at[j].x - p[0]) + abs(at[j].y - p[1]) < d
        todo = [i for i in swept if not any([near(i, p, 0.03) for p in places])]
        if len(swept) - len(todo) >= (count if 0 < count <= len(swept) else len(swept)):
            return info
        # the way of an object still to sweep to a free place past every other object, else
        # past those of another look only (one of its own may be swept along)
        free = [p for p in places if not any([near(j, p, 0.05) for j in others])]
        pushes, why = None, 'no free place in the zone'
        for avoid in [others, [j for j in others if j not in swept]]:
            for i in todo:
                for p in sorted(free, key=lambda p: abs(p[0] - at[i].x) + abs(p[1] - at[i].y)):
                    try:
                        if pushes is None:
                            pushes = PlanPush(pick=at[i], place=p, bounds=BOUNDS, line=None if line is None else masks[line], avoid=[masks[j] for j in avoid if j != i])
                    except (ValueError, RuntimeError) as e:
                        why = str(e)
        if pushes is None:
            raise RuntimeError(why)
        info = RobotExecution(action=pushes)
    return info
