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
        # the matched pair that changed place is this move; a pair named alike outranks any
        # other (the match may pair an object the move covered with one it uncovered), but a
        # stack's top may be named otherwise in the next frame, where another object shows
        # through it, so a pair named apart is the move when no pair named alike moved
        moved, best = None, 0
        for i, j in zip(row, col):
            was = Pixel2Loc(obj=i, masks=before_masks)
            now = Pixel2Loc(obj=j, masks=after_masks)
            distance = abs(now.x - was.x) + abs(now.y - was.y)
            rank = distance + (1 if before_textures[i] == after_textures[j] else 0)
            if distance > 0.05 and rank > best:
                moved, best = (was, now), rank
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
