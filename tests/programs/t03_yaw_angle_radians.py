# task: rotate
import math

def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    target = CLIPRetrieval(objs, templates.get("dragged_obj"))
    location = Pixel2Loc(target, masks)
    action = PickPlace(location, location, BOUNDS, yaw_angle=math.radians(<<angle>>), degrees=False)
    return RobotExecution(action)
