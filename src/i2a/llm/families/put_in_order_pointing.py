# what main() saw, for verify()
seen = {}

def <<function>>() -> dict:
    """<<instruction>>"""
    # SAM gives the mask under each of the user's clicks, in order
    image = GetObsImage(obs)
    masks = SAM(image=image)
    dragged_obj = <<dragged_obj>>
    seen['object'] = ImageCrop(image=image, masks=[masks[dragged_obj]])[0][0]
    seen['last'] = masks[<<base_obj_2>>]
    # the base it starts in, among all objects (points=[])
    every = SAM(image=image, points=[])
    for i in range(len(every)):
        # its own mask lies inside it too, but not the other way round
        holds = IsInside(obj=masks[dragged_obj], base=i, masks=every)
        if holds and not IsInside(obj=i, base=masks[dragged_obj], masks=every):
            seen['start'] = every[i]
    start = Pixel2Loc(obj=dragged_obj, masks=masks)
    loc1 = Pixel2Loc(obj=<<base_obj_1>>, masks=masks)
    loc2 = Pixel2Loc(obj=<<base_obj_2>>, masks=masks)
    # a pick at a base takes what lies in it
    actions = [PickPlace(pick=start, place=loc1, bounds=BOUNDS),
               PickPlace(pick=loc1, place=loc2, bounds=BOUNDS)]
<<restore>>
    info = RobotExecution(action=actions)
    seen['held'] = info['success']
    if not info['success']:
        SaveFailureImage()
    return info

def <<verify>>() -> dict:
    """Is the object in its last base?"""
    image = GetObsImage(obs)
    masks = SAM(image=image, points=[])
    objs, masks = ImageCrop(image=image, masks=masks)
    try:
        dragged_obj = CLIPRetrieval(objs=objs, query=seen['object'])
    except ValueError:
        return {'done': False, 'why': 'the object is out of sight'}
<<last_base>>
    if seen['held'] and IsInside(obj=dragged_obj, base=last, masks=masks):
        return {'done': True, 'why': 'in its last base'}
    return {'done': False, 'why': 'not in its last base'}
