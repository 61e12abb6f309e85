<<imports>>
def <<function>>() -> dict:
    """<<instruction>>"""
    # SAM returns the mask under each of the user's clicks, in click order
    image = GetObsImage(obs)
    masks = SAM(image=image)
    loc = Pixel2Loc(obj=<<dragged_obj>>, masks=masks)
    # a rotation picks and places at the same spot; the angle is clockwise seen from above
    action = PickPlace(pick=loc, place=loc, bounds=BOUNDS, yaw_angle_degree=<<angle>>)
    info = RobotExecution(action=action)
    if not info['success']:
        SaveFailureImage()
    return info
