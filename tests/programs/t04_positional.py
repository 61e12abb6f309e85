# task: rearrange
def main():
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    scene_objs, scene_masks = ImageCrop(templates['scene'], SAM(templates['scene']))
    row, col = get_objs_match(objs, scene_objs)
    actions = DistractorActions(masks, row) + RearrangeActions(masks, scene_masks, row, col, BOUNDS)
    return RobotExecution(actions)
