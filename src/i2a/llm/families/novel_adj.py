def <<function>>() -> dict:
    """<<instruction>>"""
    # what the word means: each example pair differs in height (seen by the front camera) or
    # in lightness (seen from above); each pair's difference counts as a share of its sum
    taller = 0.0
    lighter = 0.0
    for having, lacking in <<demos>>:
        masks_a = SAM(image=having)
        masks_b = SAM(image=lacking)
        height_a = MaskHeight(obj=0, masks=masks_a)
        height_b = MaskHeight(obj=0, masks=masks_b)
        taller += (height_a - height_b) / (height_a + height_b)
        light_a = sum(MaskColor(mask=masks_a[0]))
        light_b = sum(MaskColor(mask=masks_b[0]))
        lighter += (light_a - light_b) / (light_a + light_b)
    by_height = abs(taller) > abs(lighter)
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    # the base, then the two objects of the dragged object's shape: one has the word's
    # attribute and the other the opposite
    base_obj = CLIPRetrieval(objs=objs, query=<<base_obj>>)
    first = CLIPRetrieval(objs=objs, query=<<dragged_obj>>, pre_obj1=base_obj)
    second = CLIPRetrieval(objs=objs, query=<<dragged_obj>>, pre_obj1=base_obj, pre_obj2=first)
    if by_height:
        first_more = MaskHeight(obj=first, masks=masks) > MaskHeight(obj=second, masks=masks)
        more_has_it = taller > 0
    else:
        first_more = sum(MaskColor(mask=masks[first])) > sum(MaskColor(mask=masks[second]))
        more_has_it = lighter > 0
    first_has_it = first_more == more_has_it
    # with 'less' the object to move is the one without it
    less = <<less>>
    dragged_obj = first if first_has_it != less else second
    # verify() looks at this place again: the object must have left it
    global picked_mask
    picked_mask = masks[dragged_obj]
    pick_loc = Pixel2Loc(obj=dragged_obj, masks=masks)
    place_loc = Pixel2Loc(obj=base_obj, masks=masks)
    action = PickPlace(pick=pick_loc, place=place_loc, bounds=BOUNDS)
    info = RobotExecution(action=action)
    if not info['success']:
        SaveFailureImage()
    return info

def <<verify>>() -> dict:
    """Looks again after acting: has the object to move left its place?"""
    image = GetObsImage(obs)
    masks = SAM(image=image)
    for obj in range(len(masks)):
        if IsInside(obj=obj, base=picked_mask, masks=masks):
            return {'done': False, 'why': 'an object still stands where the object to move stood'}
    return {'done': True, 'why': 'the object to move has left its place'}
