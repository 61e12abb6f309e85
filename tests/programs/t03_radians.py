# task: rotate
import numpy as np

def main():
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    obj = CLIPRetrieval(objs, templates['dragged_obj'])
    angle = <<angle>> * np.pi / 180  # the instruction's angle in radians
    degrees = angle * 180 / np.pi
    loc = Pixel2Loc(obj, masks)
    return RobotExecution(PickPlace(loc, loc, BOUNDS, yaw_angle_degree=degrees))
