"""The diffusion policy network (src/learn/omniumi_learn/model.py)."""
import pytest
import torch

from omniumi_learn import config as C
from omniumi_learn.model import DiffusionPolicy


@pytest.mark.parametrize("tiny", [True, False])
@pytest.mark.parametrize("variant", ["with", "without"])
def test_shapes_and_deterministic_sampling(tiny, variant):
    cfg = C.preset("bottle_pick_place", variant, tiny=tiny)
    m = DiffusionPolicy(cfg, (48, 64)).eval()
    low = torch.randn(3, cfg["obs_horizon"], m.lowdim)
    img = torch.randn(3, cfg["obs_horizon"], 48, 64)
    out = m.unet(torch.randn(3, cfg["pred_horizon"], 13), torch.tensor([0, 5, 99]),
                 m.condition(low, img))
    assert out.shape == (3, cfg["pred_horizon"], 13)
    a = m.sample(low, img, torch.Generator().manual_seed(4))
    b = m.sample(low, img, torch.Generator().manual_seed(4))
    c = m.sample(low, img, torch.Generator().manual_seed(5))
    assert torch.equal(a, b) and not torch.equal(a, c)
    assert a.abs().max() <= 1.0  # DDIM's x0 is clipped to the normalised range


def test_the_mask_removes_the_signal_from_the_condition():
    w = DiffusionPolicy(C.preset("bottle_pick_place", "with"), (48, 64))
    wo = DiffusionPolicy(C.preset("bottle_pick_place", "without"), (48, 64))
    assert w.lowdim - wo.lowdim == C.LOWDIM_WIDTH["f_int"]


def test_the_condition_changes_the_prediction():
    cfg = C.preset("nested_cup_release", "with", tiny=True)
    torch.manual_seed(0)
    m = DiffusionPolicy(cfg, (48, 64)).eval()
    low = torch.zeros(1, 2, m.lowdim)
    img = torch.zeros(1, 2, 48, 64)
    x, t = torch.zeros(1, 16, 13), torch.tensor([10])
    base = m.unet(x, t, m.condition(low, img))
    low2 = low.clone()
    low2[0, -1, -1] = 1.0  # the last tactile_z value of the latest step
    assert not torch.allclose(base, m.unet(x, t, m.condition(low2, img)))
    img2 = img.clone()
    img2[0, -1, 20, 30] = 1.0
    assert not torch.allclose(base, m.unet(x, t, m.condition(low, img2)))


def test_resolution_table_and_bad_factors(capsys):
    from omniumi_learn.__main__ import main

    assert main(["resolution", "--factors", "10,8", "--steps", "1", "--chunks", "1",
                 "--train-threads", "1"]) == 0
    rows = [r for r in capsys.readouterr().out.splitlines() if r.startswith("| 10 ") or
            r.startswith("| 8 ")]
    assert [r.split("|")[2].strip() for r in rows] == ["32 x 24", "40 x 30"]
    # The encoder's linear head grows with the image: more parameters at the finer size.
    params = [int(r.split("|")[3].replace(",", "")) for r in rows]
    assert params[1] > params[0]
    assert main(["resolution", "--factors", "7"]) == 2  # does not divide 240 x 320
    assert main(["resolution", "--factors", "a,b"]) == 2


def test_the_unet_learns_the_identity_of_the_last_diffusion_step():
    # At the last step the noisy chunk is the noise itself, so predicting the noise is the
    # identity. With the first level's skip unused (Chi et al.'s network) the same 100 steps left
    # 0.56 of the variance; with it, 0.19 (measured when the skip was added).
    from omniumi_learn.model import ConditionalUnet1D

    torch.manual_seed(0)
    u = ConditionalUnet1D(13, 8, [32, 64, 128], 16, 5, 4)
    opt = torch.optim.AdamW(u.parameters(), lr=1e-3)
    g = torch.Generator().manual_seed(0)
    for _ in range(101):
        x = torch.randn(32, 16, 13, generator=g)
        loss = torch.nn.functional.mse_loss(u(x, torch.full((32,), 99), torch.zeros(32, 8)), x)
        opt.zero_grad()
        loss.backward()
        opt.step()
    assert loss.item() < 0.3


@pytest.mark.parametrize("prediction", ["epsilon", "sample"])
def test_the_frozen_graph_samples_what_the_modules_sample(prediction):
    cfg = C.preset("bottle_pick_place", "with", tiny=True, prediction=prediction)
    torch.manual_seed(0)
    m = DiffusionPolicy(cfg, (48, 64)).eval()
    low = torch.randn(1, cfg["obs_horizon"], m.lowdim)
    img = torch.randn(1, cfg["obs_horizon"], 48, 64)
    eager = m.sample(low, img, torch.Generator().manual_seed(3))
    m.freeze_for_inference()
    frozen = m.sample(low, img, torch.Generator().manual_seed(3))
    assert torch.allclose(eager, frozen, atol=1e-5)
    # A batch of several chunks takes the modules' path (the graph is traced for one).
    two = m.sample(low.repeat(2, 1, 1), img.repeat(2, 1, 1, 1), torch.Generator().manual_seed(3))
    assert two.shape[0] == 2


def test_sample_prediction_trains_on_the_actions():
    cfg = C.preset("bottle_pick_place", "with", tiny=True, prediction="sample")
    torch.manual_seed(0)
    m = DiffusionPolicy(cfg, (48, 64))
    low = torch.randn(4, cfg["obs_horizon"], m.lowdim)
    img = torch.randn(4, cfg["obs_horizon"], 48, 64)
    act = torch.zeros(4, cfg["pred_horizon"], 13)
    # A U-Net whose output is zero predicts these all-zero actions exactly: loss 0 for "sample",
    # the noise's variance (about 1) for "epsilon".
    for p in m.unet.final[-1].parameters():
        torch.nn.init.zeros_(p)
    assert m.loss(low, img, act, torch.Generator().manual_seed(0)).item() == 0.0
    m.cfg = dict(cfg, prediction="epsilon")
    assert m.loss(low, img, act, torch.Generator().manual_seed(0)).item() > 0.5
