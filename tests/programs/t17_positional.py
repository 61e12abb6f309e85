# task: pick_in_order_then_restore
image_obs = GetObsImage(obs)
masks = SAM(image_obs)
objs, masks = ImageCrop(image_obs, masks)
d = CLIPRetrieval(objs, templates['dragged_obj'])
b1 = CLIPRetrieval(objs, templates['base_obj_1'], d)
b2 = CLIPRetrieval(objs, templates['base_obj_2'], d, b1)
locs = [Pixel2Loc(i, masks) for i in (d, b1, b2, d)]
for k in range(3):
    info = RobotExecution(PickPlace(locs[k], locs[k + 1], BOUNDS))
print(info)
