# Line art, the 1/2 frame: the first drawing moved by a flow fused region by
# region from the candidates blur 1 %, blur 2 % and distance field, instead of
# the one flow the cut picked. Each candidate is scored where it carries the
# first drawing's lines: the distance from there to the second drawing's
# lines, averaged over the lines within σ (a share of the shorter side). No
# held-out frame is looked at. Two ways of fusing:
#   hard SIGMA% MARGIN      each pixel takes the best candidate, the cut's pick
#                           unless another is better by MARGIN px (tears lines)
#   soft SIGMA% TAU SMOOTH% [ink|edges]
#                           candidates weighed by exp(-(score - best)/TAU),
#                           the weights smoothed over SMOOTH% of the side,
#                           the flows averaged; scored on all ink or on its
#                           edges (ink next to paper). The product's
#                           fuseLineFlows is `soft 0.5 1 0.5 edges`, with
#                           the smoothed weights raised to the 8th power
#                           since (fusion_switches.patch, docs/quality.md
#                           "The focus"); this script has no power.
# Usage: fuse_flows.py hard 0.5 0 | fuse_flows.py soft 0.5 1 0.5 edges
from choose_tiles import *
CANDS = [('blur', 0.01), ('blur', 0.02), ('df', 0)]
def edges(im):
    ink = (gray(im) < 0.99).astype(np.uint8)
    return (ink - cv2.erode(ink, np.ones((3, 3), np.uint8))) > 0
def dist_to(mask):
    return cv2.distanceTransform(1 - mask.astype(np.uint8), cv2.DIST_L2, 5)
def landing_cost(src, F, D, sigma):
    # mean over the src pixels within σ of D where F carries them
    H, W = D.shape; yy, xx = np.mgrid[0:H, 0:W].astype(np.float32)
    c = cv2.remap(D, xx + F[..., 0], yy + F[..., 1], cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
    w = src.astype(np.float32)
    num = cv2.GaussianBlur(c * w, (0, 0), sigma); den = cv2.GaussianBlur(w, (0, 0), sigma)
    return num / np.maximum(den, 1e-6), den
def fuse_hard(a, b, pick, flows, sp, margin):
    sigma = sp / 100 * min(a.shape[:2]); D = dist_to(gray(b) < 0.99); ia = gray(a) < 0.99
    F = flows[pick].copy(); best, den = landing_cost(ia, F, D, sigma)
    for k, Fk in flows.items():
        if k == pick: continue
        ck, _ = landing_cost(ia, Fk, D, sigma)
        take = (ck + margin < best) & (den > 1e-3)
        F[take] = Fk[take]; best[take] = ck[take]
    return F
def fuse_soft(a, b, pick, flows, sp, tau, smooth, on_edges):
    side = min(a.shape[:2]); sigma = sp / 100 * side
    src, dst = (edges(a), edges(b)) if on_edges else (gray(a) < 0.99, gray(b) < 0.99)
    D = dist_to(dst); keys = list(flows)
    scored = [landing_cost(src, flows[k], D, sigma) for k in keys]
    best = np.min([c for c, _ in scored], 0); den = scored[0][1]
    ws = [np.where(den > 1e-3, np.exp(-(c - best) / tau), 1.0 if k == pick else 0.0) for k, (c, _) in zip(keys, scored)]
    if smooth > 0: ws = [cv2.GaussianBlur(w.astype(np.float32), (0, 0), smooth / 100 * side) for w in ws]
    return sum(w[..., None] * flows[k] for w, k in zip(ws, keys)) / np.sum(ws, 0)[..., None]
if __name__ == '__main__':
    how = sys.argv[1] if len(sys.argv) > 1 else 'soft'
    args = [float(x) for x in sys.argv[2:5] if x not in ('ink', 'edges')]
    on_edges = 'ink' not in sys.argv[2:]
    tot = {'pick': [], 'fused': []}
    for s, pick in PICK.items():
        fr = load(s); c = {k: [] for k in tot}
        for i in range(0, len(fr) - 2, 2):
            a, b, t = fr[i], fr[i + 2], fr[i + 1]
            flows = {k: fl(a, b, *k) for k in CANDS}
            F = fuse_hard(a, b, pick, flows, *(args or [0.5, 0])) if how == 'hard' else \
                fuse_soft(a, b, pick, flows, *(args or [0.5, 1, 0.5]), on_edges)
            c['pick'].append(cd(mv_with_src(a, flows[pick])[0], t)); c['fused'].append(cd(mv_with_src(a, F)[0], t))
        for k in tot: tot[k].append((np.mean(c[k]) + 1) / (BEST[s] + 1))
        print(s, ' '.join(f'{k}:{tot[k][-1]:.3f}' for k in tot), flush=True)
    for k, v in tot.items(): print(k, 'mean5', f'{np.mean(v):.3f}')
