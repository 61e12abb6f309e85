# task: same_shape
def main() -> dict:
    """Put all objects with the same profile as {base_obj} into it."""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    base = CLIPRetrieval(objs=objs, query=templates['base_obj'])
    # the profile is the outline's family (square or round), shared across shapes
    profiles = CLIPClassify(objs=objs, attribute='profile')
    place = Pixel2Loc(obj=base, masks=masks)
    actions = []
    for i in range(len(objs)):
        if i != base and profiles[i] == profiles[base]:
            actions.append(PickPlace(pick=Pixel2Loc(obj=i, masks=masks), place=place,
                                     bounds=BOUNDS))
    info = RobotExecution(action=actions)
    if not info['success']:
        SaveFailureImage()
    return info
