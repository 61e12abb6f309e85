# task: visual_manipulation
def main():
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    base = CLIPRetrieval(objs, templates.get('base_obj'))
    dragged = CLIPRetrieval(objs, templates.get('dragged_obj'), base)
    action = PickPlace(Pixel2Loc(dragged, masks), Pixel2Loc(base, masks), BOUNDS)
    return RobotExecution(action)
