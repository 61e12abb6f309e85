# task: follow_order
# seeds: 0-5
# floor: 5
# (seed 1 stacks a letter A on another: the segmenter fills the top one's hole with the lower
# one seen through it, and the grasp lands in the hole; docs/benchmark.md)
def main() -> dict:
    """Stack objects in this order {frame_0} {frame_1} {frame_2}."""
    frames = [templates['frame_0'], templates['frame_1'], templates['frame_2']]
    seen = []
    for frame in frames:
        masks = SAM(image=frame)
        objs, masks = ImageCrop(image=frame, masks=masks)
        seen.append((objs, masks, CLIPClassify(objs=objs, attribute='texture')))
    actions = []
    for k in range(1, len(seen)):
        before_objs, before_masks, before_textures = seen[k - 1]
        after_objs, after_masks, after_textures = seen[k]
        row, col = get_objs_match(objs_list1=before_objs, objs_list2=after_objs)
        # the one object that changed place between the two frames is this move; a pair of
        # two textures is an object the move covered matched with one it uncovered
        shifts = []
        for i, j in zip(row, col):
            if before_textures[i] != after_textures[j]:
                continue
            a = Pixel2Loc(obj=i, masks=before_masks)
            b = Pixel2Loc(obj=j, masks=after_masks)
            shifts.append((abs(a.x - b.x) + abs(a.y - b.y), a, b))
        shift, pick, place = max(shifts, key=lambda s: s[0])
        actions.append(PickPlace(pick=pick, place=place, bounds=BOUNDS))
    return RobotExecution(action=actions)
