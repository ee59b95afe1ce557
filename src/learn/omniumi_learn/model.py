"""The diffusion policy: a conditional 1-D temporal U-Net over action chunks (Chi et al.'s
Diffusion Policy, as UMI and OmniUMI use it) with the observation encoding as FiLM conditioning,
a small CNN for the depth image trained from scratch, DDPM training and DDIM inference."""
import math
import warnings

import torch
from torch import nn

from . import config as C


class SinusoidalPosEmb(nn.Module):
    def __init__(self, dim):
        super().__init__()
        self.dim = dim

    def forward(self, t):
        half = self.dim // 2
        f = torch.exp(torch.arange(half, dtype=torch.float32) * -(math.log(10000.0) / (half - 1)))
        e = t.float()[:, None] * f[None, :]
        return torch.cat([e.sin(), e.cos()], dim=-1)


class Conv1dBlock(nn.Module):
    def __init__(self, cin, cout, k, groups):
        super().__init__()
        self.block = nn.Sequential(nn.Conv1d(cin, cout, k, padding=k // 2),
                                   nn.GroupNorm(groups, cout), nn.Mish())

    def forward(self, x):
        return self.block(x)


class CondResBlock1D(nn.Module):
    """Two conv blocks; the condition sets a per-channel scale and bias between them (FiLM)."""

    def __init__(self, cin, cout, cond_dim, k, groups):
        super().__init__()
        self.blocks = nn.ModuleList([Conv1dBlock(cin, cout, k, groups),
                                     Conv1dBlock(cout, cout, k, groups)])
        self.cout = cout
        self.cond = nn.Sequential(nn.Mish(), nn.Linear(cond_dim, 2 * cout))
        self.residual = nn.Conv1d(cin, cout, 1) if cin != cout else nn.Identity()

    def forward(self, x, cond):
        out = self.blocks[0](x)
        film = self.cond(cond).view(-1, 2, self.cout, 1)
        out = film[:, 0] * out + film[:, 1]
        out = self.blocks[1](out)
        return out + self.residual(x)


class ConditionalUnet1D(nn.Module):
    def __init__(self, action_dim, cond_dim, down_dims, step_embed, k, groups):
        super().__init__()
        self.step_encoder = nn.Sequential(SinusoidalPosEmb(step_embed),
                                          nn.Linear(step_embed, 4 * step_embed), nn.Mish(),
                                          nn.Linear(4 * step_embed, step_embed))
        cdim = step_embed + cond_dim
        dims = [action_dim] + list(down_dims)
        pairs = list(zip(dims[:-1], dims[1:]))
        self.down = nn.ModuleList()
        for i, (a, b) in enumerate(pairs):
            last = i == len(pairs) - 1
            self.down.append(nn.ModuleList([
                CondResBlock1D(a, b, cdim, k, groups), CondResBlock1D(b, b, cdim, k, groups),
                nn.Conv1d(b, b, 3, 2, 1) if not last else nn.Identity()]))
        mid = dims[-1]
        self.mid = nn.ModuleList([CondResBlock1D(mid, mid, cdim, k, groups),
                                  CondResBlock1D(mid, mid, cdim, k, groups)])
        self.up = nn.ModuleList()
        # Every level but the deepest halves the length on the way down and doubles it on the
        # way up.
        for a, b in reversed(pairs[1:]):
            self.up.append(nn.ModuleList([
                CondResBlock1D(2 * b, a, cdim, k, groups), CondResBlock1D(a, a, cdim, k, groups),
                nn.ConvTranspose1d(a, a, 4, 2, 1)]))
        # Chi et al.'s network leaves the first level's skip unused, so every row of the output
        # comes through the half-length levels; that network took about 3x the steps to learn
        # even the identity that the last diffusion step asks for (docs/learning.md). Here the first
        # level's features join again at full length.
        d0 = down_dims[0]
        self.top = nn.ModuleList([CondResBlock1D(2 * d0, d0, cdim, k, groups),
                                  CondResBlock1D(d0, d0, cdim, k, groups)])
        self.final = nn.Sequential(Conv1dBlock(d0, d0, k, groups), nn.Conv1d(d0, action_dim, 1))

    def forward(self, x, t, cond):
        """x [B, Tp, A] noisy chunk, t [B] diffusion step, cond [B, cond_dim] -> [B, Tp, A]:
        the noise or the clean chunk, as the config's 'prediction' says."""
        x = x.transpose(1, 2)
        c = torch.cat([self.step_encoder(t), cond], dim=-1)
        skips = []
        for r1, r2, down in self.down:
            x = r2(r1(x, c), c)
            skips.append(x)
            x = down(x)
        for r in self.mid:
            x = r(x, c)
        for r1, r2, up in self.up:
            x = torch.cat([x, skips.pop()], dim=1)
            x = up(r2(r1(x, c), c))
        x = torch.cat([x, skips.pop()], dim=1)
        x = self.top[1](self.top[0](x, c), c)
        return self.final(x).transpose(1, 2)


class DepthEncoder(nn.Module):
    """Stride-2 convolutions with GroupNorm and ReLU, then a linear layer over the flattened map
    (keeps where things are in the image, which an average pool would lose)."""

    def __init__(self, h, w, channels, feature, groups):
        super().__init__()
        layers, cin = [], 1
        for i, c in enumerate(channels):
            k = 5 if i == 0 else 3
            layers += [nn.Conv2d(cin, c, k, 2, k // 2), nn.GroupNorm(min(groups, c), c), nn.ReLU()]
            cin = c
            h, w = (h + 1) // 2, (w + 1) // 2
        self.conv = nn.Sequential(*layers)
        self.head = nn.Linear(cin * h * w, feature)

    def forward(self, img):
        """img [B, h, w] in [-1, 1] -> [B, feature]."""
        return self.head(self.conv(img[:, None]).flatten(1))


class DiffusionPolicy(nn.Module):
    def __init__(self, cfg, image_hw):
        super().__init__()
        self.cfg = cfg
        self.lowdim = sum(C.LOWDIM_WIDTH[k] for k in C.lowdim_keys(cfg))
        g = cfg["n_groups"]
        self.encoder = None
        feat = 0
        if C.image_key(cfg):
            self.encoder = DepthEncoder(image_hw[0], image_hw[1], cfg["image_channels"],
                                        cfg["image_feature"], g)
            feat = cfg["image_feature"]
        cond_dim = cfg["obs_horizon"] * (feat + self.lowdim)
        self.cond_dim = cond_dim
        self.unet = ConditionalUnet1D(C.ACTION_DIM, cond_dim, cfg["down_dims"],
                                      cfg["diffusion_step_embed"], cfg["kernel_size"], g)
        T = cfg["train_timesteps"]
        # Squared-cosine schedule (Nichol & Dhariwal; diffusers' squaredcos_cap_v2).
        s = 0.008
        f = lambda i: math.cos((i / T + s) / (1 + s) * math.pi / 2) ** 2  # noqa: E731
        betas = torch.tensor([min(1 - f(i + 1) / f(i), 0.999) for i in range(T)],
                             dtype=torch.float64)
        self.register_buffer("alphas_cumprod", torch.cumprod(1 - betas, 0).float(),
                             persistent=False)
        self._frozen_unet = None

    def freeze_for_inference(self):
        """Trace the U-Net for one chunk at a time and freeze the graph (weights folded in as
        constants): per DDIM step it skips the Python modules' dispatch, which on small 1-D
        signals is most of the time (docs/learning.md). `sample` uses it for batches of 1."""
        self.eval()
        x = torch.zeros(1, self.cfg["pred_horizon"], C.ACTION_DIM)
        t = torch.zeros(1, dtype=torch.long)
        c = torch.zeros(1, self.cond_dim)
        with torch.no_grad(), warnings.catch_warnings():
            # GroupNorm checks its input's size in Python; the sizes are fixed here.
            warnings.simplefilter("ignore", torch.jit.TracerWarning)
            self._frozen_unet = torch.jit.freeze(torch.jit.trace(self.unet, (x, t, c)))

    def condition(self, lowdim, image):
        """lowdim [B, To, D] and image [B, To, h, w] (normalised) -> [B, cond_dim]."""
        b, to = lowdim.shape[:2]
        parts = [lowdim.reshape(b, -1)]
        if self.encoder is not None:
            parts.insert(0, self.encoder(image.reshape(b * to, *image.shape[2:])).reshape(b, -1))
        return torch.cat(parts, dim=-1)

    def loss(self, lowdim, image, actions, generator):
        """DDPM noise-prediction loss of a batch; the noise and steps come from `generator`."""
        cond = self.condition(lowdim, image)
        b = actions.shape[0]
        noise = torch.randn(actions.shape, generator=generator)
        t = torch.randint(0, self.cfg["train_timesteps"], (b,), generator=generator)
        ac = self.alphas_cumprod[t][:, None, None]
        noisy = ac.sqrt() * actions + (1 - ac).sqrt() * noise
        target = noise if self.cfg["prediction"] == "epsilon" else actions
        return nn.functional.mse_loss(self.unet(noisy, t, cond), target)

    @torch.no_grad()
    def sample(self, lowdim, image, generator):
        """DDIM (eta = 0) with cfg['inference_steps'] steps -> normalised chunk [B, Tp, 13]."""
        cond = self.condition(lowdim, image)
        b = lowdim.shape[0]
        T, S = self.cfg["train_timesteps"], self.cfg["inference_steps"]
        x = torch.randn((b, self.cfg["pred_horizon"], C.ACTION_DIM), generator=generator)
        steps = [(T // S) * i for i in reversed(range(S))]
        ac = self.alphas_cumprod
        unet = self._frozen_unet if (self._frozen_unet is not None and b == 1) else self.unet
        for j, t in enumerate(steps):
            out = unet(x, torch.full((b,), t, dtype=torch.long), cond)
            a_t = ac[t]
            a_prev = ac[steps[j + 1]] if j + 1 < len(steps) else torch.tensor(1.0)
            if self.cfg["prediction"] == "epsilon":
                x0 = (x - (1 - a_t).sqrt() * out) / a_t.sqrt()
            else:
                x0 = out
            x0 = x0.clamp(-1.0, 1.0)
            eps = (x - a_t.sqrt() * x0) / (1 - a_t).sqrt()
            x = a_prev.sqrt() * x0 + (1 - a_prev).sqrt() * eps
        return x


def parameter_count(model):
    return sum(p.numel() for p in model.parameters())
