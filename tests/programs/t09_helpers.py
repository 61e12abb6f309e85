# task: twist
def demo_turn(k):
    """Degrees the object of example k turned, clockwise."""
    before = templates.get('before_twist_' + str(k))
    after = templates.get('after_twist_' + str(k))
    return MaskRotation(SAM(before)[0], SAM(after)[0])

def main():
    turns = [demo_turn(k) for k in range(1, 4)]
    print('turns:', turns)
    angle = sorted(turns)[1]  # the median: one odd example cannot mislead it
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    textures = CLIPClassify(objs, 'texture')
    wanted = textures[CLIPRetrieval(objs, 'the <<twist_obj_texture>> objects')]
    for i in range(len(objs)):
        if textures[i] == wanted:
            here = Pixel2Loc(i, masks)
            RobotExecution(PickPlace(here, here, BOUNDS, angle))
