# task: visual_manipulation
from typing import Dict, List

def find(objs: List, name: str, taken=None) -> int:
    """Index of the crop matching the template `name`."""
    return CLIPRetrieval(objs, templates[name], pre_obj1=taken)

def move(index_from: int, index_to: int, masks) -> Dict:
    loc_from = Pixel2Loc(index_from, masks)
    loc_to = Pixel2Loc(index_to, masks)
    return RobotExecution(PickPlace(pick=loc_from, place=loc_to, bounds=BOUNDS))

def main() -> dict:
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    base = find(objs, 'base_obj')
    dragged = find(objs, 'dragged_obj', taken=base)
    return move(dragged, base, masks)
