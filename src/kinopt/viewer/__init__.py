"""The live 3-D viewer in the browser (``kinopt view``): :class:`Viewer`."""

from kinopt.viewer.server import Viewer

__all__ = ["Viewer"]
