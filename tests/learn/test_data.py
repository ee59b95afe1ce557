"""Training windows, depth downsampling and the normaliser (src/learn/omniumi_learn/data.py)."""
import numpy as np
import pytest

from omniumi_learn import config as C
from omniumi_learn.data import DataError, Normalizer, downsample_depth


class FakeDemos:
    """Two demos of 3 and 4 steps, as Demos lays them out."""
    first = np.array([0, 0, 0, 3, 3, 3, 3])
    last = np.array([2, 2, 2, 6, 6, 6, 6])

    from omniumi_learn.data import Demos as _D
    windows = _D.windows


def test_windows_repeat_the_first_observation_and_the_last_action():
    o, a = FakeDemos().windows([0, 3, 5], obs_horizon=2, pred_horizon=4)
    assert o.tolist() == [[0, 0], [3, 3], [4, 5]]
    assert a.tolist() == [[0, 1, 2, 2], [3, 4, 5, 6], [5, 6, 6, 6]]


def test_windows_never_cross_into_the_next_demo():
    o, a = FakeDemos().windows([2], obs_horizon=3, pred_horizon=3)
    assert a.max() == 2 and o.min() == 0


def test_downsample_averages_valid_pixels_only():
    d = np.zeros((1, 4, 6), np.float32)
    d[0, 0, 0] = 1.0  # one valid pixel in the first 2 x 2 block
    d[0, 2:, 4:] = [[0.5, 0.7], [0.0, 0.6]]
    out = downsample_depth(d, 2)
    assert out.shape == (1, 2, 3)
    assert out[0, 0, 0] == pytest.approx(1.0)
    assert out[0, 1, 2] == pytest.approx(0.6)
    assert out[0, 0, 1] == 0.0  # no valid pixel: invalid


def test_downsample_refuses_sizes_it_cannot_divide():
    with pytest.raises(DataError, match="not divisible"):
        downsample_depth(np.zeros((5, 7)), 2)


def test_normalizer_maps_the_training_range_to_minus_one_one_and_back():
    rng = np.random.default_rng(0)
    cfg = C.preset("nested_cup_release", "with")
    act = rng.normal(size=(100, 13)).astype(np.float32)
    act[:, 0] = 0.25  # a constant channel
    low = rng.normal(size=(100, 5)).astype(np.float32)
    n = Normalizer.fit(low, act, cfg)
    y = n.encode("action", act)
    assert y[:, 1:].min() == pytest.approx(-1, abs=1e-5) and y[:, 1:].max() == pytest.approx(1, abs=1e-5)
    assert np.allclose(n.decode("action", y), act, atol=1e-5)
    # a constant channel decodes to within MIN_SPAN / 2 of its constant whatever the model says
    extreme = np.ones((1, 13), np.float32)
    assert abs(n.decode("action", extreme)[0, 0] - 0.25) <= Normalizer.MIN_SPAN / 2 + 1e-9
    again = Normalizer(__import__("json").loads(n.dumps()))
    assert np.array_equal(again.encode("lowdim", low), n.encode("lowdim", low))
