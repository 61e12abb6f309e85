# task: visual_manipulation
# a program without main(): everything at the top level
image_obs = GetObsImage(obs)
masks = SAM(image_obs)
objs, masks = ImageCrop(image_obs, masks)
base_idx = CLIPRetrieval(objs, templates["base_obj"])
dragged_idx = CLIPRetrieval(objs, templates["dragged_obj"], pre_obj1=base_idx, pre_obj2=None)
pick = Pixel2Loc(dragged_idx, masks)
place = Pixel2Loc(base_idx, masks)
result = RobotExecution([PickPlace(pick, place, BOUNDS)])
