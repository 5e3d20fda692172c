"""The optional C extensions; everything else about the package is in pyproject.toml.

Each extension is optional: if it does not build (no compiler, no Python headers) the
install goes on without it and the package uses its pure-Python path, which stays the
reference that the tests compare the extension with.
"""

from setuptools import Extension, setup

EXTENSIONS = [
    # --- harness.outputs._csvrows: the CSV rows' "%.9g" (harness/outputs/files.py) ---------
    Extension("harness.outputs._csvrows", ["harness/outputs/_csvrows.c"], optional=True),
    # --- end of harness.outputs._csvrows ----------------------------------------------------
]

setup(ext_modules=EXTENSIONS)
