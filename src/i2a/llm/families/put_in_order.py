# what main() saw, for verify()
seen = {}

def <<function>>() -> dict:
    """<<instruction>>"""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    dragged_obj = CLIPRetrieval(objs=objs, query=<<dragged_obj>>)
    first = CLIPRetrieval(objs=objs, query=<<base_obj_1>>, pre_obj1=dragged_obj)
    second = CLIPRetrieval(objs=objs, query=<<base_obj_2>>, pre_obj1=dragged_obj, pre_obj2=first)
    seen['object'] = objs[dragged_obj]
    seen['last'] = masks[second]
    for i in range(len(masks)):
        if i != dragged_obj and IsInside(obj=dragged_obj, base=i, masks=masks):
            seen['start'] = masks[i]
    start = Pixel2Loc(obj=dragged_obj, masks=masks)
    loc1 = Pixel2Loc(obj=first, masks=masks)
    loc2 = Pixel2Loc(obj=second, masks=masks)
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
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    try:
        dragged_obj = CLIPRetrieval(objs=objs, query=seen['object'])
    except ValueError:
        return {'done': False, 'why': 'the object is out of sight'}
<<last_base>>
    if seen['held'] and IsInside(obj=dragged_obj, base=last, masks=masks):
        return {'done': True, 'why': 'in its last base'}
    return {'done': False, 'why': 'not in its last base'}
