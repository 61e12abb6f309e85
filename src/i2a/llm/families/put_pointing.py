def <<function>>() -> dict:
    """<<instruction>>"""
    # SAM returns the mask under each of the user's clicks, in click order
    image = GetObsImage(obs)
    masks = SAM(image=image)
    dragged_obj = <<dragged_obj>>
    base_obj = <<base_obj>>
    pick_loc = Pixel2Loc(obj=dragged_obj, masks=masks)
    place_loc = Pixel2Loc(obj=base_obj, masks=masks)
    action = PickPlace(pick=pick_loc, place=place_loc, bounds=BOUNDS)
    info = RobotExecution(action=action)
    if not info['success']:
        SaveFailureImage()
    return info
