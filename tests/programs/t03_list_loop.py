# task: rotate
def main():
    """Rotate the {dragged_obj} <<angle>> degrees."""
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    obj = CLIPRetrieval(objs, templates['dragged_obj'])
    actions = []
    actions.append(PickPlace(Pixel2Loc(obj, masks), Pixel2Loc(obj, masks), BOUNDS,
                             yaw_angle_degree=float("<<angle>>")))
    results = [RobotExecution(a) for a in actions]
    info = results[-1]
    if not info["success"]:
        SaveFailureImage()
    return info
