def <<function>>() -> dict:
    """<<instruction>>"""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    base_obj = CLIPRetrieval(objs=objs, query=<<base_obj>>)
    words = CLIPClassify(objs=objs, attribute=<<attribute>>)
    place = Pixel2Loc(obj=base_obj, masks=masks)
    actions = []
    for i in range(len(objs)):
        if i != base_obj and words[i] == words[base_obj]:
            actions.append(PickPlace(pick=Pixel2Loc(obj=i, masks=masks), place=place,
                                     bounds=BOUNDS))
    info = RobotExecution(action=actions)
    if not info['success']:
        SaveFailureImage()
    return info
