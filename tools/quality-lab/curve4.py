# Factor 4 counterpart of curve.py / curve_colour.py: every fourth frame
# the cut, the 1/4, 1/2, 3/4 frames each from the pair itself, each drawing
# moved along the Catmull-Rom curve through the drawings before and after
# the pair: d(t) = ½[(t + 3t² − 2t³)F + (t − 2t² + t³)u + (t³ − t²)w], with
# u = p_a − p_prev, w = p_next − p_b; the deviation from tF clamped to
# 0.5·min(t, 1 − t)·|F| (CURVE_CLAMP as in curve.py, scaled).
from colour import *
from cels_forward import move
from curve import sample, PICK as LPICK
from curve_colour import PICK as CPICK
LAM = float(os.environ.get('CURVE_CLAMP', '0.25'))
def disp(fl, a, b, prev, nxt, F, t, curve):
    if not curve or prev is None or nxt is None: return (t * F).astype(np.float32)
    H, W = a.shape[:2]; y, x = np.mgrid[0:H, 0:W].astype(np.float32)
    u = -fl(a, prev); w = sample(fl(b, nxt), np.stack([x, y], -1) + F)
    d = 0.5 * ((t + 3 * t * t - 2 * t ** 3) * F + (t - 2 * t * t + t ** 3) * u + (t ** 3 - t * t) * w)
    c = d - t * F
    if LAM > 0:
        n = np.hypot(c[..., 0], c[..., 1]); lim = LAM * 2 * min(t, 1 - t) * np.hypot(F[..., 0], F[..., 1])
        c = c * (np.minimum(n, lim) / np.maximum(n, 1e-6))[..., None]
    return (t * F + c).astype(np.float32)
T = (0.25, 0.5, 0.75)
ratios = {0: [], 1: []}; dbs = {0: [], 1: []}
for s in list(LPICK) + list(CPICK):
    fr = load(s); H, W = fr[0].shape[:2]; line = s in LPICK
    if line:
        kind, frac = LPICK[s]; sig = frac * min(H, W)
        fl = (lambda a, b, sig=sig: flow(a, b, sig)) if kind == 'blur' else flow_df
    else:
        blur, share = CPICK[s]; sig = max(1.5, blur * min(H, W)); fl = lambda a, b, sig=sig: flow(a, b, sig)
    sc = {0: [], 1: []}
    for k in range(0, len(fr) - 4, 4):
        a, b = fr[k], fr[k + 4]; prev = fr[k - 4] if k >= 4 else None; nxt = fr[k + 8] if k + 8 < len(fr) else None
        F = fl(a, b); B = fl(b, a)
        for curve in (0, 1):
            for j, t in enumerate(T):
                tgt = fr[k + 1 + j]
                if np.array_equal(a, b): sc[curve].append(cd(a, tgt) if line else psnr(a, tgt)); continue
                if line:
                    if t <= 0.5: out, _ = move(a, disp(fl, a, b, prev, nxt, F, t, curve), 1.0)
                    else: out, _ = move(b, disp(fl, b, a, nxt, prev, B, 1 - t, curve), 1.0)
                    sc[curve].append(cd(out, tgt))
                else:
                    A, ra = move(a, disp(fl, a, b, prev, nxt, F, t, curve), 1.0); C, rc = move(b, disp(fl, b, a, nxt, prev, B, 1 - t, curve), 1.0)
                    xf = (1 - t) * a + t * b
                    wa = ra.astype(np.float32)[..., None] * (1 - t); wc = rc.astype(np.float32)[..., None] * t
                    fw = np.where(wa + wc > 0, (A * wa + C * wc) / np.maximum(wa + wc, 1e-6), xf)
                    sc[curve].append(psnr(share * fw + (1 - share) * xf, tgt))
    print(f'{s:28s} straight {np.mean(sc[0]):.3f} curve {np.mean(sc[1]):.3f}', flush=True)
