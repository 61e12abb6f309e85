# task: rotate
def main():
    # two half turns make the whole one
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    obj = CLIPRetrieval(objs, templates['dragged_obj'])
    half = <<angle>> / 2
    info = None
    for step in range(2):
        image = GetObsImage(obs)
        objs, masks = ImageCrop(image, SAM(image))
        obj = CLIPRetrieval(objs, templates['dragged_obj'])
        loc = Pixel2Loc(obj, masks)
        info = RobotExecution(PickPlace(loc, loc, BOUNDS, yaw_angle_degree=half))
    return info
