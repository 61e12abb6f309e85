# task: twist
def main() -> dict:
    """Now twist all <<twist_obj_texture>> objects."""
    # each example shows one object before and after the twist: measure its turn
    turns = []
    for k in [1, 2, 3]:
        before = SAM(image=templates['before_twist_%d' % k])
        after = SAM(image=templates['after_twist_%d' % k])
        turns.append(MaskRotation(mask_before=before[0], mask_after=after[0]))
    angle = sorted(turns)[1]
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    first = CLIPRetrieval(objs=objs, query='<<twist_obj_texture>> object')
    textures = CLIPClassify(objs=objs, attribute='texture')
    actions = []
    for i, texture in enumerate(textures):
        if texture == textures[first]:
            loc = Pixel2Loc(obj=i, masks=masks)
            actions.append(PickPlace(pick=loc, place=loc, bounds=BOUNDS, yaw_angle_degree=angle))
    info = RobotExecution(action=actions)
    if not info['success']:
        SaveFailureImage()
    return info
