# task: rearrange
# seeds: 0-4,10,18
# (on seeds 10 and 18 the freest spot for the distractor is where the goal scene puts an object)
def look():
    image = GetObsImage(obs)
    return ImageCrop(image, SAM(image))

def main():
    scene_objs, scene_masks = ImageCrop(templates['scene'], SAM(templates['scene']))
    objs, masks = look()
    row, col = get_objs_match(objs, scene_objs)
    RobotExecution(DistractorActions(masks, row))
    # look again: the distractors have moved
    objs, masks = look()
    row, col = get_objs_match(objs, scene_objs)
    return RobotExecution(RearrangeActions(masks, scene_masks, row, col, BOUNDS))
