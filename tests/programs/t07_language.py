# task: novel_noun
# modality: text
def main():
    """This is a dax <<dragged_obj_1>>. This is a wug <<base_obj>>. Put a dax into a wug."""
    names = {"dax": "the <<dragged_obj_1>>", "wug": "the <<base_obj>>"}
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    target = CLIPRetrieval(objs, names["wug"])
    thing = CLIPRetrieval(objs, names["dax"], pre_obj1=target)
    return RobotExecution(PickPlace(Pixel2Loc(thing, masks), Pixel2Loc(target, masks), BOUNDS))
