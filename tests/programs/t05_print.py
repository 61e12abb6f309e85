# task: rearrange_then_restore
import time

image = GetObsImage(obs)
masks = SAM(image)
objs, masks = ImageCrop(image, masks)
scene_objs, scene_masks = ImageCrop(templates.get('scene'), SAM(templates.get('scene')))
row, col = get_objs_match(objs, scene_objs)
first = RobotExecution(DistractorActions(masks, row) + RearrangeActions(masks, scene_masks, row, col, BOUNDS))
print("rearranged:", first)
time.sleep(1)
after = GetObsImage(obs)
after_objs, after_masks = ImageCrop(after, SAM(after))
restore = []
for i in row:
    restore.append(PickPlace(Pixel2Loc(CLIPRetrieval(after_objs, objs[i]), after_masks), Pixel2Loc(i, masks), BOUNDS))
final = RobotExecution(restore)
if not final['success']:
    SaveFailureImage()
print("restored:", final)
