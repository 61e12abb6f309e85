# task: follow_motion
# level: L4
def where_in(image, query):
    """The table location of the object matching `query` in `image`."""
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    return Pixel2Loc(CLIPRetrieval(objs, query), masks)

def main():
    target = templates.get('dragged_obj')
    path = [where_in(templates.get('frame_%d' % k), target) for k in range(3)]
    start = where_in(GetObsImage(obs), target)
    print('path:', path)
    moves = []
    for k in range(1, len(path)):
        moves.append(PickPlace(start if k == 1 else path[k - 1], path[k], BOUNDS))
    for move in moves:
        result = RobotExecution(move)
    return result
