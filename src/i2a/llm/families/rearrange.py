def <<function>>() -> dict:
    """<<instruction>>"""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    # the goal scene is seen by the same camera: its masks mark the places
    scene = <<scene>>
    scene_masks = SAM(image=scene)
    scene_objs, scene_masks = ImageCrop(image=scene, masks=scene_masks)
    row, col = get_objs_match(objs_list1=objs, objs_list2=scene_objs)
    # objects that are not in the goal scene go out of the way, then each matched one moves
    actions = DistractorActions(mask_obs=masks, obj_list=row)
    actions.extend(RearrangeActions(pick_masks=masks, place_masks=scene_masks, pick_ind=row,
                                    place_ind=col, bounds=BOUNDS))
    info = RobotExecution(action=actions)
    if not info['success']:
        SaveFailureImage()
    return info

def <<verify>>() -> dict:
    """Looks again after acting: does every object stand where the goal scene shows it?"""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    scene = <<scene>>
    scene_masks = SAM(image=scene)
    scene_objs, scene_masks = ImageCrop(image=scene, masks=scene_masks)
    misplaced = OutOfPlace(objs=objs, masks=masks, goal_objs=scene_objs, goal_masks=scene_masks)
    if not misplaced:
        return {'done': True, 'why': 'every object stands where the goal scene shows it'}
    return {'done': False, 'why': str(len(misplaced)) + ' objects are not where the goal scene shows them'}
