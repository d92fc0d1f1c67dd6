#!/usr/bin/env python3
"""Plot a training log (log.jsonl of tools/train/train.py) as a self-contained SVG: the
held-out scores (retarget and self-reconstruction, clean and noisy, % of frame height)
against the step, with the rules' scores as reference lines, and the training losses.

    python tools/train/plot_log.py models/train_log.jsonl docs/training.svg
"""
import json
import sys

W, H, PAD = 900, 420, 60
REFS = {"limb normalisation, clean": (0.50, "#999"), "robust limb normalisation, noisy": (1.11, "#bbb"),
        "identity": (2.66, "#ddd")}
HELD = [("heldout_clean", "retarget, clean", "#1f77b4"), ("heldout_noisy", "retarget, noisy", "#ff7f0e"),
        ("self_clean", "self-reconstruction, clean", "#2ca02c"), ("self_noisy", "self-reconstruction, noisy", "#d62728")]
LOSSES = [("rec", "#1f77b4"), ("crs", "#ff7f0e"), ("pair", "#2ca02c"), ("inv", "#9467bd"), ("trip", "#8c564b"),
          ("adv", "#7f7f7f")]


def panel(rows, keys, x0, y0, w, h, title, ymax, refs=None, log=False):
    steps = [r["step"] for r in rows]
    smax = max(steps) or 1
    out = [f'<text x="{x0 + w / 2}" y="{y0 - 12}" text-anchor="middle" font-size="14">{title}</text>',
           f'<rect x="{x0}" y="{y0}" width="{w}" height="{h}" fill="none" stroke="#444"/>']
    fy = lambda v: y0 + h - h * min(v, ymax) / ymax  # noqa: E731
    for i in range(0, 6):
        v = ymax * i / 5
        out.append(f'<text x="{x0 - 6}" y="{fy(v) + 4}" text-anchor="end" font-size="10">{v:.2g}</text>')
    for i in range(0, 5):
        s = smax * i / 4
        out.append(f'<text x="{x0 + w * i / 4}" y="{y0 + h + 14}" text-anchor="middle" font-size="10">{int(s)}</text>')
    for name, (v, col) in (refs or {}).items():
        out.append(f'<line x1="{x0}" x2="{x0 + w}" y1="{fy(v)}" y2="{fy(v)}" stroke="{col}" stroke-dasharray="4 3"/>')
        out.append(f'<text x="{x0 + w - 4}" y="{fy(v) - 3}" text-anchor="end" font-size="9" fill="#666">{name} {v}</text>')
    for j, (key, label, col) in enumerate(keys):
        pts = [(x0 + w * r["step"] / smax, fy(r[key])) for r in rows if key in r]
        if not pts:
            continue
        out.append('<polyline fill="none" stroke="%s" stroke-width="1.5" points="%s"/>'
                   % (col, " ".join(f"{x:.1f},{y:.1f}" for x, y in pts)))
        out.append(f'<text x="{x0 + 8}" y="{y0 + 14 + 13 * j}" font-size="11" fill="{col}">{label}</text>')
    return out


def main():
    src, dst = sys.argv[1], sys.argv[2]
    rows = [json.loads(line) for line in open(src) if line.strip()]
    held = [r for r in rows if "heldout_clean" in r]
    pw = (W - 3 * PAD) / 2
    body = panel(held, HELD, PAD, 50, pw, H - 110, "held-out MAE (% of frame height)", 4.0, REFS)
    body += panel(rows, [(k, k, c) for k, c in LOSSES], 2 * PAD + pw, 50, pw, H - 110, "training losses (L1 in std units)",
                  1.0)
    body.append(f'<text x="{W / 2}" y="{H - 18}" text-anchor="middle" font-size="11">step</text>')
    svg = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif">'
           f'<rect width="100%" height="100%" fill="white"/>' + "".join(body) + "</svg>\n")
    with open(dst, "w") as f:
        f.write(svg)
    print(f"wrote {dst} ({len(rows)} log rows, {len(held)} with held-out scores)")


if __name__ == "__main__":
    main()
