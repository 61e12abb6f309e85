# task: pick_in_order_then_restore
# seeds: 0-4,6,24
# (on seeds 6 and 24 the letter A's hole and the V's notch show the container below: a grasp
# there would touch the container)
def main() -> dict:
    """Put {dragged_obj} into {base_obj_1} then {base_obj_2}. Finally restore it into its
    original container."""
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    dragged = CLIPRetrieval(objs, templates['dragged_obj'])
    first = CLIPRetrieval(objs, templates['base_obj_1'], pre_obj1=dragged)
    second = CLIPRetrieval(objs, templates['base_obj_2'], pre_obj1=dragged, pre_obj2=first)
    start = Pixel2Loc(dragged, masks)
    loc1 = Pixel2Loc(first, masks)
    loc2 = Pixel2Loc(second, masks)
    actions = [PickPlace(start, loc1, BOUNDS), PickPlace(loc1, loc2, BOUNDS),
               PickPlace(loc2, start, BOUNDS)]
    return RobotExecution(actions)
