"""Images for the book: scikit-image's bundled photographs and seeded synthetic scenes.

``cvlib.data.<name>()`` loads an image by name; :func:`names` lists them all. Nothing here
downloads: the photographs are the ones shipped inside the scikit-image wheel (several other
``skimage.data`` loaders fetch files from the network and are deliberately absent), and every
synthetic scene is generated from a seed, so the same call always returns the same array.

Synthetic scenes stand in for the book's lost photographs (the harbour of Fig. 1.1, the CT slice
of Fig. 1.2, ...). Each lives in a module of this package named for what it makes and is
registered with :func:`cvlib.data._registry.synthetic`.

Examples
--------
>>> import cvlib
>>> cvlib.data.camera().shape
(512, 512)
>>> cvlib.data.cammera()
Traceback (most recent call last):
...
cvlib.data.UnknownImageError: unknown image 'cammera'; did you mean 'camera'? Available: ...
"""
from __future__ import annotations

import difflib

from ._registry import generators, synthetic  # noqa: F401

# scikit-image images that ship inside the wheel (checked offline with skimage 0.26.0).
BUNDLED = (
    "astronaut", "binary_blobs", "brick", "camera", "cat", "cell", "checkerboard", "chelsea",
    "clock", "coffee", "coins", "colorwheel", "grass", "gravel", "horse", "hubble_deep_field",
    "immunohistochemistry", "logo", "microaneurysms", "moon", "page", "retina", "rocket",
    "shepp_logan_phantom", "stereo_motorcycle", "text",
)

__all__ = ["names", "load", "describe", "synthetic", "BUNDLED", "UnknownImageError"]


class UnknownImageError(ValueError, AttributeError):
    """An image name that is neither bundled nor synthetic (a ValueError that ``hasattr`` sees)."""


def names() -> list[str]:
    """All image names: bundled photographs and synthetic scenes, sorted.

    Examples
    --------
    >>> "coins" in names()
    True
    """
    return sorted(set(BUNDLED) | set(generators()))


def _bundled(name: str, **kwargs):
    import skimage.data
    if name == "binary_blobs":
        # Seeded by default so that the "same" image is the same every time.
        kwargs.setdefault("rng", 0)
    return getattr(skimage.data, name)(**kwargs)


def load(name: str, **kwargs):
    """Load the image called `name` (keyword arguments go to its generator).

    Parameters
    ----------
    name : str
        One of :func:`names`.

    Returns
    -------
    ndarray or tuple or dict
        What the loader returns: most photographs are uint8 ``(M, N)`` or ``(M, N, 3)`` arrays;
        ``stereo_motorcycle`` is ``(left, right, disparity)``; synthetic scenes document their own
        return values (often a dict holding the image and its ground truth).
    """
    if not isinstance(name, str):
        raise TypeError(f"`name` must be a string, got {name!r}")
    gens = generators()
    if name in gens:
        return gens[name](**kwargs)
    if name in BUNDLED:
        return _bundled(name, **kwargs)
    available = names()
    close = difflib.get_close_matches(name, available, n=1)
    hint = f"; did you mean {close[0]!r}?" if close else ";"
    raise UnknownImageError(f"unknown image {name!r}{hint} Available: {', '.join(available)}")


def describe(name: str) -> str:
    """One line saying where image `name` comes from (source and licence, or its generator)."""
    gens = generators()
    if name in gens:
        doc = (gens[name].__doc__ or "").strip().splitlines()
        return f"{name}: synthetic, {gens[name].__module__}.{name}: {doc[0] if doc else ''}"
    if name in BUNDLED:
        return (f"{name}: skimage.data.{name}, bundled with scikit-image "
                "(see skimage.data's documentation for its source and licence)")
    load(name)  # raises the helpful error
    return ""


def __getattr__(name: str):
    if name.startswith("__"):
        raise AttributeError(name)
    if name in BUNDLED or name in generators():
        return lambda **kwargs: load(name, **kwargs)
    load(name)  # raises UnknownImageError (a ValueError and an AttributeError) listing the names
    raise AttributeError(name)


def __dir__():
    return sorted(set(globals()) | set(names()))
