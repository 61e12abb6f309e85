# task: sweep_without_exceeding
# modality: text
def main():
    """Sweep <<det>> <<swept_obj>>s into the <<bounds>> without exceeding the <<constraint>>."""
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    zone = CLIPRetrieval(objs, 'the <<bounds>>')
    first = CLIPRetrieval(objs, 'the <<swept_obj>>', zone)
    looks = CLIPClassify(objs, 'texture')
    blocks = [i for i in range(len(objs)) if i != zone and looks[i] == looks[first]]
    wanted = {'all': len(blocks), 'any': 1, 'one': 1, 'two': 2, 'three': 3}['<<det>>']
    (zx0, zx1), (zy0, zy1) = MaskExtent(zone, masks)
    middle = Pixel2Loc(zone, masks)
    # the line lies across the rectangle: the blocks stop 4 cm inside its open side, far
    # from the line, in lanes 6 cm apart
    x = zx1 - 0.04
    lanes = [middle.y - 0.06, middle.y, middle.y + 0.06]
    # the blocks nearest the rectangle first, each straight to the free lane nearest it
    order = sorted([(Pixel2Loc(i, masks).x, i) for i in blocks])[:wanted]
    info = None
    for _, i in order:
        loc = Pixel2Loc(i, masks)
        lane = min(lanes, key=lambda y: abs(y - loc.y))
        lanes.remove(lane)
        info = RobotExecution(Push(loc, (x, lane), BOUNDS))
    return info
