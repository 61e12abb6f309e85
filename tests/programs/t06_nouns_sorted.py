# task: novel_adj_and_noun
# level: L4
# seeds: 0-9
# floor: 9
# 08's instruction: the nouns name the images, the examples show the adjective. The two objects
# of the dax's shape are sorted by height when the examples differ in height (front views), else
# by lightness, and the examples say which end is <<novel_adj>>. (Seed 7's base image retrieves
# another object, whatever the program.)
def main():
    """This is a <<novel_name_dragged_obj>> {dragged_obj}. This is a <<novel_name_base_obj>> {base_obj}. Put the <<adv>><<novel_adj>> <<novel_name_dragged_obj>> into the <<novel_name_base_obj>>."""
    def light(masks, i):
        return sum(MaskColor(mask=masks[i]))

    def tall(masks, i):
        return MaskHeight(i, masks)

    # heights of one pair differ by most of their sum; a colour pair's not at all
    a, b = SAM(templates['demo_blicker_obj_1']), SAM(templates['demo_less_blicker_obj_1'])
    by = tall if abs(tall(a, 0) - tall(b, 0)) > 0.3 * (tall(a, 0) + tall(b, 0)) else light
    darker_first = 0
    for k in [1, 2, 3]:
        a = SAM(templates['demo_blicker_obj_%d' % k])
        b = SAM(templates['demo_less_blicker_obj_%d' % k])
        if by(a, 0) < by(b, 0):
            darker_first += 1
    # the word is 'darker' (or 'shorter') when the examples' first objects measure less
    darker = darker_first >= 2

    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    blicket = CLIPRetrieval(objs, templates['base_obj'])
    first = CLIPRetrieval(objs, templates['dragged_obj'], pre_obj1=blicket)
    second = CLIPRetrieval(objs, templates['dragged_obj'], pre_obj1=blicket, pre_obj2=first)
    by_lightness = sorted([first, second], key=lambda i: by(masks, i))
    # by_lightness[0] is the darker (or shorter) dax
    has_word = by_lightness[0] if darker else by_lightness[1]
    lacks_word = by_lightness[1] if darker else by_lightness[0]
    dax = lacks_word if '<<adv>>' == 'less ' else has_word
    loc = Pixel2Loc(dax, masks)
    info = RobotExecution(PickPlace(loc, Pixel2Loc(blicket, masks), BOUNDS))
    if not info['success']:
        SaveFailureImage()
    return info
