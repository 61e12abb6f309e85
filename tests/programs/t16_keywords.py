# task: manipulate_old_neighbor
def main() -> dict:
    """First put {dragged_obj} into {base_obj} then put the object that was previously at its <<direction>> into the same {base_obj}."""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    base = CLIPRetrieval(objs=objs, query=templates['base_obj'])
    dragged = CLIPRetrieval(objs=objs, query=templates['dragged_obj'], pre_obj1=base)
    start = Pixel2Loc(obj=dragged, masks=masks)
    # north is towards smaller x, south larger x, west smaller y, east larger y
    step = {'north': (-1, 0), 'south': (1, 0), 'west': (0, -1), 'east': (0, 1)}['<<direction>>']
    best, neighbour = 1.0, None
    for i in range(len(masks)):
        if i in (base, dragged):
            continue
        loc = Pixel2Loc(obj=i, masks=masks)
        ahead = (loc.x - start.x) * step[0] + (loc.y - start.y) * step[1]
        aside = abs((loc.x - start.x) * step[1] - (loc.y - start.y) * step[0])
        # straight ahead beats a diagonal: the nearest within 45 degrees
        if ahead > 0.05 and aside < ahead and ahead + aside < best:
            best, neighbour = ahead + aside, i
    base_loc = Pixel2Loc(obj=base, masks=masks)
    actions = [PickPlace(pick=start, place=base_loc, bounds=BOUNDS)]
    actions.append(PickPlace(pick=Pixel2Loc(obj=neighbour, masks=masks), place=base_loc,
                             bounds=BOUNDS))
    return RobotExecution(action=actions)
