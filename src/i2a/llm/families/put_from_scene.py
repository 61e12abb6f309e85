def <<function>>() -> dict:
    """<<instruction>>"""
    # the scene image shows the object by its texture: find it there first
    scene = <<scene>>
    scene_masks = SAM(image=scene)
    scene_objs, scene_masks = ImageCrop(image=scene, masks=scene_masks)
    in_scene = CLIPRetrieval(objs=scene_objs, query=<<dragged_texture>>)
    # then find the same object, and the base named by its texture, in the workspace
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    dragged_obj = CLIPRetrieval(objs=objs, query=scene_objs[in_scene])
    base_obj = CLIPRetrieval(objs=objs, query=<<base_texture>>, pre_obj1=dragged_obj)
    pick_loc = Pixel2Loc(obj=dragged_obj, masks=masks)
    place_loc = Pixel2Loc(obj=base_obj, masks=masks)
    action = PickPlace(pick=pick_loc, place=place_loc, bounds=BOUNDS)
    info = RobotExecution(action=action)
    if not info['success']:
        SaveFailureImage()
    return info
