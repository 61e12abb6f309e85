# task: rearrange_then_restore
def main() -> dict:
    """Rearrange objects to this setup {scene} and then restore."""
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    scene = templates['scene']
    scene_objs, scene_masks = ImageCrop(scene, SAM(scene))
    row, col = get_objs_match(objs, scene_objs)
    actions = DistractorActions(masks, row)
    actions += RearrangeActions(masks, scene_masks, row, col, BOUNDS)
    RobotExecution(actions)
    # restore: each moved object goes back to where it was at the start
    now = GetObsImage(obs)
    now_objs, now_masks = ImageCrop(now, SAM(now))
    restore = []
    for i in row:
        j = CLIPRetrieval(now_objs, objs[i])
        restore.append(PickPlace(Pixel2Loc(j, now_masks), Pixel2Loc(i, masks), BOUNDS))
    return RobotExecution(restore)
