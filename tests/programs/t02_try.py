# task: scene_understanding
def main():
    scene = templates['scene']
    scene_objs, scene_masks = ImageCrop(scene, SAM(scene))
    try:
        idx = CLIPRetrieval(scene_objs, "<<dragged_texture>> object")
    except ValueError:
        idx = 0
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    dragged = CLIPRetrieval(objs, scene_objs[idx])
    base = CLIPRetrieval(objs, "<<base_texture>> object", dragged)
    info = RobotExecution(PickPlace(Pixel2Loc(dragged, masks), Pixel2Loc(base, masks), BOUNDS))
    return info
