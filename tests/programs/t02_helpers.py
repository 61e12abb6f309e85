# task: scene_understanding
def crops_of(image):
    masks = SAM(image)
    return ImageCrop(image, masks)

def main() -> dict:
    """Put the <<dragged_texture>> object in {scene} into the <<base_texture>> object."""
    scene_objs, scene_masks = crops_of(templates['scene'])
    objs, masks = crops_of(GetObsImage(obs))
    query = scene_objs[CLIPRetrieval(scene_objs, query="<<dragged_texture>> object")]
    dragged_obj = CLIPRetrieval(objs, query)
    base_obj = CLIPRetrieval(objs, query="<<base_texture>> object", pre_obj1=dragged_obj)
    return RobotExecution(action=PickPlace(pick=Pixel2Loc(dragged_obj, masks),
                                           place=Pixel2Loc(base_obj, masks), bounds=BOUNDS))
