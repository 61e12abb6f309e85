<<imports>>
# what main() saw, for verify() to look again at
seen = {}

def <<function>>() -> dict:
    """<<instruction>>"""
    # SAM returns the mask under each of the user's clicks, in click order
    image = GetObsImage(obs)
    masks = SAM(image=image)
    loc = Pixel2Loc(obj=<<dragged_obj>>, masks=masks)
    seen['before'] = masks[<<dragged_obj>>]
    # a rotation picks and places at the same spot; the angle is clockwise seen from above
    action = PickPlace(pick=loc, place=loc, bounds=BOUNDS, yaw_angle_degree=<<angle>>)
    info = RobotExecution(action=action)
    if not info['success']:
        SaveFailureImage()
    return info

def <<verify>>() -> dict:
    """Looks again after acting: does the object lie turned by the angle asked?"""
    # a rotation keeps the object's place: the click still falls on it
    image = GetObsImage(obs)
    masks = SAM(image=image)
    if IsRotated(mask_before=seen['before'], mask_after=masks[<<dragged_obj>>],
                 yaw_angle_degree=<<angle>>):
        return {'done': True, 'why': 'the object lies turned as asked'}
    return {'done': False, 'why': 'the object does not lie turned as asked'}
