"""The blocks domain's two other actions, planned as the built-in handlers plan a Pick and a Place:
unstack takes a block from the block under it, stack puts it on another (its <Support object>).
Loaded by `tamp_client.py --actions demo/arm_table/actions.py` (flextamp.actions.load)."""
from flextamp.actions import register
from flextamp.actions.pick import Pick
from flextamp.actions.place import Place

register("unstack", Pick)
register("stack", Place)
