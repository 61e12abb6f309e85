# task: scene_understanding
def main() -> dict:
    """Put the <<dragged_texture>> object in {scene} into the <<base_texture>> object."""
    scene = templates['scene']
    scene_masks = SAM(scene)
    scene_objs, scene_masks = ImageCrop(scene, scene_masks)
    in_scene = CLIPRetrieval(scene_objs, "<<dragged_texture>> object")
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    dragged = CLIPRetrieval(objs, scene_objs[in_scene])
    base = CLIPRetrieval(objs, "<<base_texture>> object", pre_obj1=dragged)
    action = PickPlace(pick=Pixel2Loc(dragged, masks), place=Pixel2Loc(base, masks), bounds=BOUNDS)
    return RobotExecution(action)
