# task: visual_manipulation
def main() -> dict:
    """
    Put the {dragged_obj} into the {base_obj}.
    Save the images when it fails.
    """
    image_obs = GetObsImage(obs)
    masks = SAM(image_obs)
    objs, masks = ImageCrop(image_obs, masks)
    base_obj = CLIPRetrieval(objs, templates['base_obj'])
    dragged_obj = CLIPRetrieval(objs, templates['dragged_obj'], pre_obj1=base_obj)
    actions = []
    actions.append(PickPlace(Pixel2Loc(dragged_obj, masks), Pixel2Loc(base_obj, masks), BOUNDS))
    info = {}
    for action in actions:
        info = RobotExecution(action)
    if not info['success']:
        SaveFailureImage()
    return info

main()
