# task: same_shape
# modality: text
def main():
    """Put all objects with the same profile as the <<base_obj>> into it."""
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    base = CLIPRetrieval(objs, 'the <<base_obj>>')
    profile = CLIPClassify(objs, 'profile')
    here = Pixel2Loc(base, masks)
    picks = [Pixel2Loc(i, masks) for i, p in enumerate(profile) if p == profile[base] and i != base]
    return RobotExecution([PickPlace(p, here, BOUNDS) for p in picks])
