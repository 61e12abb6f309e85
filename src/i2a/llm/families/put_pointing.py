# what main() saw, for verify() to look again at
seen = {}

def <<function>>() -> dict:
    """<<instruction>>"""
    # SAM returns the mask under each of the user's clicks, in click order
    image = GetObsImage(obs)
    masks = SAM(image=image)
    dragged_obj = <<dragged_obj>>
    base_obj = <<base_obj>>
    seen['object'] = ImageCrop(image=image, masks=[masks[dragged_obj]])[0][0]
    seen['base'] = masks[base_obj]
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
    # every object in view (points=[]), not only what the clicks fall on now
    masks = SAM(image=image, points=[])
    objs, masks = ImageCrop(image=image, masks=masks)
    try:
        dragged_obj = CLIPRetrieval(objs=objs, query=seen['object'])
    except ValueError:
        return {'done': False, 'why': 'the object is out of sight'}
    if IsInside(obj=dragged_obj, base=seen['base'], masks=masks):
        return {'done': True, 'why': 'it lies inside the base'}
    return {'done': False, 'why': 'it is not inside the base'}
