# task: rotate
import numpy as np

image_obs = GetObsImage(obs)
masks = SAM(image_obs)
objs, masks = ImageCrop(image_obs, masks)
idx = CLIPRetrieval(objs, templates['dragged_obj'])
rad = np.deg2rad(<<angle>>)
loc = Pixel2Loc(idx, masks)
print(RobotExecution(PickPlace(loc, loc, BOUNDS, np.rad2deg(rad))))
