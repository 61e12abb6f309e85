# task: follow_order
import math

def main():
    prev = templates['frame_0']
    prev_objs, prev_masks = ImageCrop(prev, SAM(prev))
    for name in ['frame_1', 'frame_2']:
        frame = templates[name]
        objs, masks = ImageCrop(frame, SAM(frame))
        row, col = get_objs_match(prev_objs, objs)
        best, move = 0.0, None
        for i, j in zip(row, col):
            p, q = Pixel2Loc(i, prev_masks), Pixel2Loc(j, masks)
            d = math.hypot(p.x - q.x, p.y - q.y)
            if d > best:
                best, move = d, PickPlace(p, q, BOUNDS)
        info = RobotExecution(move)
        if not info['success']:
            SaveFailureImage()
        prev_objs, prev_masks = objs, masks
    return info
