# task: rearrange
def main():
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    scene = templates.get('scene')
    scene_objs, scene_masks = ImageCrop(scene, SAM(scene))
    row, col = get_objs_match(objs, scene_objs)
    info = {}
    for action in DistractorActions(masks, row):
        info = RobotExecution(action)
    for i, j in zip(row, col):
        action = PickPlace(Pixel2Loc(i, masks), Pixel2Loc(j, scene_masks), BOUNDS)
        info = RobotExecution(action)
    return info
