# task: follow_motion
# level: L4
def main() -> dict:
    """Follow this motion for {dragged_obj}: {frame_0} {frame_1} {frame_2}."""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    obj = CLIPRetrieval(objs=objs, query=templates['dragged_obj'])
    here = Pixel2Loc(obj=obj, masks=masks)
    actions = []
    # frame_0 shows the start; every later frame is the next place on the path
    for name in ['frame_1', 'frame_2']:
        frame = templates[name]
        frame_objs, frame_masks = ImageCrop(image=frame, masks=SAM(image=frame))
        there = Pixel2Loc(obj=CLIPRetrieval(objs=frame_objs, query=templates['dragged_obj']),
                          masks=frame_masks)
        actions.append(PickPlace(pick=here, place=there, bounds=BOUNDS))
        here = there
    info = RobotExecution(action=actions)
    if not info['success']:
        SaveFailureImage()
    return info
