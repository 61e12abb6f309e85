# task: rearrange
def main() -> dict:
    """Rearrange to this {scene}."""
    image_obs = GetObsImage(obs)
    masks = SAM(image_obs)
    objs, masks = ImageCrop(image_obs, masks)
    scene = templates['scene']
    scene_masks = SAM(scene)
    scene_objs, scene_masks = ImageCrop(scene, scene_masks)
    row, col = get_objs_match(objs, scene_objs)
    actions = DistractorActions(mask_obs=masks, obj_list=row)
    actions.extend(RearrangeActions(pick_masks=masks, place_masks=scene_masks, pick_ind=row,
                                    place_ind=col, bounds=BOUNDS))
    return RobotExecution(action=actions)
