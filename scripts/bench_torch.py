#!/usr/bin/env python3
"""Seconds per optimisation iteration of the Swatch method in PyTorch, for side-by-side
comparison with `cargo run --release -p swatch-gpu --example gpu_bench`.

Same method: the prior (1x1 conv, LeakyReLU(0.2), circular depth-wise kxk conv, ... sigmoid),
the flash renderer with height-to-normal, VGG16 with average pooling (random ImageNet-width
filters), Gram texture distance (L1 between Grams of pool1..pool5) + 0.1 * L1 between 32x32
thumbnails, Adam (lr 0.005) over the prior's weights, H and S.

    python3 scripts/bench_torch.py --res 256 --iters 20 --device cuda
"""
import argparse
import math
import time

import torch
import torch.nn as nn
import torch.nn.functional as F


class Prior(nn.Module):
    def __init__(self, n=5, c=16, k=5):
        super().__init__()
        self.p1 = nn.Conv2d(n, c, 1)
        self.c1 = nn.Conv2d(c, c, k, padding=k // 2, padding_mode="circular", groups=c)
        self.p2 = nn.Conv2d(c, c, 1)
        self.c2 = nn.Conv2d(c, c, k, padding=k // 2, padding_mode="circular", groups=c)
        self.p3 = nn.Conv2d(c, 5, 1)

    def forward(self, x):
        a = F.leaky_relu
        x = a(self.p1(x), 0.2)
        x = a(self.c1(x), 0.2)
        x = a(self.p2(x), 0.2)
        x = a(self.c2(x), 0.2)
        return torch.sigmoid(self.p3(x))


def render(maps, h_scale, light):
    """maps: 1 x 5 x R x R -> image 1 x 3 x R x R (SPEC "Flash renderer")."""
    r = maps.shape[-1]
    eps = 1e-8
    height, albedo, rough = maps[:, 0], maps[:, 1:4], maps[:, 4]
    s = h_scale * r / 768.0
    dx = torch.roll(height, -1, dims=-1) - height
    dy = torch.roll(height, -1, dims=-2) - height
    u = torch.stack([-s * dx, s * dy, torch.ones_like(dx)], 1)
    n = u / u.norm(dim=1, keepdim=True)
    t = (torch.arange(r, device=maps.device, dtype=maps.dtype) + 0.5) / r - 0.5
    py, px = torch.meshgrid(-t * 4, t * 4, indexing="ij")
    d = torch.stack([-px, -py, torch.full_like(px, 4.0)], 0)[None]
    d2 = (d * d).sum(1)
    l = d / d2.sqrt()[:, None]
    ndl = (n * l).sum(1).clamp(min=0)
    alpha = rough * rough
    dd = alpha**2 / (math.pi * (ndl**2 * (alpha**2 - 1) + 1) ** 2 + eps)
    k = (alpha / 2).clamp(min=eps)
    g1 = ndl / (ndl * (1 - k) + k)
    spec = dd * 0.04 * g1 * g1 / (4 * ndl * ndl + eps)
    e = ndl * 16 * math.pi * light / (d2 + eps)
    lin = (albedo / math.pi + spec[:, None]) * e[:, None]
    return lin.clamp(1e-6, 1) ** (1 / 2.2)


def vgg16_avg(device):
    cfg = [[64, 64], [128, 128], [256, 256, 256], [512, 512, 512], [512, 512, 512]]
    blocks, cin = nn.ModuleList(), 3
    for widths in cfg:
        layers = []
        for w in widths:
            layers += [nn.Conv2d(cin, w, 3, padding=1), nn.ReLU()]
            cin = w
        layers.append(nn.AvgPool2d(2))
        blocks.append(nn.Sequential(*layers))
    for p in blocks.parameters():
        p.requires_grad_(False)
    return blocks.to(device)


MEAN = torch.tensor([0.485, 0.456, 0.406]).view(1, 3, 1, 1)
STD = torch.tensor([0.229, 0.224, 0.225]).view(1, 3, 1, 1)


def grams(vgg, img):
    x = (img - MEAN.to(img)) / STD.to(img)
    out = []
    for b in vgg:
        x = b(x)
        f = x.flatten(2)
        out.append(f @ f.transpose(1, 2) / f.shape[-1])
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--res", type=int, default=256)
    ap.add_argument("--iters", type=int, default=20)
    ap.add_argument("--device", default="cuda")
    a = ap.parse_args()
    dev = torch.device(a.device)
    torch.manual_seed(0)
    r = a.res
    t = torch.linspace(0, 1, r, device=dev)
    yy, xx = torch.meshgrid(t, t, indexing="ij")
    inputs = torch.stack(
        [0.5 + 0.4 * torch.sin(2 * math.pi * ((c + 1) * xx + (c % 3 + 1) * yy)) for c in range(5)]
    )[None]
    target = torch.stack(
        [0.5 + 0.4 * torch.sin(2 * math.pi * ((c + 1) * xx + (c + 2) * yy + 0.3)) for c in range(3)]
    )[None]
    vgg = vgg16_avg(dev)
    with torch.no_grad():
        tg = grams(vgg, target)
        tthumb = F.interpolate(target, size=32, mode="area")
    prior = Prior().to(dev)
    hs = torch.tensor(10.0, device=dev, requires_grad=True)
    ls = torch.tensor(1.0, device=dev, requires_grad=True)
    opt = torch.optim.Adam(list(prior.parameters()) + [hs, ls], lr=0.005)

    def step():
        opt.zero_grad(set_to_none=True)
        img = render(prior(inputs), hs, ls)
        td = sum((g - h).abs().mean() for g, h in zip(grams(vgg, img), tg))
        l1 = (F.interpolate(img, size=32, mode="area") - tthumb).abs().mean()
        loss = td + 0.1 * l1
        loss.backward()
        opt.step()
        return loss

    step()  # warm-up (cuDNN autotuning, allocations)
    if dev.type == "cuda":
        torch.cuda.synchronize()
        torch.cuda.reset_peak_memory_stats()
    t0 = time.perf_counter()
    for _ in range(a.iters):
        loss = step()
    value = loss.item()  # one readback at the end, as the GPU engine does
    if dev.type == "cuda":
        torch.cuda.synchronize()
    per = (time.perf_counter() - t0) / a.iters
    mem = torch.cuda.max_memory_allocated() / 2**20 if dev.type == "cuda" else float("nan")
    print(f"res {r}: {per:.4f} s/iteration over {a.iters} iterations, loss {value:.5f}, "
          f"peak allocated {mem:.1f} MiB ({dev})")


if __name__ == "__main__":
    main()
