"""Whether the symbolic initial state agrees with the geometric one. An atom of the PDDL problem's
initial state that relates an object of <Initial> to a region of the configuration, such as
(in redcan countera), says where the object stands; the configuration says where each region is:
the robot's base at the region's configuration (a Pick's or Place's <Regioncontrols>, a Move's
<Conf>). An object nearer the base at another region than at its own disagrees, and every such
object is named, before any motion is planned (the red can moved to counter B while the problem
keeps it at counter A would otherwise cost IK timeouts, then "problem proven unsolvable")."""
import math
from typing import Dict, List, Tuple

from flextamp.config import Config
from flextamp.errors import ConfigError, MotionError

ROLES = ("region", "region_from", "region_to")   # the attributes that name regions (Pick and Place; Move)


def region_bases(config: Config, motion) -> Dict[str, Tuple[List[float], str]]:
    """Region (upper case) -> (the robot's base x y at it, the element that says so), first one wins."""
    bases = {}

    def base(region, controls, action):
        if region and controls is not None and region not in bases:
            try:
                motion.use_controls(action.control_file)
                motion.place_robots(controls)
                bases[region] = (motion.robot_pose(action.robot)[:2], action.where(config.file))
            except MotionError as e:
                raise ConfigError(f"{action.where(config.file)}: {e}")

    for a in config.actions:
        base(a.attributes.get(ROLES[0]), a.region_controls, a)
    for a in config.actions:
        for role, controls in zip(ROLES[1:], a.confs if len(a.confs) == 2 else ()):
            base(a.attributes.get(role), controls, a)
    return bases


def check_initial_state(config: Config, motion, initial_atoms: List[List[str]]):
    """ConfigError naming every object of <Initial> that an atom places at a region whose base is
    farther from it than the base at another region."""
    objects = {o.name.upper(): o for o in config.objects}
    regions = {a.attributes.get(role) for a in config.actions for role in ROLES}
    placing = [a for a in initial_atoms if len(a) == 3 and a[1].upper() in objects and a[2].upper() in regions]
    bases = region_bases(config, motion) if placing else {}
    wrong = []
    for atom in placing:
        o, region = objects[atom[1].upper()], atom[2].upper()
        if region not in bases:
            continue
        away = {r: math.dist(o.pose[:2], xy) for r, (xy, _) in bases.items()}
        nearest = min(away, key=away.get)
        if away[nearest] < away[region]:   # two regions with one base: either will do
            x, y, z = o.pose[:3]
            wrong.append(f'{config.file}:{o.line}: <Object name="{o.name}"> stands at ({x:g}, {y:g}, {z:g}), {away[nearest]:.2f} m '
                         f"from the robot's base at {nearest} ({bases[nearest][1]}) and {away[region]:.2f} m from it at {region}, "
                         f"where the PDDL problem's ({' '.join(atom)}) puts it")
    if wrong:
        raise ConfigError(f"the initial state of {config.file} disagrees with the PDDL problem {config.problem}:\n  " + "\n  ".join(wrong))
