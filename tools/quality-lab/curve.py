# Line art and colour: place the 1/2 frame on a curve through the
# neighbouring drawings instead of halfway along the straight flow.
# Each pixel of drawing a (t = 0) moves by ½F(a→b) plus a Catmull-Rom
# term [(p_a − p_prev) − (p_next − p_b)] / 16 from the drawings before a
# and after b (flows a→prev and b→next, the latter sampled where a's pixel
# lands on b). At the cut's ends, where one neighbour is missing, the
# straight move (variant 'cr') or the quadratic through the three drawings
# scaled by `one_sided` (variant 'q'). Prints the line-art ratio per cut.
# CURVE_CLAMP=0.25 limits the term to that share of |F| (the product's
# limit); CURVE_SMOOTH=f blurs it by f × the shorter side first.
import sys
from methods import *
from cels_forward import move
PICK={'kgr_bw_hero_bar':('blur',0.01),'kgr_bw_hero_run':('blur',0.01),'supertux_snowman_walk_ink':('df',0),
      'synfig_eye_blink_ink':('blur',0.01),'synfig_eye_open_ink':('df',0)}

SMOOTH = float(os.environ.get('CURVE_SMOOTH', '0'))
CLAMP = float(os.environ.get('CURVE_CLAMP', '0'))

def sample(F, P):
    return np.stack([cv2.remap(F[..., c], P[..., 0], P[..., 1], cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE) for c in (0, 1)], -1)

def curve_term(fl, a, b, prev, nxt, Fab, one_sided):
    H, W = a.shape[:2]
    y, x = np.mgrid[0:H, 0:W].astype(np.float32)
    P = np.stack([x, y], -1) + Fab
    vprev = -fl(a, prev) if prev is not None else None
    vnext = sample(fl(b, nxt), P) if nxt is not None else None
    if vprev is not None and vnext is not None:
        c = (vprev - vnext) / 16
        if SMOOTH > 0:
            c = cv2.GaussianBlur(c, (0, 0), SMOOTH * min(H, W))
        if CLAMP > 0:
            n = np.hypot(c[..., 0], c[..., 1]); lim = CLAMP * np.hypot(Fab[..., 0], Fab[..., 1])
            c = c * (np.minimum(n, lim) / np.maximum(n, 1e-6))[..., None]
        return c
    if one_sided == 0: return 0
    if vprev is not None: return one_sided * (vprev - Fab) / 8
    if vnext is not None: return one_sided * (Fab - vnext) / 8
    return 0

def line_art(one_sided, scale=1.0):
    ratios = []
    for s, (kind, frac) in PICK.items():
        fr = load(s); H, W = fr[0].shape[:2]; sig = frac * min(H, W)
        fl = (lambda a, b: flow(a, b, sig)) if kind == 'blur' else flow_df
        base = []; cur = []
        for k in range(0, len(fr) - 2, 2):
            a, b, t = fr[k], fr[k + 2], fr[k + 1]
            prev = fr[k - 2] if k >= 2 else None
            nxt = fr[k + 4] if k + 4 < len(fr) else None
            F = fl(a, b)
            lin, _ = move(a, F, 0.5)
            D = 0.5 * F + scale * curve_term(fl, a, b, prev, nxt, F, one_sided)
            cu, _ = move(a, D.astype(np.float32), 1.0)
            base.append(cd(lin, t)); cur.append(cd(cu, t))
        r0 = (np.mean(base) + 1) / (BEST[s] + 1); r1 = (np.mean(cur) + 1) / (BEST[s] + 1)
        ratios.append((r0, r1))
        print(f'{s:28s} straight {r0:.3f}  curve {r1:.3f}   per frame ' + ' '.join(f'{p:.1f}>{q:.1f}' for p, q in zip(base, cur)), flush=True)
    r = np.array(ratios)
    print(f'one_sided={one_sided} scale={scale}: mean straight {r[:,0].mean():.3f} curve {r[:,1].mean():.3f}')

if __name__ == '__main__':
    line_art(float(sys.argv[1]) if len(sys.argv) > 1 else 0, float(sys.argv[2]) if len(sys.argv) > 2 else 1)
