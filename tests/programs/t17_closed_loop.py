# task: pick_in_order_then_restore
def look():
    image = GetObsImage(obs)
    return ImageCrop(image, SAM(image))

def main():
    objs, masks = look()
    dragged = CLIPRetrieval(objs, templates['dragged_obj'])
    home = Pixel2Loc(dragged, masks)
    info = {}
    for name in ['base_obj_1', 'base_obj_2']:
        objs, masks = look()
        obj = CLIPRetrieval(objs, templates['dragged_obj'])
        base = CLIPRetrieval(objs, templates[name], pre_obj1=obj)
        info = RobotExecution(PickPlace(Pixel2Loc(obj, masks), Pixel2Loc(base, masks), BOUNDS))
    objs, masks = look()
    obj = CLIPRetrieval(objs, templates['dragged_obj'])
    return RobotExecution(PickPlace(Pixel2Loc(obj, masks), home, BOUNDS))
