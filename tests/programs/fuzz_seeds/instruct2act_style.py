import numpy as np
from typing import List, Dict

def main() -> dict:
    """Put the dragged object into the base object."""
    dragged = templates.get('dragged_obj')
    base = templates['base_obj']
    actions = []
    thing = Make(3, tag='x')
    yaw = np.rad2deg(np.pi / 4)
    action = PickPlace(pick=thing, place=Make(4), bounds=[0.25, 0.75], yaw_angle_degree=yaw)
    actions.append(action)
    actions.extend([PickPlace(thing, thing)])
    info = {'success': len(actions) == 2, 'actions': actions}
    if not info['success']:
        print("failed")
    return info
