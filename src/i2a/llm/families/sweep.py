# the scene now: the zone, the line (None when it is one mask with the zone: a line is at least
# 10 cm long), the other objects, and those that look like the swept object: of its mean colour
# (its texture blurs in the top view; its colour stays), plain or textured as it is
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
    # of those, the plain ones when the swept object is textured at the size they are seen, or
    # the other way round, are not it (a fine texture evens out at that size: then it is plain)
    varied = [sum(MaskTexture(mask=masks[i])) for i in swept]
    like = sum(MaskTexture(mask=shown, seen_as=masks[swept[0]]))
    if min(varied) < 5 and max(varied) > 15 and not 5 <= like <= 15:
        swept = [swept[k] for k in range(len(swept)) if (varied[k] > 10) == (like > 10)]
    # the likest first, in colour and in texture at their size: when fewer than all are asked
    # for, those are swept
    def unlike(i):
        texture = MaskTexture(mask=shown, seen_as=masks[i])
        return apart[others.index(i)] + sum(
            [(a - b) ** 2 for a, b in zip(MaskTexture(mask=masks[i]), texture)])
    swept = sorted(swept, key=unlike)
    return masks, zone, line, others, swept


# the zone's extent, the axis its open side faces along and which way (1: towards larger
# coordinates), and where that side lies: it faces from the mask's centroid towards its box's
# centre
def opening(masks, zone):
    box = MaskExtent(obj=zone, masks=masks)
    mid = Pixel2Loc(obj=zone, masks=masks)
    centre = [(box[0][0] + box[0][1]) / 2, (box[1][0] + box[1][1]) / 2]
    axis = 0 if abs(centre[0] - mid.x) > abs(centre[1] - mid.y) else 1
    sign = 1 if centre[axis] > [mid.x, mid.y][axis] else -1
    return box, axis, sign, box[axis][1 if sign > 0 else 0]


# rows of places 6 cm apart across the zone; past a line across it (or one mask with it) one row
# 4 cm inside the open side, else one in its middle and, for when the objects already swept stand
# in the way, one 4.5 cm behind it and one 4.5 cm before it
def places_in(masks, zone, line):
    box, axis, sign, mouth = opening(masks, zone)
    centre = [(box[0][0] + box[0][1]) / 2, (box[1][0] + box[1][1]) / 2]
    depths = [mouth - sign * 0.04]
    if line is not None:
        ends = MaskExtent(obj=line, masks=masks)[axis]
        if not box[axis][0] < (ends[0] + ends[1]) / 2 < box[axis][1]:
            depths = [centre[axis], centre[axis] - sign * 0.045, centre[axis] + sign * 0.045]
    rows = []
    for depth in depths:
        row = []
        for offset in [0, -0.06, 0.06]:
            p = [depth, depth]
            p[1 - axis] = centre[1 - axis] + offset
            row.append(p)
        rows.append(row)
    return rows


# the objects not to sweep that reach across the zone's open side or lie less than 1.5 cm past it,
# where a corner of theirs may count as in the zone (what lies wholly inside is swept already or
# a piece of the zone and the line), and for each the places 5, 8 or 12 cm past that side (the
# shortest push first), level with it or 6 cm either way across, it may be pushed to
def strays(masks, zone, others, swept):
    box, axis, sign, mouth = opening(masks, zone)
    out = []
    for j in others:
        if j in swept:
            continue
        extent = MaskExtent(obj=j, masks=masks)
        across = extent[1 - axis][1] > box[1 - axis][0] and extent[1 - axis][0] < box[1 - axis][1]
        near, far = extent[axis][0 if sign > 0 else 1], extent[axis][1 if sign > 0 else 0]
        if across and sign * (near - mouth) < 0.015 and sign * (far - mouth) > 0:
            at = Pixel2Loc(obj=j, masks=masks)
            places = []
            for beyond in [0.05, 0.08, 0.12]:
                for across in [0, -0.06, 0.06]:
                    place = [at.x, at.y]
                    place[axis] = mouth + sign * beyond
                    place[1 - axis] += across
                    places.append(place)
            out.append((j, places))
    return out


def <<function>>() -> dict:
    """<<instruction>>"""
    info = {'success': True}
    count = <<count>>
    for look_again in range(8):
        masks, zone, line, others, swept = look()
        rows = places_in(masks, zone, line)
        places = [p for row in rows for p in row]
        at = [Pixel2Loc(obj=j, masks=masks) for j in range(len(masks))]
        def near(j, p, d):
            return abs(at[j].x - p[0]) + abs(at[j].y - p[1]) < d
        todo = [i for i in swept if not any([near(i, p, 0.03) for p in places])]
        # an object not to sweep that may count as in the zone goes out first, where a way out
        # is free
        pushes = None
        for j, candidates in strays(masks, zone, others, swept):
            for p in candidates:
                try:
                    if pushes is None:
                        pushes = PlanPush(pick=at[j], place=p, bounds=BOUNDS, line=None if line is None else masks[line], avoid=[masks[k] for k in others if k != j])
                except (ValueError, RuntimeError):
                    pass
        if pushes is not None:
            info = RobotExecution(action=pushes)
            continue
        if len(swept) - len(todo) >= (count if 0 < count <= len(swept) else len(swept)):
            return info
        # the way of an object still to sweep to a free place past every other object, else
        # past those of another look only (one of its own may be swept along); a place of the
        # first row first
        pushes, why = None, 'no free place in the zone'
        for avoid in [others, [j for j in others if j not in swept]]:
            for row in rows:
                free = [p for p in row if not any([near(j, p, 0.05) for j in others])]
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
