# task: visual_manipulation
# expect: line 6: IndexError: mask index 10 out of range (3 masks)
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    loc = Pixel2Loc(10, masks)
    return RobotExecution(PickPlace(loc, loc, BOUNDS))
