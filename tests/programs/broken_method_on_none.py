# task: rearrange
# expect: line 12: AttributeError: 'NoneType' object has no attribute 'extend'
def plan(masks, row):
    actions = DistractorActions(masks, row)

def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    scene_objs, scene_masks = ImageCrop(templates['scene'], SAM(templates['scene']))
    row, col = get_objs_match(objs, scene_objs)
    actions = plan(masks, row)
    actions.extend(RearrangeActions(masks, scene_masks, row, col, BOUNDS))
    return RobotExecution(actions)
