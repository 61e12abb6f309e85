# task: rearrange_then_restore
def main():
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    scene_objs, scene_masks = ImageCrop(templates['scene'], SAM(templates['scene']))
    row, col = get_objs_match(objs, scene_objs)
    info = RobotExecution(DistractorActions(masks, row) +
                          RearrangeActions(masks, scene_masks, row, col, BOUNDS))
    if not info['success']:
        # a pick held nothing: look again before restoring anything
        SaveFailureImage()
    now_objs, now_masks = ImageCrop(GetObsImage(obs), SAM(GetObsImage(obs)))
    back = []
    for i in row:
        back.append(PickPlace(Pixel2Loc(CLIPRetrieval(now_objs, objs[i]), now_masks),
                              Pixel2Loc(i, masks), BOUNDS))
    return RobotExecution(back)
