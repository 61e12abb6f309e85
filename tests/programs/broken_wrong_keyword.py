# task: rotate
# expect: line 7: TypeError: PickPlace() got an unexpected keyword argument 'yaw'
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    loc = Pixel2Loc(CLIPRetrieval(objs, templates['dragged_obj']), masks)
    action = PickPlace(pick=loc, place=loc, bounds=BOUNDS, yaw=90)
    return RobotExecution(action)
