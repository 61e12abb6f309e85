# task: rotate
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    target = CLIPRetrieval(objs, templates['dragged_obj'])
    location = Pixel2Loc(target, masks)
    info = RobotExecution(PickPlace(pick=location, place=location, bounds=BOUNDS,
                                    yaw_angle=<<angle>>, degrees=True))
    return info
