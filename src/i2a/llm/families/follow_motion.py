def <<function>>() -> dict:
    """<<instruction>>"""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    dragged_obj = CLIPRetrieval(objs=objs, query=<<dragged_obj>>)
    here = Pixel2Loc(obj=dragged_obj, masks=masks)
    actions = []
    for frame in <<frames>>:
        frame_masks = SAM(image=frame)
        frame_objs, frame_masks = ImageCrop(image=frame, masks=frame_masks)
        shown = CLIPRetrieval(objs=frame_objs, query=<<dragged_obj>>)
        there = Pixel2Loc(obj=shown, masks=frame_masks)
        if abs(there.x - here.x) + abs(there.y - here.y) > 0.05:
            # picking at a frame's place takes the object standing there by then
            actions.append(PickPlace(pick=here, place=there, bounds=BOUNDS))
            here = there
    info = RobotExecution(action=actions)
    if not info['success']:
        SaveFailureImage()
    return info
