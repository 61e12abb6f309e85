# whether the way from a to b, widened by `margin`, meets the box [[x0, x1], [y0, y1]]
def way_meets(a, b, box, margin):
    for k in range(21):
        x = a[0] + (b[0] - a[0]) * k / 20
        y = a[1] + (b[1] - a[1]) * k / 20
        if box[0][0] - margin < x and x < box[0][1] + margin:
            if box[1][0] - margin < y and y < box[1][1] + margin:
                return True
    return False


# the pushes from `at` to `place`: straight, or round the line's nearer end (straight when
# the line has no mask of its own)
def way_to(at, place, line_box):
    if line_box is None or not way_meets(at, place, line_box, 0.03):
        return [place]
    lane = line_box[1][1] + 0.05
    if at[1] < (line_box[1][0] + line_box[1][1]) / 2:
        lane = line_box[1][0] - 0.05
    return [(at[0], lane), (place[0], lane), place]


# the object of a mask no larger than `area` whose centre is nearest `place`
def nearest(masks, place, area):
    best, best_distance = None, 1.0
    for j in range(len(masks)):
        loc = Pixel2Loc(obj=j, masks=masks)
        distance = abs(loc.x - place[0]) + abs(loc.y - place[1])
        if masks[j].area <= area and distance < best_distance:
            best, best_distance = loc, distance
    return best


def <<function>>() -> dict:
    """<<instruction>>"""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    zone = CLIPRetrieval(objs=objs, query=<<bounds>>)
    # a line drawn across the rectangle can be one mask with it, and no mask of its own
    line, line_box = zone, None
    try:
        line = CLIPRetrieval(objs=objs, query=<<constraint>>, pre_obj1=zone)
        line_box = MaskExtent(obj=line, masks=masks)
    except ValueError:
        pass
    shown = <<swept_obj>>
    try:
        first = CLIPRetrieval(objs=objs, query=shown, pre_obj1=zone, pre_obj2=line)
    except ValueError:
        if isinstance(shown, str):
            raise
        # a small object's texture blurs in the top view: an object whose texture has the
        # image's name, else the other object looking most like the image
        shown_objs, shown_masks = ImageCrop(image=shown, masks=SAM(image=shown))
        shown_texture = CLIPClassify(objs=shown_objs[:1], attribute='texture')[0]
        named = CLIPClassify(objs=objs, attribute='texture')
        others = []
        for i in range(len(objs)):
            if i != zone and i != line:
                others.append(i)
        row, col = get_objs_match(objs_list1=shown_objs[:1], objs_list2=[objs[i] for i in others])
        first = others[col[0]]
        for i in others:
            if named[i] == shown_texture:
                first = i
    # the objects to sweep: every one of the named object's texture
    textures = CLIPClassify(objs=objs, attribute='texture')
    swept = []
    for i in range(len(objs)):
        if i != zone and i != line and textures[i] == textures[first]:
            swept.append(i)
    count = <<count>>
    if count == 0 or count > len(swept):
        count = len(swept)
    zx, zy = MaskExtent(obj=zone, masks=masks)
    middle = Pixel2Loc(obj=zone, masks=masks)
    # a line across the rectangle leaves its open side free: the objects go 4 cm inside it;
    # a line outside it leaves all of it free: they go to its middle, round the line
    target_x = zx[1] - 0.04
    if line_box is not None:
        line_x = (line_box[0][0] + line_box[0][1]) / 2
        if line_x < zx[0] or zx[1] < line_x:
            target_x = (zx[0] + zx[1]) / 2
    # places across the middle of the zone, 6 cm apart
    slots = [middle.y - 0.06, middle.y, middle.y + 0.06]
    # objects whose first push meets fewer others go first, then those with fewer pushes
    plans = []
    for i in swept:
        at = Pixel2Loc(obj=i, masks=masks)
        slot = slots[0]
        for s in slots:
            if abs(s - at.y) < abs(slot - at.y):
                slot = s
        way = way_to((at.x, at.y), (target_x, slot), line_box)
        others = 0
        for j in range(len(objs)):
            there = Pixel2Loc(obj=j, masks=masks)
            spot = [[there.x, there.x], [there.y, there.y]]
            if j != i and j != zone and j != line and way_meets((at.x, at.y), way[0], spot, 0.04):
                others += 1
        plans.append((others, len(way), abs(at.x - target_x), i))
    plans.sort()
    taken = []
    info = {'success': True}
    for others, pushes, distance, i in plans[:count]:
        at = Pixel2Loc(obj=i, masks=masks)
        slot = None
        for s in slots:
            if s not in taken and (slot is None or abs(s - at.y) < abs(slot - at.y)):
                slot = s
        if slot is None:
            break
        taken.append(slot)
        area = 2 * masks[i].area
        for place in way_to((at.x, at.y), (target_x, slot), line_box):
            # a block already standing there (on the lane) needs no push to it
            if abs(at.x - place[0]) + abs(at.y - place[1]) < 0.01:
                continue
            info = RobotExecution(action=Push(pick=at, place=place, bounds=BOUNDS))
            if not info['success']:
                SaveFailureImage()
                return info
            # look again: the object is near where the push took it
            now = SAM(image=GetObsImage(obs))
            at = nearest(now, place, area)
    return info
