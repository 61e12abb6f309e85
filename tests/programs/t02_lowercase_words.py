# task: scene_understanding
def main():
    words = "Put the <<dragged_texture>> object into the <<base_texture>> object".lower()
    dragged_words = words.split(" object into the ")[0].replace("put the ", "")
    base_words = words.split(" object into the ")[1].replace(" object", "")
    scene = templates['scene']
    scene_objs, _ = ImageCrop(scene, SAM(scene))
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    dragged = CLIPRetrieval(objs, scene_objs[CLIPRetrieval(scene_objs, dragged_words)])
    base = CLIPRetrieval(objs, base_words, pre_obj1=dragged)
    return RobotExecution(PickPlace(Pixel2Loc(dragged, masks), Pixel2Loc(base, masks), BOUNDS))
