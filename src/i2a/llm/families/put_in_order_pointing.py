def <<function>>() -> dict:
    """<<instruction>>"""
    # SAM returns the mask under each of the user's clicks, in click order
    image = GetObsImage(obs)
    masks = SAM(image=image)
    start = Pixel2Loc(obj=<<dragged_obj>>, masks=masks)
    loc1 = Pixel2Loc(obj=<<base_obj_1>>, masks=masks)
    loc2 = Pixel2Loc(obj=<<base_obj_2>>, masks=masks)
    # picking at a base's location takes the object lying in it
    actions = [PickPlace(pick=start, place=loc1, bounds=BOUNDS),
               PickPlace(pick=loc1, place=loc2, bounds=BOUNDS)]
<<restore>>
    info = RobotExecution(action=actions)
    if not info['success']:
        SaveFailureImage()
    return info
