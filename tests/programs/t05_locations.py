# task: rearrange_then_restore
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    scene_objs, scene_masks = ImageCrop(templates['scene'], SAM(templates['scene']))
    row, col = get_objs_match(objs, scene_objs)
    homes = {}
    for i in row:
        homes[i] = Pixel2Loc(i, masks)   # remember where each object started
    targets = [Pixel2Loc(j, scene_masks) for j in col]
    RobotExecution(DistractorActions(masks, row))
    RobotExecution([PickPlace(homes[i], t, BOUNDS) for i, t in zip(row, targets)])
    # the targets now hold the objects: pick there and bring each one home
    return RobotExecution([PickPlace(t, homes[i], BOUNDS) for i, t in zip(row, targets)])
