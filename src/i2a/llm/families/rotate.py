<<imports>>
# what main() saw, for verify() to look again at
seen = {}

def <<function>>() -> dict:
    """<<instruction>>"""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    dragged_obj = CLIPRetrieval(objs=objs, query=<<dragged_obj>>)
    loc = Pixel2Loc(obj=dragged_obj, masks=masks)
    seen['before'] = masks[dragged_obj]
    # a rotation picks and places at the same spot; the angle is clockwise seen from above
    action = PickPlace(pick=loc, place=loc, bounds=BOUNDS, yaw_angle_degree=<<angle>>)
    info = RobotExecution(action=action)
    if not info['success']:
        SaveFailureImage()
    return info

def <<verify>>() -> dict:
    """Looks again after acting: does the object lie turned by the angle asked?"""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    try:
        dragged_obj = CLIPRetrieval(objs=objs, query=<<dragged_obj>>)
    except ValueError:
        return {'done': False, 'why': 'the object is out of sight'}
    if IsRotated(mask_before=seen['before'], mask_after=masks[dragged_obj],
                 yaw_angle_degree=<<angle>>):
        return {'done': True, 'why': 'the object lies turned as asked'}
    return {'done': False, 'why': 'the object does not lie turned as asked'}
