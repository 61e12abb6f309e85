# task: rearrange
image_obs = GetObsImage(obs)
masks = SAM(image_obs)
objs, masks = ImageCrop(image_obs, masks)
scene_objs, scene_masks = ImageCrop(templates['scene'], SAM(templates['scene']))
row, col = get_objs_match(objs, scene_objs)
print("matched", len(row), "objects:", row, col)
actions = []
actions.extend(DistractorActions(masks, row))
actions.extend(RearrangeActions(masks, scene_masks, row, col, BOUNDS))
info = RobotExecution(actions)
if not info['success']:
    SaveFailureImage()
print(info)
