# task: follow_order
def main() -> dict:
    """Stack objects in this order {frame_0} {frame_1} {frame_2}."""
    frames = [templates['frame_0'], templates['frame_1'], templates['frame_2']]
    seen = []
    for frame in frames:
        masks = SAM(image=frame)
        objs, masks = ImageCrop(image=frame, masks=masks)
        seen.append((objs, masks))
    actions = []
    for k in range(1, len(seen)):
        before_objs, before_masks = seen[k - 1]
        after_objs, after_masks = seen[k]
        row, col = get_objs_match(objs_list1=before_objs, objs_list2=after_objs)
        # the one object that changed place between the two frames is this move
        shifts = []
        for i, j in zip(row, col):
            a = Pixel2Loc(obj=i, masks=before_masks)
            b = Pixel2Loc(obj=j, masks=after_masks)
            shifts.append((abs(a.x - b.x) + abs(a.y - b.y), a, b))
        shift, pick, place = max(shifts, key=lambda s: s[0])
        actions.append(PickPlace(pick=pick, place=place, bounds=BOUNDS))
    return RobotExecution(action=actions)
