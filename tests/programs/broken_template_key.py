# task: visual_manipulation
# expect: line 5: KeyError: 'dragged'
image = GetObsImage(obs)
objs, masks = ImageCrop(image, SAM(image))
dragged = CLIPRetrieval(objs, templates['dragged'])
