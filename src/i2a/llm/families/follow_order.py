def <<function>>() -> dict:
    """<<instruction>>"""
    frames = <<frames>>
    before_masks = SAM(image=frames[0])
    before_objs, before_masks = ImageCrop(image=frames[0], masks=before_masks)
    actions = []
    for frame in frames[1:]:
        after_masks = SAM(image=frame)
        after_objs, after_masks = ImageCrop(image=frame, masks=after_masks)
        row, col = get_objs_match(objs_list1=before_objs, objs_list2=after_objs)
        before_textures = CLIPClassify(objs=before_objs, attribute='texture')
        after_textures = CLIPClassify(objs=after_objs, attribute='texture')
        moved, farthest = None, 0.05
        for i, j in zip(row, col):
            if before_textures[i] != after_textures[j]:
                continue
            was = Pixel2Loc(obj=i, masks=before_masks)
            now = Pixel2Loc(obj=j, masks=after_masks)
            distance = abs(now.x - was.x) + abs(now.y - was.y)
            if distance > farthest:
                moved, farthest = (was, now), distance
        if moved is None:
            raise ValueError('no object moves between two frames')
        # the frames are seen by the workspace camera: picking at a frame's place takes the
        # object on top there, and placing on a stack puts it on top
        actions.append(PickPlace(pick=moved[0], place=moved[1], bounds=BOUNDS))
        before_objs, before_masks = after_objs, after_masks
    info = RobotExecution(action=actions)
    if not info['success']:
        SaveFailureImage()
    return info
