<<imports>>
def <<function>>() -> dict:
    """<<instruction>>"""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    dragged_obj = CLIPRetrieval(objs=objs, query=<<dragged_obj>>)
    loc = Pixel2Loc(obj=dragged_obj, masks=masks)
    # a rotation picks and places at the same spot; the angle is clockwise seen from above
    action = PickPlace(pick=loc, place=loc, bounds=BOUNDS, yaw_angle_degree=<<angle>>)
    info = RobotExecution(action=action)
    if not info['success']:
        SaveFailureImage()
    return info
