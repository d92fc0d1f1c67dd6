"""The TransMoMo autoencoder in PyTorch: our own module code, laid out so the state-dict
names equal the official checkpoint's (`motion_encoder.model.1.weight`, ...), so that
weights move between it, the official code and libtransmomo unchanged. Also the length
rules the library follows to pad a sequence to what the encoders and decoder accept."""
import math

import torch
import torch.nn as nn

SLOPE = 0.2


class Encoder(nn.Module):
    """Reflection-padded conv stack; module order gives `model.{1,4,7}` (no pool) or
    `model.{1,5,9}` (pool) as in the official checkpoint."""

    def __init__(self, channels, kernel, stride, pad, pool):
        super().__init__()
        mods = []
        for cin, cout in zip(channels[:-1], channels[1:]):
            mods += [nn.ReflectionPad1d(pad), nn.Conv1d(cin, cout, kernel, stride=stride), nn.LeakyReLU(SLOPE)]
            if pool == "avg":
                mods.append(nn.AvgPool1d(2, 2))
            elif pool == "max":
                mods.append(nn.MaxPool1d(2, 2))
        self.cin = channels[0]
        self.model = nn.Sequential(*mods)

    def forward(self, x):
        return self.model(x[:, : self.cin])


class Decoder(nn.Module):
    """Upsample, pad, conv, [dropout for the first two], [lrelu unless last]."""

    def __init__(self, channels, kernel):
        super().__init__()
        mods = []
        n = len(channels) - 1
        for i, (cin, cout) in enumerate(zip(channels[:-1], channels[1:])):
            mods += [nn.Upsample(scale_factor=2, mode="nearest"), nn.ReflectionPad1d((kernel - 1) // 2),
                     nn.Conv1d(cin, cout, kernel)]
            if i < 2:
                mods.append(nn.Dropout(0.2))
            if i != n - 1:
                mods.append(nn.LeakyReLU(SLOPE))
        self.model = nn.Sequential(*mods)

    def forward(self, x):
        return self.model(x)


class Net(nn.Module):
    """Motion, body and view encoders and the decoder, configured by a dict like `OFFICIAL`."""

    def __init__(self, cfg):
        super().__init__()
        self.cfg = cfg
        m, b, v, d = cfg["motion"], cfg["body"], cfg["view"], cfg["decoder"]
        self.motion_encoder = Encoder(m["ch"], m["k"], m["s"], m["p"], None)
        self.body_encoder = Encoder(b["ch"], b["k"], 1, b["p"], b["pool"])
        self.view_encoder = Encoder(v["ch"], v["k"], 1, v["p"], v["pool"])
        self.decoder = Decoder(d["ch"], d["k"])

    def motion(self, x):
        return self.motion_encoder(x)

    def pooled(self, enc, glob, x):
        seq = enc(x)
        code = seq.mean(-1, keepdim=True) if glob == "avg" else seq.amax(-1, keepdim=True)
        return code, seq

    def body(self, x):
        return self.pooled(self.body_encoder, self.cfg["body"]["global"], x)

    def view(self, x):
        return self.pooled(self.view_encoder, self.cfg["view"]["global"], x)

    def decode(self, m, b, v):
        L = m.shape[-1]
        return self.decoder(torch.cat([m, b.expand(-1, -1, L), v.expand(-1, -1, L)], 1))

    def cross3d(self, a, b, c):
        return self.decode(self.motion(a), self.body(b)[0], self.view(c)[0])


# The official configs/transmomo.yaml architecture.
OFFICIAL = {
    "motion": {"ch": [30, 64, 128, 128], "k": 8, "s": 2, "p": 3},
    "body": {"ch": [28, 64, 128, 256], "k": 7, "p": 2, "pool": "avg", "global": "avg"},
    "view": {"ch": [28, 64, 32, 8], "k": 7, "p": 2, "pool": "max", "global": "max"},
    "decoder": {"ch": [392, 256, 128, 45], "k": 7},
}


def init(net, seed):
    """Deterministic He-normal weights and small uniform biases from `seed` (fixtures)."""
    g = torch.Generator().manual_seed(seed)
    for mod in net.modules():
        if isinstance(mod, nn.Conv1d):
            fan_in = mod.in_channels * mod.kernel_size[0]
            with torch.no_grad():
                mod.weight.copy_(torch.randn(mod.weight.shape, generator=g) * math.sqrt(2.0 / fan_in))
                mod.bias.copy_((torch.rand(mod.bias.shape, generator=g) - 0.5) * 0.2)


def valid_len(enc_cfg, pooled, t):
    """Output length of an encoder for input t, or None (pad >= input or empty output)."""
    for _ in enc_cfg["ch"][1:]:
        k, p, s = enc_cfg["k"], enc_cfg["p"], enc_cfg.get("s", 1)
        if p >= t or t + 2 * p < k:
            return None
        t = (t + 2 * p - k) // s + 1
        if pooled:
            t //= 2
        if t == 0:
            return None
    return t


def decoder_len(cfg, lm):
    """Output length of the decoder for a motion code of length lm, or None."""
    k = cfg["decoder"]["k"]
    p = (k - 1) // 2
    for _ in cfg["decoder"]["ch"][1:]:
        u = 2 * lm
        if p >= u or u + 2 * p < k:
            return None
        lm = u + 2 * p - k + 1
    return lm


def motion_ok(cfg, t):
    """Whether t frames go through the motion encoder and decoder back to t frames."""
    lm = valid_len(cfg["motion"], False, t)
    return lm is not None and decoder_len(cfg, lm) == t


def min_len(cfg, part):
    """Shortest input the body or view encoder (`part`) takes."""
    return next(t for t in range(1, 10000) if valid_len(cfg[part], True, t) is not None)
