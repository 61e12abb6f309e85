# task: scene_understanding
def main():
    # the object of the scene with the named texture, then the same object on the table
    scene = templates["scene"]
    scene_objs, scene_masks = ImageCrop(scene, SAM(scene))
    wanted = scene_objs[CLIPRetrieval(scene_objs, "the <<dragged_texture>> object")]
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    row, col = get_objs_match([wanted], objs)
    dragged = col[0]
    base = CLIPRetrieval(objs, "the <<base_texture>> object", pre_obj1=dragged)
    actions = [PickPlace(Pixel2Loc(dragged, masks), Pixel2Loc(base, masks), BOUNDS)]
    for a in actions:
        result = RobotExecution(a)
    return result
