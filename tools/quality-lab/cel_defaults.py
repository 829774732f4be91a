# Colour: what calibration sees and what each (blur, warp share) scores on the
# held-out frames, cels moved forward as in the product, at factor 2 or 4;
# writes cel_FACTOR[_syn].pkl for cel_policies.py. With a folder of
# sequences made by make-synthetic-sequence (cel_* inside), those instead.
# Usage: cel_defaults.py FACTOR [SYNTHETIC_DIR]
import sys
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

import pickle
def frames_at(a,b,blur,ts):
    sigma=max(1.5,blur*min(a.shape[:2])); F=flow(a,b,sigma); B=flow(b,a,sigma)
    out={}
    for t in ts:
        A,ra=move(a,F,t); C,rc=move(b,B,1-t)
        wa=ra.astype(np.float32)[...,None]; wc=rc.astype(np.float32)[...,None]
        xf=(1-t)*a+t*b
        # each cel's own pixels, the other's where it reached nothing, else the cross-fade
        A2=np.where(wa>0,A,np.where(wc>0,C,xf)); C2=np.where(wc>0,C,np.where(wa>0,A,xf))
        out[t]=(A2,C2)
    return out
SH=(1,0.75,0.5,0.25); BL=(0.005,0.01)
factor=int(sys.argv[1]); ts=[0.5] if factor==2 else [0.25,0.5,0.75]
import glob,os,json
SYN=sys.argv[2] if len(sys.argv)>2 else ''
if SYN:
    COLOR=sorted(os.path.basename(p) for p in glob.glob(f'{SYN}/cel_*'))
    load=lambda s: [cv2.cvtColor(cv2.imread(f),cv2.COLOR_BGR2RGB).astype(np.float32)/255 for f in sorted(glob.glob(f'{SYN}/{s}/*.png'))]
data={}
for seq in COLOR:
    fr=load(seq); cut=fr[0::factor]
    tri={}; held={}
    for i in range(len(cut)-2):
        a,t,b=cut[i],cut[i+1],cut[i+2]
        if np.array_equal(a,b): continue
        for bl in BL:
            A,C=frames_at(a,b,bl,[0.5])[0.5]
            for s in SH:
                p=0.5*(s*A+(1-s)*a)+0.5*(s*C+(1-s)*b)
                tri[(bl,s)]=tri.get((bl,s),0)+((p-t)**2).sum()
        tri['hold']=tri.get('hold',0)+((0.5*a+0.5*b-t)**2).sum()
    for k in range(0,len(fr)-factor,factor):
        a,b=fr[k],fr[k+factor]
        same=np.array_equal(a,b)
        for bl in BL:
            fa=None if same else frames_at(a,b,bl,ts)
            for s in SH:
                for j,t in enumerate(ts):
                    tgt=fr[k+int(t*factor)]
                    if same: p=a
                    else:
                        A,C=fa[t]; p=(1-t)*(s*A+(1-s)*a)+t*(s*C+(1-s)*b)
                    held.setdefault((bl,s),[]).append(psnr(p,tgt))
        for t in ts:
            tgt=fr[k+int(t*factor)]; held.setdefault('hold',[]).append(psnr(a if same else (1-t)*a+t*b,tgt))
    data[seq]=(tri,{k:np.mean(v) for k,v in held.items()})
    print(seq,flush=True)
pickle.dump(data,open(f'cel_{factor}{"_syn" if SYN else ""}.pkl','wb'))
