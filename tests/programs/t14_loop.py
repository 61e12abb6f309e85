# task: same_texture
# level: L4
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    base = CLIPRetrieval(objs, templates.get('base_obj'))
    looks = CLIPClassify(objs, 'texture')
    target = Pixel2Loc(base, masks)
    moved = 0
    for i, look in enumerate(looks):
        if i == base or look != looks[base]:
            continue
        info = RobotExecution(PickPlace(Pixel2Loc(i, masks), target, BOUNDS))
        if not info['success']:
            SaveFailureImage()
        moved += 1
    print('moved', moved, 'objects')
    return info
