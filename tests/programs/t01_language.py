# task: visual_manipulation
# modality: text
def main():
    """Put the <<dragged_obj>> into the <<base_obj>>."""
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    base = CLIPRetrieval(objs, "the <<base_obj>>")
    dragged = CLIPRetrieval(objs, "the <<dragged_obj>>", pre_obj1=base)
    return RobotExecution(PickPlace(Pixel2Loc(dragged, masks), Pixel2Loc(base, masks), BOUNDS))
