# Line art, the 1/2 frame: move the first drawing halfway along its flow as
# the product does, then pull each of its lines halfway toward the nearest
# line of the second drawing moved back halfway (the two moved drawings'
# consensus). If both flows fall short of the motion by the same amount, the
# midpoint of the two moved drawings is where the inbetween's line is.
# Usage: snap.py [maxdist_frac=0.02] [sigma=3] [mutual=2]
from methods import *
from inverse_warp import invert_flow, fill
from choose_tiles import PICK, mv_with_src, fb_error, fl
def nearest_ink(mask):
    # coordinates of the nearest True pixel of mask, for every pixel
    d, lab = cv2.distanceTransformWithLabels((~mask).astype(np.uint8), cv2.DIST_L2, 5, labelType=cv2.DIST_LABEL_PIXEL)
    ys, xs = np.nonzero(~(~mask))
    lx = np.zeros(lab.max() + 1, np.float32); ly = np.zeros(lab.max() + 1, np.float32)
    zl = lab[ys, xs]; lx[zl] = xs; ly[zl] = ys
    return lx[lab], ly[lab], d
def moved_field(a, F, k=0.5):
    # for each destination: where its source was (filled), as in moveByFlow
    S, have = invert_flow(a, F, k); S, m = fill(S, have, [1, 2, 4])
    return S
def move(a, G, tol=2.0):
    H, W = G.shape[:2]
    S, have = invert_flow(a, G, 1.0); S, m = fill(S, have, [1, 2, 4])
    sx = S[..., 0].astype(np.float32); sy = S[..., 1].astype(np.float32)
    out = cv2.remap(a, sx, sy, cv2.INTER_NEAREST, borderMode=cv2.BORDER_CONSTANT, borderValue=(1, 1, 1))
    fx = cv2.remap(G[..., 0], sx, sy, cv2.INTER_LINEAR); fy = cv2.remap(G[..., 1], sx, sy, cv2.INTER_LINEAR)
    yy, xx = np.mgrid[0:H, 0:W]
    bad = (np.hypot(sx + fx - xx, sy + fy - yy) > tol) | (m == 0); out[bad] = 1
    return out
def snapped(a, b, F, B, maxd, sigma, mutual, share=0.5, th=0.99):
    H, W = a.shape[:2]
    A, _, _ = mv_with_src(a, F); C, _, _ = mv_with_src(b, B)
    ia = gray(A) < th; ic = gray(C) < th
    if ia.sum() == 0 or ic.sum() == 0: return A, A
    nx, ny, d = nearest_ink(ic)
    yy, xx = np.mgrid[0:H, 0:W].astype(np.float32)
    ok = ia & (d <= maxd)
    if mutual > 0:
        bx, by, _ = nearest_ink(ia)
        ix = np.clip(np.rint(nx).astype(int), 0, W - 1); iy = np.clip(np.rint(ny).astype(int), 0, H - 1)
        back = np.hypot(bx[iy, ix] - xx, by[iy, ix] - yy)
        ok &= back <= mutual + 0.5 * d
    w = ok.astype(np.float32)
    cx = (nx - xx) * share * w; cy = (ny - yy) * share * w
    if sigma > 0:
        ws = cv2.GaussianBlur(w, (0, 0), sigma)
        cx = cv2.GaussianBlur(cx, (0, 0), sigma) / np.maximum(ws, 1e-6); cy = cv2.GaussianBlur(cy, (0, 0), sigma) / np.maximum(ws, 1e-6)
        cx[ws < 1e-3] = 0; cy[ws < 1e-3] = 0
    # compose: the source pixel p lands at p + F(p)/2 + c(p + F(p)/2)
    px = xx + 0.5 * F[..., 0]; py = yy + 0.5 * F[..., 1]
    G = np.stack([0.5 * F[..., 0] + cv2.remap(cx, px, py, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=0),
                  0.5 * F[..., 1] + cv2.remap(cy, px, py, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT, borderValue=0)], -1)
    return A, move(a, G)
if __name__ == '__main__':
    args = [float(v) for v in sys.argv[1:]]
    maxf, sigma, mutual = (args + [0.02, 3, 2][len(args):])[:3]
    tot = {'first': [], 'snap': []}
    for s, (kind, frac) in PICK.items():
        fr = load(s); c = {k: [] for k in tot}
        for i in range(0, len(fr) - 2, 2):
            a, b, t = fr[i], fr[i + 2], fr[i + 1]
            if np.array_equal(a, b): continue
            F = fl(a, b, kind, frac); B = fl(b, a, kind, frac)
            A, S = snapped(a, b, F, B, maxf * min(a.shape[:2]), sigma, mutual)
            c['first'].append(cd(A, t)); c['snap'].append(cd(S, t))
            if s == 'synfig_eye_blink_ink' and i == 0: cv2.imwrite('/tmp/snap/blink.png', (np.concatenate([A, S, t], 1)[..., ::-1] * 255).astype(np.uint8))
        for k in tot: tot[k].append((np.mean(c[k]) + 1) / (BEST[s] + 1))
        print(f'{s:28s}', ' '.join(f'{k}:{tot[k][-1]:.3f}' for k in tot), flush=True)
    for k, v in tot.items(): print(k, 'mean5', f'{np.mean(v):.3f}')
