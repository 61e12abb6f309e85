# task: follow_motion
# level: L4
import time

def main():
    dragged = templates['dragged_obj']
    for k in [1, 2]:
        frame = templates['frame_' + str(k)]
        f_objs, f_masks = ImageCrop(frame, SAM(frame))
        goal = Pixel2Loc(CLIPRetrieval(f_objs, dragged), f_masks)
        # look again before each move: the object is wherever the last one left it
        image = GetObsImage(obs)
        objs, masks = ImageCrop(image, SAM(image))
        now = Pixel2Loc(CLIPRetrieval(objs, dragged), masks)
        info = RobotExecution(PickPlace(now, goal, BOUNDS))
        time.sleep(0.5)
    return info
