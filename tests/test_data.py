"""cvlib.data: every listed image loads offline, names are complete, unknown names help."""
import socket

import numpy as np
import pytest

import cvlib
from cvlib import data


@pytest.fixture
def no_network(monkeypatch):
    """Any attempt to open a connection fails, so a loader that downloads is caught."""
    def refuse(*args, **kwargs):
        raise OSError("network access is blocked in this test")
    monkeypatch.setattr(socket, "create_connection", refuse)
    monkeypatch.setattr(socket.socket, "connect", refuse)


@pytest.mark.parametrize("name", data.BUNDLED)
def test_bundled_images_load_without_network(name, no_network):
    img = data.load(name)
    arrays = img if isinstance(img, tuple) else (img,)
    for a in arrays:
        assert isinstance(a, np.ndarray) and a.size > 0


def test_attribute_access_and_names():
    assert np.array_equal(cvlib.data.camera(), data.load("camera"))
    names = data.names()
    assert names == sorted(names)
    assert set(data.BUNDLED) <= set(names)


def test_binary_blobs_is_seeded():
    assert np.array_equal(data.binary_blobs(), data.binary_blobs())


def test_unknown_name_lists_available_and_suggests():
    with pytest.raises(ValueError, match="did you mean 'coins'") as info:
        data.load("coinz")
    assert "Available: " in str(info.value) and "astronaut" in str(info.value)
    assert not hasattr(data, "no_such_image")  # hasattr sees an AttributeError
    with pytest.raises(TypeError, match="`name` must be a string"):
        data.load(3)


def test_every_synthetic_generator_is_deterministic_and_documented():
    for name, gen in data.generators().items():
        assert gen.__doc__ and "Fig" in gen.__doc__, f"{name} must say which figure it serves"
        a, b = gen(), gen()
        flat = lambda r: [np.asarray(x) for x in (r.values() if isinstance(r, dict) else
                                                  (r if isinstance(r, tuple) else (r,)))
                          if isinstance(x, np.ndarray)]
        for x, y in zip(flat(a), flat(b)):
            assert np.array_equal(x, y), f"{name} is not deterministic"


def test_describe():
    assert "bundled with scikit-image" in data.describe("moon")
    with pytest.raises(ValueError):
        data.describe("nope")
