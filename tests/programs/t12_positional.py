# task: sweep_without_exceeding
# level: L1
def main():
    """Sweep <<det>> {swept_obj} into {bounds} without exceeding {constraint}."""
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    zone = CLIPRetrieval(objs, templates['bounds'])
    line = CLIPRetrieval(objs, templates['constraint'], zone)
    first = CLIPRetrieval(objs, templates['swept_obj'], zone, line)
    looks = CLIPClassify(objs, 'texture')
    blocks = [i for i in range(len(objs)) if i not in (zone, line) and looks[i] == looks[first]]
    wanted = {'all': len(blocks), 'any': 1, 'one': 1, 'two': 2, 'three': 3}['<<det>>']
    (zx0, zx1), (zy0, zy1) = MaskExtent(zone, masks)
    (lx0, lx1), (ly0, ly1) = MaskExtent(line, masks)
    # the line crosses the rectangle: the blocks go between the line and the open side
    x = (lx1 + zx1) / 2
    lanes = [zy0 + 0.04, (zy0 + zy1) / 2, zy1 - 0.04]
    # the blocks nearest the rectangle first, each to the free lane nearest it, straight
    spots = sorted([(Pixel2Loc(i, masks).x, i) for i in blocks])[:wanted]
    info = None
    for _, i in spots:
        loc = Pixel2Loc(i, masks)
        lane = min(lanes, key=lambda y: abs(y - loc.y))
        lanes.remove(lane)
        info = RobotExecution(Push(loc, (x, lane), BOUNDS))
    return info
