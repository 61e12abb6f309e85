# task: rearrange_then_restore
def crops(image):
    return ImageCrop(image, SAM(image))

def main():
    start_objs, start_masks = crops(GetObsImage(obs))
    scene_objs, scene_masks = crops(templates['scene'])
    row, col = get_objs_match(start_objs, scene_objs)
    RobotExecution(DistractorActions(start_masks, row) +
                   RearrangeActions(start_masks, scene_masks, row, col, BOUNDS))
    moved = [start_objs[i] for i in row]
    now_objs, now_masks = crops(GetObsImage(obs))
    r2, c2 = get_objs_match(now_objs, moved)
    back = [row[c] for c in c2]
    return RobotExecution(RearrangeActions(now_masks, start_masks, r2, back, BOUNDS))
