#!/usr/bin/env python3
# Usage: loss_curves.py FP32.jsonl BF16.jsonl OUT.svg [WINDOW]
# Loss curves of two `inbetween train --progress json` runs: per window of
# iterations, the mean raw loss of each and the noise (standard error);
# writes an SVG of both curves.
import json, math, sys
def load(path):
    pts = {}
    for line in open(path):
        try:
            o = json.loads(line)
        except ValueError:
            continue
        if o.get('event') == 'progress':
            pts[int(o['iteration'])] = (o['loss'], o['smoothed_loss'], o['elapsed_seconds'])
    return sorted(pts.items())
a, b = load(sys.argv[1]), load(sys.argv[2])
window = int(sys.argv[4]) if len(sys.argv) > 4 else 100
last = min(a[-1][0], b[-1][0])
print(f"iterations 1-{last}; time fp32 {a[-1][1][2]:.0f} s, bf16 {b[-1][1][2]:.0f} s")
print("window        fp32 mean ± se        bf16 mean ± se       diff / combined se")
for lo in range(0, last, window):
    hi = lo + window
    def stats(p):
        v = [x[1][0] for x in p if lo < x[0] <= hi]
        m = sum(v) / len(v)
        sd = math.sqrt(sum((x - m) ** 2 for x in v) / max(1, len(v) - 1))
        return m, sd / math.sqrt(len(v)), len(v)
    ma, sa, na = stats(a); mb, sb, nb = stats(b)
    z = (mb - ma) / math.sqrt(sa * sa + sb * sb)
    print(f"{lo+1:4d}-{hi:4d}  {ma:.5f} ± {sa:.5f} ({na})  {mb:.5f} ± {sb:.5f} ({nb})  {z:+.2f}")
# SVG: smoothed loss against iteration, log scale.
W, H, L, B = 640, 360, 60, 40
def y(v): return 10 + (H - B - 10) * (math.log10(0.2) - math.log10(v)) / (math.log10(0.2) - math.log10(0.002))
def x(i): return L + (W - L - 10) * i / last
out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
       f'<rect width="{W}" height="{H}" fill="white"/>']
for v in (0.1, 0.01, 0.002):
    out.append(f'<line x1="{L}" x2="{W-10}" y1="{y(v):.1f}" y2="{y(v):.1f}" stroke="#ddd"/><text x="5" y="{y(v)+4:.1f}">{v}</text>')
for i in range(0, last + 1, 200):
    out.append(f'<text x="{x(i)-10:.1f}" y="{H-B+18}">{i}</text>')
out.append(f'<text x="{W/2-40}" y="{H-5}">iteration</text>')
for pts, colour, name, dy in ((a, '#1f77b4', 'fp32', 0), (b, '#d62728', 'bf16', 16)):
    path = ' '.join(f'{x(i):.1f},{y(max(s[1], 0.002)):.1f}' for i, s in pts if i <= last)
    out.append(f'<polyline fill="none" stroke="{colour}" stroke-width="1.5" points="{path}"/>')
    out.append(f'<text x="{W-120}" y="{30+dy}" fill="{colour}">{name} (smoothed loss)</text>')
out.append('</svg>')
open(sys.argv[3], 'w').write('\n'.join(out))
