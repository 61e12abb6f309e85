# task: rotate
# expect: line 7: ValueError: tool must be 'suction' (the only end effector), got 'gripper'
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    loc = Pixel2Loc(CLIPRetrieval(objs, templates['dragged_obj']), masks)
    return RobotExecution(PickPlace(loc, loc, BOUNDS, 90, tool='gripper'))
