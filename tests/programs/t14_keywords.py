# task: same_texture
# level: L4
def main() -> dict:
    """Put all objects with the same texture as {base_obj} into it."""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    base = CLIPRetrieval(objs=objs, query=templates['base_obj'])
    textures = CLIPClassify(objs=objs, attribute='texture')
    place = Pixel2Loc(obj=base, masks=masks)
    # every other object of the base's texture, whatever its shape
    same = [i for i in range(len(objs)) if i != base and textures[i] == textures[base]]
    actions = [PickPlace(pick=Pixel2Loc(obj=i, masks=masks), place=place, bounds=BOUNDS)
               for i in same]
    return RobotExecution(action=actions)
