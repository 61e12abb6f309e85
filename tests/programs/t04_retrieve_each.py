# task: rearrange
def main():
    """Find each object of the goal scene on the table and put it where the scene shows it."""
    scene = templates['scene']
    scene_objs, scene_masks = ImageCrop(scene, SAM(scene))
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    taken = []
    moves = []
    for k in range(len(scene_objs)):
        i = CLIPRetrieval(objs, scene_objs[k])
        taken.append(i)
        moves.append(PickPlace(Pixel2Loc(i, masks), Pixel2Loc(k, scene_masks), BOUNDS))
    others = DistractorActions(masks, taken)
    return RobotExecution(others + moves)
