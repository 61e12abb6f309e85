# task: rearrange_then_restore
def main():
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    scene_objs, scene_masks = ImageCrop(templates['scene'], SAM(templates['scene']))
    row, col = get_objs_match(objs, scene_objs)
    for a in DistractorActions(masks, row):
        RobotExecution(a)
    for k in range(len(row)):
        RobotExecution(PickPlace(Pixel2Loc(row[k], masks), Pixel2Loc(col[k], scene_masks), BOUNDS))
    info = None
    for k in range(len(row)):
        now = GetObsImage(obs)
        now_objs, now_masks = ImageCrop(now, SAM(now))
        j = CLIPRetrieval(now_objs, objs[row[k]])
        info = RobotExecution(PickPlace(Pixel2Loc(j, now_masks), Pixel2Loc(row[k], masks), BOUNDS))
    return info
