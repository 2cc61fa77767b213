"""flextamp: the TAMP client's logic (configuration, plan binding, actions, task file)."""
__path__ = __import__("pkgutil").extend_path(__path__, __name__)  # the generated flextamp.srv lives in install/
