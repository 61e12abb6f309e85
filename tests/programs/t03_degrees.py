# task: rotate
def main() -> dict:
    """Rotate the {dragged_obj} <<angle>> degrees."""
    image_obs = GetObsImage(obs)
    masks = SAM(image_obs)
    objs, masks = ImageCrop(image_obs, masks)
    dragged_obj = CLIPRetrieval(objs, templates['dragged_obj'])
    loc = Pixel2Loc(dragged_obj, masks)
    action = PickPlace(pick=loc, place=loc, bounds=BOUNDS, yaw_angle_degree=<<angle>>)
    return RobotExecution(action=action)
