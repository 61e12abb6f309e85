# task: manipulate_old_neighbor
# modality: text
import numpy as np

def neighbour_of(masks, start, skip, direction):
    """Index of the nearest object one step `direction` of `start`."""
    unit = {'north': np.array([-1, 0]), 'south': np.array([1, 0]),
            'west': np.array([0, -1]), 'east': np.array([0, 1])}[direction]
    found, nearest = None, 1e9
    for i in range(len(masks)):
        if i in skip:
            continue
        loc = Pixel2Loc(i, masks)
        offset = np.array([loc.x - start.x, loc.y - start.y])
        along = float(np.sum(offset * unit))
        distance = float(np.linalg.norm(offset))
        if along > 0.05 and np.linalg.norm(offset - along * unit) < along and distance < nearest:
            found, nearest = i, distance
    return found

def main():
    """First put the <<dragged_obj>> into the <<base_obj>> then put the object that was previously at its <<direction>> into the same <<base_obj>>."""
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    base = CLIPRetrieval(objs, 'the <<base_obj>>')
    first = CLIPRetrieval(objs, 'the <<dragged_obj>>', pre_obj1=base)
    start = Pixel2Loc(first, masks)
    second = neighbour_of(masks, start, [base, first], '<<direction>>')
    place = Pixel2Loc(base, masks)
    RobotExecution(PickPlace(start, place, BOUNDS))
    return RobotExecution(PickPlace(Pixel2Loc(second, masks), place, BOUNDS))
