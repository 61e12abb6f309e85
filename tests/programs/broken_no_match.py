# task: visual_manipulation
# expect: line 6: ValueError: no object on the table looks like 'purple elephant'
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    target = CLIPRetrieval(objs, "the purple elephant")
    return target
