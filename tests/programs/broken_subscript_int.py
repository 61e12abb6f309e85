# task: visual_manipulation
# expect: line 6: TypeError: 'int' object is not subscriptable
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    first = CLIPRetrieval(objs, templates['base_obj'])[0]
    return first
