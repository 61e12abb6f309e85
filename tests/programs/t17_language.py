# task: pick_in_order_then_restore
# modality: text
def main():
    """Put the <<dragged_obj>> into the <<base_obj_1>> then the <<base_obj_2>>."""
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    d = CLIPRetrieval(objs, "<<dragged_obj>>")
    b1 = CLIPRetrieval(objs, "<<base_obj_1>>", pre_obj1=d)
    b2 = CLIPRetrieval(objs, "<<base_obj_2>>", pre_obj1=d, pre_obj2=b1)
    home, l1, l2 = Pixel2Loc(d, masks), Pixel2Loc(b1, masks), Pixel2Loc(b2, masks)
    return RobotExecution([PickPlace(home, l1, BOUNDS), PickPlace(l1, l2, BOUNDS),
                           PickPlace(l2, home, BOUNDS)])
