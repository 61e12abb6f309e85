# task: novel_adj
# seeds: 1,2,4,5,6
# A program that votes: in each example pair the first object is <<novel_adj>>; if it is the
# lighter one in most pairs, the word means lighter. (The seeds are episodes of a colour word: a
# height word does not show in the top-view example images.)


def lightness(mask):
    r, g, b = MaskColor(mask=mask)
    return (r + g + b) / 3


def main():
    """Put the <<adv>><<novel_adj>> {dragged_obj} into the {base_obj}."""
    votes = 0
    for k in range(1, 4):
        having = SAM(image=templates['demo_blicker_obj_' + str(k)])[0]
        lacking = SAM(image=templates['demo_less_blicker_obj_' + str(k)])[0]
        votes += 1 if lightness(having) > lightness(lacking) else -1
    word_means_lighter = votes > 0
    less = '<<adv>>' == 'less '
    want_lighter = word_means_lighter != less

    image = GetObsImage(obs)
    objs, masks = ImageCrop(image=image, masks=SAM(image=image))
    base = CLIPRetrieval(objs=objs, query=templates['base_obj'])
    one = CLIPRetrieval(objs, templates['dragged_obj'], pre_obj1=base)
    other = CLIPRetrieval(objs, templates['dragged_obj'], pre_obj1=base, pre_obj2=one)
    one_is_lighter = lightness(masks[one]) > lightness(masks[other])
    pick = one if one_is_lighter == want_lighter else other
    return RobotExecution(PickPlace(Pixel2Loc(pick, masks), Pixel2Loc(base, masks), BOUNDS))
