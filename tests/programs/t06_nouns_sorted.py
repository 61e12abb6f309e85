# task: novel_adj_and_noun
# level: L4
# seeds: 1,2,4,5,6
# 08's instruction: the nouns name the images, the examples show the adjective. The two objects
# of the dax's shape are sorted by lightness, and the examples say which end is <<novel_adj>>.
def main():
    """This is a <<novel_name_dragged_obj>> {dragged_obj}. This is a <<novel_name_base_obj>> {base_obj}. Put the <<adv>><<novel_adj>> <<novel_name_dragged_obj>> into the <<novel_name_base_obj>>."""
    def light(image, mask):
        return sum(MaskColor(mask=mask))

    darker_first = 0
    for k in [1, 2, 3]:
        a = templates['demo_blicker_obj_%d' % k]
        b = templates['demo_less_blicker_obj_%d' % k]
        if light(a, SAM(a)[0]) < light(b, SAM(b)[0]):
            darker_first += 1
    # the word is 'darker' when the examples' first objects are darker
    darker = darker_first >= 2

    image = GetObsImage(obs)
    masks = SAM(image)
    objs, masks = ImageCrop(image, masks)
    blicket = CLIPRetrieval(objs, templates['base_obj'])
    first = CLIPRetrieval(objs, templates['dragged_obj'], pre_obj1=blicket)
    second = CLIPRetrieval(objs, templates['dragged_obj'], pre_obj1=blicket, pre_obj2=first)
    by_lightness = sorted([first, second], key=lambda i: light(image, masks[i]))
    # by_lightness[0] is the darker dax
    has_word = by_lightness[0] if darker else by_lightness[1]
    lacks_word = by_lightness[1] if darker else by_lightness[0]
    dax = lacks_word if '<<adv>>' == 'less ' else has_word
    loc = Pixel2Loc(dax, masks)
    info = RobotExecution(PickPlace(loc, Pixel2Loc(blicket, masks), BOUNDS))
    if not info['success']:
        SaveFailureImage()
    return info
