# task: follow_order
# seeds: 0-5
# floor: 5
# (seed 1: see t11_loops.py)
import math

def main():
    prev = templates['frame_0']
    prev_objs, prev_masks = ImageCrop(prev, SAM(prev))
    prev_tex = CLIPClassify(prev_objs, 'texture')
    for name in ['frame_1', 'frame_2']:
        frame = templates[name]
        objs, masks = ImageCrop(frame, SAM(frame))
        tex = CLIPClassify(objs, 'texture')
        # the objects differ in texture: the one seen in both frames at two places moved
        best, move = 0.0, None
        for j in range(len(objs)):
            if tex[j] not in prev_tex:
                continue
            p, q = Pixel2Loc(prev_tex.index(tex[j]), prev_masks), Pixel2Loc(j, masks)
            d = math.hypot(p.x - q.x, p.y - q.y)
            if d > best:
                best, move = d, PickPlace(p, q, BOUNDS)
        info = RobotExecution(move)
        if not info['success']:
            SaveFailureImage()
        prev_objs, prev_masks, prev_tex = objs, masks, tex
    return info
