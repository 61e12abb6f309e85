# task: visual_manipulation
import numpy as np
import time

def main():
    # look at the workspace
    image_obs = GetObsImage(obs)
    masks = SAM(image_obs)
    objs, masks = ImageCrop(image_obs, masks)
    # find the two objects the instruction names
    dragged_obj = CLIPRetrieval(objs, templates['dragged_obj'])
    base_obj = CLIPRetrieval(objs, templates['base_obj'], pre_obj1=dragged_obj)
    print("dragged:", dragged_obj, "base:", base_obj)
    time.sleep(0.5)
    action = PickPlace(pick=Pixel2Loc(dragged_obj, masks), place=Pixel2Loc(base_obj, masks),
                       bounds=BOUNDS, yaw_angle_degree=0)
    info = RobotExecution(action=action)
    print(info)
