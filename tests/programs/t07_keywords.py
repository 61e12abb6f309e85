# task: novel_noun
def main() -> dict:
    """This is a dax {dragged_obj_1}. This is a wug {base_obj}. Put a dax into a wug."""
    # the nouns are defined by their images: a dax looks like templates['dragged_obj_1']
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    wug = CLIPRetrieval(objs=objs, query=templates['base_obj'])
    dax = CLIPRetrieval(objs=objs, query=templates['dragged_obj_1'], pre_obj1=wug)
    action = PickPlace(pick=Pixel2Loc(obj=dax, masks=masks),
                       place=Pixel2Loc(obj=wug, masks=masks), bounds=BOUNDS)
    return RobotExecution(action=action)
