# task: pick_in_order_then_restore
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    dragged_obj = CLIPRetrieval(objs, templates.get('dragged_obj'))
    base_1 = CLIPRetrieval(objs, templates.get('base_obj_1'), pre_obj1=dragged_obj)
    base_2 = CLIPRetrieval(objs, templates.get('base_obj_2'), pre_obj1=dragged_obj, pre_obj2=base_1)
    route = [dragged_obj, base_1, base_2, dragged_obj]
    actions = []
    for a, b in zip(route[:-1], route[1:]):
        actions.append(PickPlace(pick=Pixel2Loc(a, masks), place=Pixel2Loc(b, masks), bounds=BOUNDS))
    info = RobotExecution(actions)
    if not info['success']:
        SaveFailureImage()
        print("failed after", info['steps'], "steps")
    return info
