"""vakhum: the VAKHUM lower-limb database toolkit, from Python.

The same C++ library as the `vakhum` command, with numpy arrays: PGD
kinematics (guide chapter VI), bone surfaces (III), CT datasets (II),
landmarks and anatomical frames (VII), the skeleton (V), FE meshes (IV)
and the repository catalog (I). Millimetres everywhere, degrees where the
guide's files have degrees; each docstring names its equation or chapter.
A walk through every chapter: docs/python.md.
"""

from ._vakhum import *  # noqa: F401,F403
from ._vakhum import __doc__ as _module_doc  # noqa: F401

__version__ = "0.1.0"
