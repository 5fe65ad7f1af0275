"""Pulse-echo ultrasound (§2.3.2, Fig. 2.27): echo times, reflection and transmission."""
import numpy as np
import pytest

from cvlib.ranging import ultrasound as us


def test_two_layer_reflection_and_energy_bookkeeping():
    z1, z2 = 1.5, 1.7
    r = us.reflection_coefficients([z1, z2])[0]
    assert np.isclose(r, (z2 - z1) / (z2 + z1))
    t_int = 1 - r ** 2                                  # intensity transmission
    assert np.isclose(r ** 2 + t_int, 1)
    assert np.isclose((1 + r) * (1 - r), t_int)         # amplitude down x amplitude up


def test_echo_times_at_known_interfaces():
    dz, v = 1e-4, 1540.0
    col = np.ones(400)
    col[100:] = 1.3
    col[250:] = 1.1
    t, e = us.pulse_echo(col, dz, v)
    env = np.abs(e)
    peaks = [int(np.argmax(env[:175])), 175 + int(np.argmax(env[175:]))]
    assert peaks == [100, 250]
    assert np.allclose(t[peaks], 2 * np.array([100, 250]) * dz / v)


def test_deeper_echoes_are_weakened_by_transmission_and_attenuation():
    d, a = us.echo_amplitudes([1.0, 2.0, 1.0, 2.0], 1e-3)
    r = 1 / 3
    assert np.allclose(a, [r, -r * (1 - r ** 2), r * (1 - r ** 2) ** 2])
    _, att = us.echo_amplitudes([1.0, 2.0, 1.0, 2.0], 1e-3, alpha=100.0)
    assert np.allclose(att / a, np.exp(-2 * 100 * d))


def test_bmode_is_bright_at_interfaces_and_dark_in_uniform_tissue():
    z = np.ones((120, 8))
    z[60:] = 1.5
    img = us.bmode(z, 1e-4)
    assert img.shape == (120, 8) and np.all(np.argmax(img, axis=0) == 60)
    assert img[20].max() == 0 and img.max() == 1


@pytest.mark.parametrize("call, match", [
    (lambda: us.reflection_coefficients([1.0]), "at least"),
    (lambda: us.reflection_coefficients([1.0, -1.0]), "`impedance` must be > 0"),
    (lambda: us.echo_amplitudes([1.0, 2.0], 0), "`dz` must be > 0"),
    (lambda: us.pulse_echo([1.0, 2.0], 1e-4, fc=1e9), "`fc` must be below"),
    (lambda: us.pulse_echo([1.0, 2.0], 1e-4, bandwidth=0), "`bandwidth` must be in"),
    (lambda: us.bmode(np.ones(5), 1e-4), "`impedance_img` must be 2-D"),
    (lambda: us.bmode(np.ones((4, 4)), 1e-4, log_db=0), "`log_db` must be > 0"),
])
def test_bad_input(call, match):
    with pytest.raises((ValueError, TypeError), match=match):
        call()
