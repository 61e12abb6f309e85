# task: rearrange
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    scene_objs, scene_masks = ImageCrop(templates['scene'], SAM(templates['scene']))
    row, col = get_objs_match(objs, scene_objs)
    plan = {r: c for r, c in zip(row, col)}
    actions = DistractorActions(masks, list(plan.keys()))
    for r, c in plan.items():
        actions.append(PickPlace(pick=Pixel2Loc(r, masks), place=Pixel2Loc(c, scene_masks),
                                 bounds=BOUNDS))
    return RobotExecution(actions)
