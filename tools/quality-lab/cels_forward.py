# Colour: move each cel forward along its own flow (as line art is moved,
# inverse_warp.py) instead of backward-warping it; where a cel's own pixels
# reach nothing, the other cel's moved pixels stand in, the cross-fade where
# neither's do. Per cut, calibration as in the product (blur 0.5 % or 1 %,
# warp share 1, 3/4, 1/2, 1/4, or hold; the default unless another is 5 %
# better on the cut's triplets) for: the backward warp, the forward move,
# and both as candidates ("either"). Prints PSNR minus the best baseline's.
from colour import *
from inverse_warp import fill

def invert(a, F, k):
    H, W = F.shape[:2]
    y, x = np.mgrid[0:H, 0:W]
    tx = np.rint(x + k * F[..., 0]).astype(int).ravel(); ty = np.rint(y + k * F[..., 1]).astype(int).ravel()
    ok = (tx >= 0) & (tx < W) & (ty >= 0) & (ty < H)
    order = np.argsort((1 - gray(a)).ravel()[ok], kind='stable')  # the darkest lands last and wins
    src = np.nonzero(ok)[0][order]
    G = np.zeros((H * W, 2), np.float32); have = np.zeros(H * W, np.float32); dst = ty[src] * W + tx[src]
    G[dst, 0] = x.ravel()[src]; G[dst, 1] = y.ravel()[src]; have[dst] = 1
    return G.reshape(H, W, 2), have.reshape(H, W)

def move(a, F, k, tol=2.0):
    H, W = F.shape[:2]
    S, have = invert(a, F, k); S, m = fill(S, have, [1, 2, 4])
    sx = S[..., 0].astype(np.float32); sy = S[..., 1].astype(np.float32)
    out = cv2.remap(a, sx, sy, cv2.INTER_NEAREST, borderMode=cv2.BORDER_REPLICATE)
    fx = cv2.remap(F[..., 0], sx, sy, cv2.INTER_LINEAR); fy = cv2.remap(F[..., 1], sx, sy, cv2.INTER_LINEAR)
    yy, xx = np.mgrid[0:H, 0:W]
    reached = (np.hypot(sx + k * fx - xx, sy + k * fy - yy) <= tol) & (m > 0)
    return out, reached

def inbetweens(a, b, blur):
    """The flow inbetween both ways (backward warp, forward move) and the cross-fade."""
    sigma = max(1.5, blur * min(a.shape[:2]))
    F = flow(a, b, sigma); B = flow(b, a, sigma)
    A, ra = move(a, F, 0.5); C, rc = move(b, B, 0.5)
    wa = ra.astype(np.float32)[..., None]; wc = rc.astype(np.float32)[..., None]
    xf = 0.5 * a + 0.5 * b
    forward = np.where(wa + wc > 0, (A * wa + C * wc) / np.maximum(wa + wc, 1e-6), xf)
    backward = 0.5 * warp(a, F, 0.5) + 0.5 * warp(b, B, 0.5)
    return {'backward': backward, 'forward': forward}, xf

if __name__ == '__main__':
    SHARES = (1, 0.75, 0.5, 0.25)
    WAYS = {'backward': ('backward',), 'forward': ('forward',), 'either': ('forward', 'backward')}
    res = {w: [] for w in WAYS}
    for seq in COLOR:
        fr = load(seq); cut = fr[0::2]
        err = {}
        for i in range(len(cut) - 2):
            a, t, b = cut[i], cut[i + 1], cut[i + 2]
            if np.array_equal(a, b):
                continue
            for blur in (0.005, 0.01):
                ways, xf = inbetweens(a, b, blur)
                for way, m in ways.items():
                    for s in SHARES:
                        err[(way, blur, s)] = err.get((way, blur, s), 0) + ((s * m + (1 - s) * xf - t) ** 2).sum()
            err[('hold', 0, 1)] = err.get(('hold', 0, 1), 0) + ((0.5 * a + 0.5 * b - t) ** 2).sum()
        line = []
        for name, ways in WAYS.items():
            default = (ways[0], 0.005, 1)
            pick = default
            if err:
                tried = {k: v for k, v in err.items() if k[0] in ways or k[0] == 'hold'}
                best = min(tried, key=tried.get)
                if tried[best] < 0.95 * tried[default]:
                    pick = best
            ps = []
            for k in range(0, len(fr) - 2, 2):
                a, b, t = fr[k], fr[k + 2], fr[k + 1]
                if np.array_equal(a, b) or pick[0] == 'hold':
                    ps.append(psnr(a if np.array_equal(a, b) else 0.5 * a + 0.5 * b, t)); continue
                ways_, xf = inbetweens(a, b, pick[1])
                ps.append(psnr(pick[2] * ways_[pick[0]] + (1 - pick[2]) * xf, t))
            res[name].append(np.mean(ps) - BESTP[seq]); line.append(f'{name} {pick}: {res[name][-1]:+.2f}')
        print(f'{seq:28s} ' + '  '.join(line), flush=True)
    for name, v in res.items():
        rest = [x for s, x in zip(COLOR, v) if s != 'kgr_egypt_hero_run']
        print(f'{name:9s} mean {np.mean(v):+.3f}  without kgr_egypt_hero_run {np.mean(rest):+.3f}')
