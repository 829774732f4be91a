# Colour: blend the optical-flow inbetween (mean of the two backward warps)
# with the cross-fade. Prints, per colour sequence, PSNR minus the best
# baseline's for fixed shares of the flow, then for a share picked per cut on
# the cut's own triplets (the drawings 2 frames apart in the cut, as
# calibrateMotion() does in the product).
from colour import *
SHARES = (0, 0.25, 0.5, 0.75, 1)

def blend(a, b, share, sigma=2):
    return share * flowavg(a, b, sigma) + (1 - share) * xfade(a, b)

def held_out_psnr(frames, share):
    ps = []
    for k in range(0, len(frames) - 2, 2):
        a, b, t = frames[k], frames[k + 2], frames[k + 1]
        ps.append(psnr(a if np.array_equal(a, b) else blend(a, b, share), t))
    return np.mean(ps)

def picked_share(frames):
    cut = frames[0::2]
    err = {s: 0.0 for s in SHARES}
    for i in range(len(cut) - 2):
        a, t, b = cut[i], cut[i + 1], cut[i + 2]
        if np.array_equal(a, b):
            continue
        fa, xf = flowavg(a, b, 2), xfade(a, b)
        for s in SHARES:
            err[s] += ((s * fa + (1 - s) * xf - t) ** 2).mean()
    return min(SHARES, key=lambda s: err[s])

fixed = {s: [] for s in SHARES}
picked = []
for seq in COLOR:
    fr = load(seq)
    row = {s: held_out_psnr(fr, s) - BESTP[seq] for s in SHARES}
    for s in SHARES:
        fixed[s].append(row[s])
    p = picked_share(fr)
    picked.append(held_out_psnr(fr, p) - BESTP[seq])
    print(f'{seq:28s} ' + ' '.join(f'{s}:{row[s]:+.2f}' for s in SHARES) + f'  picked {p}: {picked[-1]:+.2f}', flush=True)
print('mean  ' + ' '.join(f'{s}:{np.mean(v):+.2f}' for s, v in fixed.items()) + f'  picked: {np.mean(picked):+.2f}')
