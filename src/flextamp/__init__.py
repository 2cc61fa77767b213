"""flextamp: the TAMP client's logic (configuration, plan binding, actions, task file)."""
