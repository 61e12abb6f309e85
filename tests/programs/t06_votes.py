# task: novel_adj
# seeds: 0-9
# A program that votes: in each example pair the first object is <<novel_adj>>. It measures each
# pair by height (in the front views) and by lightness (from above); the measure on which the
# pairs differ more is what the word is about, and the pairs' votes say which end of it.


def lightness(masks, k):
    r, g, b = MaskColor(mask=masks[k])
    return (r + g + b) / 3


def height(masks, k):
    return MaskHeight(obj=k, masks=masks)


def main():
    """Put the <<adv>><<novel_adj>> {dragged_obj} into the {base_obj}."""
    best = None
    for measure in [height, lightness]:
        votes = 0
        spread = 0.0
        for k in range(1, 4):
            having = SAM(image=templates['demo_blicker_obj_' + str(k)])
            lacking = SAM(image=templates['demo_less_blicker_obj_' + str(k)])
            a, b = measure(having, 0), measure(lacking, 0)
            votes += 1 if a > b else -1
            spread += abs(a - b) / (a + b)
        if best is None or spread > best[0]:
            best = (spread, measure, votes > 0)
    spread, measure, more_is_word = best
    less = '<<adv>>' == 'less '
    want_more = more_is_word != less

    image = GetObsImage(obs)
    objs, masks = ImageCrop(image=image, masks=SAM(image=image))
    base = CLIPRetrieval(objs=objs, query=templates['base_obj'])
    one = CLIPRetrieval(objs, templates['dragged_obj'], pre_obj1=base)
    other = CLIPRetrieval(objs, templates['dragged_obj'], pre_obj1=base, pre_obj2=one)
    one_is_more = measure(masks, one) > measure(masks, other)
    pick = one if one_is_more == want_more else other
    return RobotExecution(PickPlace(Pixel2Loc(pick, masks), Pixel2Loc(base, masks), BOUNDS))
