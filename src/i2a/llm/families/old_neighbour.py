def <<function>>() -> dict:
    """<<instruction>>"""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    base_obj = CLIPRetrieval(objs=objs, query=<<base_obj>>)
    dragged_obj = CLIPRetrieval(objs=objs, query=<<dragged_obj>>, pre_obj1=base_obj)
    start = Pixel2Loc(obj=dragged_obj, masks=masks)
    # directions on the table: north is towards smaller x, west towards smaller y
    dx, dy = {'north': (-1, 0), 'south': (1, 0), 'west': (0, -1), 'east': (0, 1)}[<<direction>>]
    neighbour, nearest = None, 1.0
    for i in range(len(masks)):
        if i == base_obj or i == dragged_obj:
            continue
        loc = Pixel2Loc(obj=i, masks=masks)
        along = (loc.x - start.x) * dx + (loc.y - start.y) * dy
        across = abs((loc.x - start.x) * dy - (loc.y - start.y) * dx)
        # ahead within 45 degrees, and the nearest: a diagonal cell is farther
        distance = (along ** 2 + across ** 2) ** 0.5
        if along > 0.05 and across < along and distance < nearest:
            neighbour, nearest = i, distance
    if neighbour is None:
        raise ValueError('no object stands ' + <<direction>> + ' of the object')
    base_loc = Pixel2Loc(obj=base_obj, masks=masks)
    actions = [PickPlace(pick=start, place=base_loc, bounds=BOUNDS),
               PickPlace(pick=Pixel2Loc(obj=neighbour, masks=masks), place=base_loc,
                         bounds=BOUNDS)]
    info = RobotExecution(action=actions)
    if not info['success']:
        SaveFailureImage()
    return info
