# task: pick_in_order_then_restore
from typing import List

def locate(objs, masks, name: str, taken: List[int]):
    index = CLIPRetrieval(objs, templates[name], *taken)
    return index, Pixel2Loc(index, masks)

def main() -> dict:
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    d, home = locate(objs, masks, 'dragged_obj', [])
    b1, loc1 = locate(objs, masks, 'base_obj_1', [d])
    b2, loc2 = locate(objs, masks, 'base_obj_2', [d, b1])
    return RobotExecution([PickPlace(home, loc1, BOUNDS), PickPlace(loc1, loc2, BOUNDS),
                           PickPlace(loc2, home, BOUNDS)])
