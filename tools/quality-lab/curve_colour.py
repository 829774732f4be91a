# Colour counterpart of curve.py: both cels moved forward as in the
# product (cels_forward.py), each by its half flow plus the Catmull-Rom
# term from the drawings before and after the pair, then blended with the
# cross-fade by the warp share calibration picked for the product.
import sys
from colour import *
from cels_forward import move
from curve import curve_term
PICK={'frozenbubble_penguin_shoot':(0.005,0.5),'supertux_plant_burning':(0.01,0.5),'supertux_snowman_walk':(0.01,0.25),
      'supertux_tux_small_walk':(0.01,0.5),'supertux_tux_walk':(0.01,0.25),'synfig_eye_blink':(0.01,0.5),
      'synfig_eye_open':(0.005,0.75),'synfig_kid_idle':(0.005,1),'kgr_egypt_hero_run':(0.005,0.25)}
if __name__ == '__main__':
    scale = float(sys.argv[1]) if len(sys.argv) > 1 else 1
    d0 = []; d1 = []
    for s, (blur, share) in PICK.items():
        fr = load(s); sigma = max(1.5, blur * min(fr[0].shape[:2]))
        fl = lambda a, b: flow(a, b, sigma)
        p0 = []; p1 = []
        for k in range(0, len(fr) - 2, 2):
            a, b, t = fr[k], fr[k + 2], fr[k + 1]
            if np.array_equal(a, b):
                p0.append(psnr(a, t)); p1.append(psnr(a, t)); continue
            prev = fr[k - 2] if k >= 2 else None
            nxt = fr[k + 4] if k + 4 < len(fr) else None
            F = fl(a, b); B = fl(b, a); xf = 0.5 * a + 0.5 * b
            out = []
            for Da, Db in ((0.5 * F, 0.5 * B),
                           (0.5 * F + scale * curve_term(fl, a, b, prev, nxt, F, 0), 0.5 * B + scale * curve_term(fl, b, a, nxt, prev, B, 0))):
                A, ra = move(a, np.asarray(Da, np.float32), 1.0); C, rc = move(b, np.asarray(Db, np.float32), 1.0)
                wa = ra.astype(np.float32)[..., None]; wc = rc.astype(np.float32)[..., None]
                fw = np.where(wa + wc > 0, (A * wa + C * wc) / np.maximum(wa + wc, 1e-6), xf)
                out.append(psnr(share * fw + (1 - share) * xf, t))
            p0.append(out[0]); p1.append(out[1])
        d0.append(np.mean(p0) - BESTP[s]); d1.append(np.mean(p1) - BESTP[s])
        print(f'{s:28s} straight {d0[-1]:+.3f} curve {d1[-1]:+.3f}  ' + ' '.join(f'{x:.2f}>{y:.2f}' for x, y in zip(p0, p1)), flush=True)
    print(f'scale {scale}: mean straight {np.mean(d0):+.3f} curve {np.mean(d1):+.3f}')
