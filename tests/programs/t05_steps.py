# task: rearrange_then_restore
def main():
    """Rearrange objects to this setup {scene} and then restore."""
    objs, masks = ImageCrop(GetObsImage(obs), SAM(GetObsImage(obs)))
    s_objs, s_masks = ImageCrop(templates['scene'], SAM(templates['scene']))
    row, col = get_objs_match(objs, s_objs)
    plan = DistractorActions(masks, row)
    plan.extend(RearrangeActions(masks, s_masks, row, col, BOUNDS))
    steps = 0
    for a in plan:
        steps = RobotExecution(a)['steps']
    now_objs, now_masks = ImageCrop(GetObsImage(obs), SAM(GetObsImage(obs)))
    r2, c2 = get_objs_match(now_objs, [objs[i] for i in row])
    info = RobotExecution(RearrangeActions(now_masks, masks, r2, [row[c] for c in c2], BOUNDS))
    assert info['steps'] > steps
    return info
