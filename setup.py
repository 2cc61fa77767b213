from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(packages=["flextamp", "flextamp.actions", "flextamp.bench"], package_dir={"": "src"}, package_data={"flextamp": ["tamp_config.rng", "task_file.rng"]}))
