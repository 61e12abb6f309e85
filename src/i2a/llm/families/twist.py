def <<function>>() -> dict:
    """<<instruction>>"""
    # the angle is shown, not said: how far the object of each example turned
    examples = <<demos>>
    turns = []
    for before, after in examples:
        before_masks = SAM(image=before)
        after_masks = SAM(image=after)
        turns.append(MaskRotation(mask_before=before_masks[0], mask_after=after_masks[0]))
    angle = sorted(turns)[len(turns) // 2]
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    # every object of the texture named: the best match, and each one of its texture
    first = CLIPRetrieval(objs=objs, query=<<dragged_texture>>)
    textures = CLIPClassify(objs=objs, attribute='texture')
    actions = []
    for i in range(len(objs)):
        if textures[i] == textures[first]:
            loc = Pixel2Loc(obj=i, masks=masks)
            actions.append(PickPlace(pick=loc, place=loc, bounds=BOUNDS, yaw_angle_degree=angle))
    info = RobotExecution(action=actions)
    if not info['success']:
        SaveFailureImage()
    return info
