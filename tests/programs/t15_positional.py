# task: same_shape
def main():
    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    base = CLIPRetrieval(objs, templates['base_obj'])
    profile = CLIPClassify(objs, 'profile')
    goal = Pixel2Loc(base, masks)
    for i in range(len(objs)):
        if i != base and profile[i] == profile[base]:
            RobotExecution(PickPlace(Pixel2Loc(i, masks), goal, BOUNDS))
