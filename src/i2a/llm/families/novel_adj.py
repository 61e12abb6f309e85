def <<function>>() -> dict:
    """<<instruction>>"""
    # what the word means: the examples differ in lightness, or (in height) not from above
    lighter = 0.0
    for having, lacking in <<demos>>:
        light_a = sum(MaskColor(mask=SAM(image=having)[0]))
        light_b = sum(MaskColor(mask=SAM(image=lacking)[0]))
        lighter += (light_a - light_b) / (light_a + light_b)
    image = GetObsImage(obs)
    masks = SAM(image=image)
    objs, masks = ImageCrop(image=image, masks=masks)
    # the base, then the two objects of the dragged object's shape: one has the word's
    # attribute and the other the opposite
    base_obj = CLIPRetrieval(objs=objs, query=<<base_obj>>)
    first = CLIPRetrieval(objs=objs, query=<<dragged_obj>>, pre_obj1=base_obj)
    second = CLIPRetrieval(objs=objs, query=<<dragged_obj>>, pre_obj1=base_obj, pre_obj2=first)
    light_first = sum(MaskColor(mask=masks[first]))
    light_second = sum(MaskColor(mask=masks[second]))
    first_has_it = (light_first > light_second) == (lighter > 0)
    # with 'less' the object to move is the one without it
    less = <<less>>
    dragged_obj = first if first_has_it != less else second
    pick_loc = Pixel2Loc(obj=dragged_obj, masks=masks)
    place_loc = Pixel2Loc(obj=base_obj, masks=masks)
    action = PickPlace(pick=pick_loc, place=place_loc, bounds=BOUNDS)
    info = RobotExecution(action=action)
    if not info['success']:
        SaveFailureImage()
    return info
