# Colour: rules for picking a cut's (blur, warp share), applied to what
# cel_defaults.py measured. Prints the mean PSNR minus the best baseline's on
# the shared sequences and, when given the folder of `inbetween evaluate
# --json` reports named F.SEQ.json (F = 2 or 4), on the synthetic ones.
# Rules: the default (blur 0.5 %, share 1 or 1/2) unless another candidate
# is better on the cut's triplets by the margin; the share picked moved one
# step toward the flow; fixed settings without calibration.
# Usage: cel_policies.py [REPORTS_DIR]
import glob, json, os, pickle, sys
import numpy as np
B = {2: {'frozenbubble_penguin_shoot': 26.68, 'hedgewars_hog_juggle': 20.72, 'kgr_default_hero_run': 12.30, 'kgr_egypt_hero_run': 31.02,
         'supertux_plant_burning': 19.43, 'supertux_snowman_walk': 18.61, 'supertux_tux_small_walk': 15.27, 'supertux_tux_walk': 16.52,
         'synfig_eye_blink': 25.41, 'synfig_eye_open': 36.65, 'synfig_kid_idle': 57.66},
     4: {'frozenbubble_penguin_shoot': 24.16, 'hedgewars_hog_juggle': 19.60, 'kgr_default_hero_run': 11.44, 'kgr_egypt_hero_run': 14.89,
         'supertux_plant_burning': 17.49, 'supertux_snowman_walk': 17.40, 'supertux_tux_small_walk': 15.19, 'supertux_tux_walk': 15.27,
         'synfig_eye_blink': 20.78, 'synfig_eye_open': 26.71, 'synfig_kid_idle': 51.53}}  # docs/quality.md, best baseline per sequence
SYN = {2: {}, 4: {}}
if len(sys.argv) > 1:
    for f in (2, 4):
        for p in glob.glob(f'{sys.argv[1]}/{f}.cel_*.json'):
            d = json.load(open(p))
            SYN[f][os.path.basename(p)[2:-5]] = max(m['mean']['psnr'] for m in d['methods'] if not m.get('is_model'))
SHARES = [1, 0.75, 0.5, 0.25]
def pick(tri, default, margin, shift=0):
    p = default
    if tri:
        best = min(tri, key=tri.get)
        if tri[best] < margin * tri[default]: p = best
    if p != 'hold' and shift: p = (p[0], SHARES[max(0, SHARES.index(p[1]) - shift)])
    return p
def mean(f, tag, best, rule):
    if not best: return float('nan')
    d = pickle.load(open(f'cel_{f}{tag}.pkl', 'rb'))
    return np.mean([(held[rule(tri)] - best[s]) for s, (tri, held) in d.items()])
rules = {'default share 1, margin 5 % (the product)': lambda t: pick(t, (0.005, 1), 0.95),
         'default share 1/2, margin 5 %': lambda t: pick(t, (0.005, 0.5), 0.95),
         'share 1/2 only where nothing calibrates': lambda t: pick(t, (0.005, 1), 0.95) if t else (0.005, 0.5),
         'share picked, one step toward the flow': lambda t: pick(t, (0.005, 1), 0.95, shift=1),
         'fixed blur 0.5 %, share 1': lambda t: (0.005, 1), 'fixed blur 0.5 %, share 1/2': lambda t: (0.005, 0.5)}
for f in (2, 4):
    for name, rule in rules.items():
        print(f'x{f} {name:45s} shared {mean(f, "", B[f], rule):+.3f}  synthetic {mean(f, "_syn", SYN[f], rule):+.3f}')
