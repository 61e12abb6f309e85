# task: rotate
# modality: text
def main():
    """Rotate the <<dragged_obj>> <<angle>> degrees."""
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    obj = CLIPRetrieval(objs, "the <<dragged_obj>>")
    loc = Pixel2Loc(obj, masks)
    return RobotExecution(PickPlace(loc, loc, BOUNDS, yaw_angle_degree=<<angle>>))
