"""granmovie: exact event-driven simulations of 2D granular gases, their run
files and their pictures, from Python (docs/python.md).

    import granmovie as gm
    sc = gm.Scene.load("assets/scenes/paper/r0.95_T1.toml", set=["run.duration=1"])
    sim = gm.Simulation(sc)
    sim.run(until=0.5)
    fr = sim.frame()            # fr.position (N, 2), fr.velocity, fr.species, fr.radius
    img = gm.render(fr)         # uint8 (H, W, 3), as granmovie render draws it
"""
import functools as _functools
import os as _os
import tempfile as _tempfile

import numpy as _np

from . import _granmovie
from ._granmovie import (  # noqa: F401  (the names of the package)
    __version__,
    CollapseError,
    Comparison,
    Frame,
    FrameList,
    Movie,
    Profiles,
    RunFile,
    Scene,
    Series,
    Simulation,
    compare_images,
    write_png,
)

__all__ = [
    "__version__", "CollapseError", "Comparison", "Frame", "FrameList", "Movie", "Profiles", "RunFile", "Scene",
    "Series", "Simulation", "compare_images", "difference_image", "png_bytes", "read_png", "render", "write_png",
    "Image",
]


class Image(_np.ndarray):
    """A picture: a NumPy uint8 array (height, width, 3), rows from the top,
    that Jupyter shows as itself. What render and read_png return (a view,
    not a copy); any array of that shape may be used where an image is."""

    def _repr_png_(self):
        return png_bytes(self) if self.ndim == 3 and self.dtype == _np.uint8 else None


def _as_image(function):
    @_functools.wraps(function)
    def wrapper(*args, **kwargs):
        return function(*args, **kwargs).view(Image)
    return wrapper


render = _as_image(_granmovie.render)
read_png = _as_image(_granmovie.read_png)
difference_image = _as_image(_granmovie.difference_image)
RunFile.render = _as_image(RunFile.render)


def png_bytes(image):
    """An image (uint8 (H, W, 3)) as the bytes of a PNG file."""
    with _tempfile.TemporaryDirectory(prefix="granmovie-") as folder:
        path = _os.path.join(folder, "image.png")
        write_png(image, path)
        with open(path, "rb") as f:
            return f.read()


# Jupyter shows these as pictures: a frame in its scene's look, a run file
# by its last frame. (A NumPy image is shown by the notebook's own means,
# e.g. IPython.display.Image(gm.png_bytes(img)).)
def _frame_png(self):
    return png_bytes(render(self)) if self.scene is not None else None


def _run_png(self):
    return png_bytes(self.render(-1)) if len(self.frames) else None


def _comparison_dict(self):
    """The numbers as a dict: same_size, rms, max_difference, bad_pixels."""
    return {key: self[key] for key in ("same_size", "rms", "max_difference", "bad_pixels")}


Comparison.as_dict = _comparison_dict


Frame._repr_png_ = _frame_png
RunFile._repr_png_ = _run_png
