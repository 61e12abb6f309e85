# task: visual_manipulation
# expect: line 7: ValueError: PickPlace() argument 'bounds' must be [[x_min, x_max], [y_min, y_max], ...]
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    loc = Pixel2Loc(0, masks)
    action = PickPlace(loc, loc, [0.25, 0.75])
    return RobotExecution(action)
