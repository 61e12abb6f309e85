# task: visual_manipulation
def main() -> dict:
    """Put the {dragged_obj} into the {base_obj}."""
    image_obs = GetObsImage(obs)
    masks = SAM(image=image_obs)
    objs, masks = ImageCrop(image=image_obs, masks=masks)
    base_obj = CLIPRetrieval(objs=objs, query=templates['base_obj'])
    dragged_obj = CLIPRetrieval(objs=objs, query=templates['dragged_obj'], pre_obj1=base_obj)
    pick_loc = Pixel2Loc(obj=dragged_obj, masks=masks)
    place_loc = Pixel2Loc(obj=base_obj, masks=masks)
    action = PickPlace(pick=pick_loc, place=place_loc, bounds=BOUNDS)
    info = RobotExecution(action=action)
    return info
