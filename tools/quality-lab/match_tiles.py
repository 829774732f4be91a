# Line art, the 1/2 frame: per tile of T px, keep the first drawing's moved
# lines or the second's (moved back), whichever drawing's own flow carries its
# lines closer onto the other drawing's lines (image space, where
# choose_tiles.py compares the two flows); the second's only when lower by
# `margin` px. Also prints the hindsight ceiling of such a choice.
# Usage: match_tiles.py [T=32] [margin=0.5]
from snap import *
from choose_tiles import choose_by_scores, tile_oracle
def dt(mask): return cv2.distanceTransform((~mask).astype(np.uint8),cv2.DIST_L2,cv2.DIST_MASK_PRECISE)
def src_err(a,b,F,th=0.99):
    # for each pixel p of a: distance from p+F(p) to b's nearest ink (0 where a is paper)
    H,W=a.shape[:2]; yy,xx=np.mgrid[0:H,0:W].astype(np.float32)
    d=cv2.remap(dt(gray(b)<th),xx+F[...,0],yy+F[...,1],cv2.INTER_LINEAR,borderMode=cv2.BORDER_REPLICATE)
    return d
T=int(sys.argv[1]) if len(sys.argv)>1 else 32; margin=float(sys.argv[2]) if len(sys.argv)>2 else 0.5
tot={'first':[],'match':[],'oracle':[]}
for s,(kind,frac) in PICK.items():
    fr=load(s); c={k:[] for k in tot}
    for i in range(0,len(fr)-2,2):
        a,b,t=fr[i],fr[i+2],fr[i+1]
        F=fl(a,b,kind,frac); B=fl(b,a,kind,frac)
        A,ax,ay=mv_with_src(a,F); C,cx,cy=mv_with_src(b,B)
        ea=cv2.remap(src_err(a,b,F),ax,ay,cv2.INTER_NEAREST); ec=cv2.remap(src_err(b,a,B),cx,cy,cv2.INTER_NEAREST)
        out=choose_by_scores(A,C,ea,ec,T,margin)
        c['first'].append(cd(A,t)); c['match'].append(cd(out,t)); c['oracle'].append(cd(tile_oracle(A,C,t,T),t))
    for k in tot: tot[k].append((np.mean(c[k])+1)/(BEST[s]+1))
    print(f'{s:28s}',' '.join(f'{k}:{tot[k][-1]:.3f}' for k in tot),flush=True)
for k,v in tot.items(): print(k,'mean5',f'{np.mean(v):.3f}')
