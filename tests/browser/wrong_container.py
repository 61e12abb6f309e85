# A fixed wrong program for the trace page's browser test: it finds the base and the dragged
# object, but places the dragged object on another object (the first that is neither), so the
# episode fails on the task's check, deterministically. It keeps the views after the action
# (SaveFailureImage) and prints what it did, with characters a page must escape.
def main() -> dict:
    image_obs = GetObsImage(obs)
    masks = SAM(image=image_obs)
    objs, masks = ImageCrop(image=image_obs, masks=masks)
    base_obj = CLIPRetrieval(objs=objs, query=templates['base_obj'])
    dragged_obj = CLIPRetrieval(objs=objs, query=templates['dragged_obj'], pre_obj1=base_obj)
    # the mistake: the first object that is neither, instead of the base
    wrong_base = 0
    while wrong_base == base_obj or wrong_base == dragged_obj:
        wrong_base = wrong_base + 1
    pick_loc = Pixel2Loc(obj=dragged_obj, masks=masks)
    place_loc = Pixel2Loc(obj=wrong_base, masks=masks)
    action = PickPlace(pick=pick_loc, place=place_loc, bounds=BOUNDS)
    info = RobotExecution(action=action)
    SaveFailureImage()
    print('placed on object', wrong_base, '<not the base> & saved')
    return info
