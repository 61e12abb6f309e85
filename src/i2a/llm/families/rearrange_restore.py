def <<function>>() -> dict:
    """<<instruction>>"""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    scene = <<scene>>
    scene_masks = SAM(image=scene)
    scene_objs, scene_masks = ImageCrop(image=scene, masks=scene_masks)
    row, col = get_objs_match(objs_list1=objs, objs_list2=scene_objs)
    # objects that are not in the goal scene go out of the way, then each matched one moves
    actions = DistractorActions(mask_obs=masks, obj_list=row)
    actions.extend(RearrangeActions(pick_masks=masks, place_masks=scene_masks, pick_ind=row,
                                    place_ind=col, bounds=BOUNDS))
    RobotExecution(action=actions)
    # restore: look again, and bring each moved object back to where it was at the start
    now = GetObsImage(obs)
    now_masks = SAM(image=now)
    now_objs, now_masks = ImageCrop(image=now, masks=now_masks)
    restore = []
    for i in row:
        j = CLIPRetrieval(objs=now_objs, query=objs[i])
        restore.append(PickPlace(pick=Pixel2Loc(obj=j, masks=now_masks),
                                 place=Pixel2Loc(obj=i, masks=masks), bounds=BOUNDS))
    info = RobotExecution(action=restore)
    if not info['success']:
        SaveFailureImage()
    return info
