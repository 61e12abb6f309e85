# task: scene_understanding
def main():
    image_obs = GetObsImage(obs)
    obs_masks = SAM(image_obs)
    obs_objs, obs_masks = ImageCrop(image_obs, obs_masks)
    scene_image = templates.get('scene')
    s_objs, s_masks = ImageCrop(scene_image, SAM(scene_image))
    target = CLIPRetrieval(s_objs, '<<dragged_texture>>')
    dragged = CLIPRetrieval(obs_objs, s_objs[target])
    base = CLIPRetrieval(obs_objs, '<<base_texture>>', dragged)
    pick, place = Pixel2Loc(dragged, obs_masks), Pixel2Loc(base, obs_masks)
    info = RobotExecution(PickPlace(pick, place, BOUNDS))
    if not info['success']:
        SaveFailureImage()
    return info
