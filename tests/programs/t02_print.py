# task: scene_understanding
import numpy as np

scene = templates['scene']
scene_objs, _ = ImageCrop(scene, SAM(scene))
idx = CLIPRetrieval(scene_objs, "<<dragged_texture>> object")
image = GetObsImage(obs)
masks = SAM(image)
objs, masks = ImageCrop(image, masks)
dragged = CLIPRetrieval(objs, scene_objs[idx])
base = CLIPRetrieval(objs, "<<base_texture>> object", pre_obj1=dragged)
print(f"moving object {dragged} into object {base} of {len(objs)}")
print(RobotExecution(PickPlace(Pixel2Loc(dragged, masks), Pixel2Loc(base, masks), BOUNDS)))
