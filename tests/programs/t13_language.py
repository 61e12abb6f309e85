# task: sweep_without_touching
# level: L4
# modality: text
def main() -> dict:
    """Sweep <<det>> <<swept_obj>>s into the <<bounds>> without touching the <<constraint>>."""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    zone = CLIPRetrieval(objs=objs, query='the <<bounds>>')
    line = CLIPRetrieval(objs=objs, query='the <<constraint>>', pre_obj1=zone)
    first = CLIPRetrieval(objs=objs, query='the <<swept_obj>>', pre_obj1=zone, pre_obj2=line)
    looks = CLIPClassify(objs=objs, attribute='texture')
    blocks = [i for i in range(len(objs)) if i != zone and i != line and looks[i] == looks[first]]
    wanted = {'all': len(blocks), 'any': 1, 'one': 1, 'two': 2, 'three': 3}['<<det>>']
    zx, zy = MaskExtent(obj=zone, masks=masks)
    lx, ly = MaskExtent(obj=line, masks=masks)
    # the line lies across the open side: go round its nearer end, then into the rectangle
    centre_x = (zx[0] + zx[1]) / 2
    rows = [zy[0] + 0.04, (zy[0] + zy[1]) / 2, zy[1] - 0.04]
    for k in range(wanted):
        i = blocks[k]
        at = Pixel2Loc(obj=i, masks=masks)
        lane = ly[1] + 0.05 if at.y > (ly[0] + ly[1]) / 2 else ly[0] - 0.05
        size = masks[i].area
        for place in [(at.x, lane), (centre_x, lane), (centre_x, rows[k])]:
            RobotExecution(action=Push(pick=at, place=place, bounds=BOUNDS))
            # look again: the block now stands near the place it was pushed to
            now = SAM(image=GetObsImage(obs))
            near = [Pixel2Loc(obj=j, masks=now) for j in range(len(now)) if now[j].area < 2 * size]
            at = min(near, key=lambda l: abs(l.x - place[0]) + abs(l.y - place[1]))
    return {'success': True}
