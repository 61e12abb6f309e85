# A program for the web UI's looking-again test (visual_manipulation): main() picks the dragged
# object up and puts it back where it was, so verify(), looking again, finds it outside the base
# and says not done, and the writer is asked again.
def main():
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    loc = Pixel2Loc(CLIPRetrieval(objs, templates['dragged_obj']), masks)
    RobotExecution(PickPlace(loc, loc, BOUNDS))
    return {}


def verify() -> dict:
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    base = CLIPRetrieval(objs, templates['base_obj'])
    dragged = CLIPRetrieval(objs, templates['dragged_obj'], pre_obj1=base)
    if IsInside(obj=dragged, base=base, masks=masks):
        return {'done': True, 'why': 'it lies in the base'}
    return {'done': False, 'why': 'the dragged object is not in the base'}
