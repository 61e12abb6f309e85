def <<function>>() -> dict:
    """<<instruction>>"""
    # see the workspace and cut every object out of the top view
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    # the base first, then the object to move, which must be another one
    base_obj = CLIPRetrieval(objs=objs, query=<<base_obj>>)
    dragged_obj = CLIPRetrieval(objs=objs, query=<<dragged_obj>>, pre_obj1=base_obj)
    pick_loc = Pixel2Loc(obj=dragged_obj, masks=masks)
    place_loc = Pixel2Loc(obj=base_obj, masks=masks)
    action = PickPlace(pick=pick_loc, place=place_loc, bounds=BOUNDS)
    info = RobotExecution(action=action)
    if not info['success']:
        SaveFailureImage()
    return info

def <<verify>>() -> dict:
    """Looks again after acting: is the object inside the base now?"""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    try:
        base_obj = CLIPRetrieval(objs=objs, query=<<base_obj>>)
        dragged_obj = CLIPRetrieval(objs=objs, query=<<dragged_obj>>, pre_obj1=base_obj)
    except ValueError:
        return {'done': False, 'why': 'the object or the base is out of sight'}
    if IsInside(obj=dragged_obj, base=base_obj, masks=masks):
        return {'done': True, 'why': 'it lies inside the base'}
    return {'done': False, 'why': 'it is not inside the base'}
