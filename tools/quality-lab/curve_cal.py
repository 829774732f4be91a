# What calibration would see of curve.py's term: on the cut's own triplets
# (c_i, c_i+2 -> c_i+1) with neighbours c_i-2 and c_i+4, the straight move
# against the curve (line art: chamfer; colour: squared error of the blend).
from colour import *
from cels_forward import move
from curve import curve_term, PICK as LPICK
from curve_colour import PICK as CPICK
def line(a, b, t, prev, nxt, fl):
    F = fl(a, b)
    s, _ = move(a, 0.5 * F, 1.0); c, _ = move(a, (0.5 * F + curve_term(fl, a, b, prev, nxt, F, 0)).astype(np.float32), 1.0)
    return cd(s, t), cd(c, t)
def colour(a, b, t, prev, nxt, fl, share):
    F = fl(a, b); B = fl(b, a); xf = 0.5 * a + 0.5 * b; r = []
    for Da, Db in ((0.5 * F, 0.5 * B), (0.5 * F + curve_term(fl, a, b, prev, nxt, F, 0), 0.5 * B + curve_term(fl, b, a, nxt, prev, B, 0))):
        A, ra = move(a, np.asarray(Da, np.float32), 1.0); C, rc = move(b, np.asarray(Db, np.float32), 1.0)
        wa = ra.astype(np.float32)[..., None]; wc = rc.astype(np.float32)[..., None]
        fw = np.where(wa + wc > 0, (A * wa + C * wc) / np.maximum(wa + wc, 1e-6), xf)
        r.append(((share * fw + (1 - share) * xf - t) ** 2).mean())
    return r
for s in list(LPICK) + list(CPICK):
    fr = load(s); cut = fr[0::2]; H, W = fr[0].shape[:2]
    if s in LPICK:
        kind, frac = LPICK[s]; sig = frac * min(H, W)
        fl = (lambda a, b, sig=sig: flow(a, b, sig)) if kind == 'blur' else flow_df
        f = lambda a, b, t, p, n: line(a, b, t, p, n, fl)
    else:
        blur, share = CPICK[s]; sig = max(1.5, blur * min(H, W))
        fl = lambda a, b, sig=sig: flow(a, b, sig)
        f = lambda a, b, t, p, n, share=share: colour(a, b, t, p, n, fl, share)
    r = [f(cut[i], cut[i + 2], cut[i + 1], cut[i - 2], cut[i + 4]) for i in range(2, len(cut) - 4) if not np.array_equal(cut[i], cut[i + 2])]
    if r:
        r = np.array(r); print(f'{s:28s} {len(r)} triplets straight {r[:,0].mean():.5g} curve {r[:,1].mean():.5g}  ratio {r[:,1].mean()/r[:,0].mean():.3f}', flush=True)
    else: print(f'{s:28s} no triplet')
