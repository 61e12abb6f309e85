# task: visual_manipulation
# expect: line 7: TypeError: PickPlace() missing 2 required positional arguments: 'place' and 'bounds'
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    dragged = CLIPRetrieval(objs, templates['dragged_obj'])
    action = PickPlace(Pixel2Loc(dragged, masks))
    return RobotExecution(action)
