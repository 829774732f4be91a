# Line art, the 1/2 frame: per tile of T px, keep the first drawing's moved
# lines or the second's (moved back), whichever's flow is more consistent
# forward-backward (mean |F(p) + B(p + F(p))| over the tile's moved ink,
# the second's taken only when lower by `margin` px). Also prints the
# ceiling of any such choice: tiles picked by their chamfer terms against
# the real inbetween. Usage: choose_tiles.py [T=32] [margin=1]
from methods import *
from inverse_warp import invert_flow, fill
PICK={'kgr_bw_hero_bar':('blur',0.01),'kgr_bw_hero_run':('blur',0.01),'supertux_snowman_walk_ink':('df',0),
      'synfig_eye_blink_ink':('blur',0.01),'synfig_eye_open_ink':('blur',0.02)}
def mv_with_src(a,F,k=0.5,tol=2.0):
    H,W=F.shape[:2]
    S,have=invert_flow(a,F,k); S,m=fill(S,have,[1,2,4])
    sx=S[...,0].astype(np.float32); sy=S[...,1].astype(np.float32)
    out=cv2.remap(a,sx,sy,cv2.INTER_NEAREST,borderMode=cv2.BORDER_CONSTANT,borderValue=(1,1,1))
    fx=cv2.remap(F[...,0],sx,sy,cv2.INTER_LINEAR); fy=cv2.remap(F[...,1],sx,sy,cv2.INTER_LINEAR)
    yy,xx=np.mgrid[0:H,0:W]
    err=np.hypot(sx+k*fx-xx,sy+k*fy-yy); bad=(err>tol)|(m==0); out[bad]=1
    return out,sx,sy
def fb_error(F,B):
    H,W=F.shape[:2]; yy,xx=np.mgrid[0:H,0:W].astype(np.float32)
    bx=cv2.remap(B[...,0],xx+F[...,0],yy+F[...,1],cv2.INTER_LINEAR,borderMode=cv2.BORDER_REPLICATE)
    by=cv2.remap(B[...,1],xx+F[...,0],yy+F[...,1],cv2.INTER_LINEAR,borderMode=cv2.BORDER_REPLICATE)
    return np.hypot(F[...,0]+bx,F[...,1]+by)
def fl(a,b,kind,frac):
    return flow(a,b,frac*min(a.shape[:2])) if kind=='blur' else flow_df(a,b)
def choose_by_scores(A,C,ea,ec,T,margin,th=0.99):
    # per tile of T px: the second drawing's moved lines where their mean
    # score (over its ink) is lower than the first's by more than margin
    ia=gray(A)<th; ic=gray(C)<th; out=A.copy(); H,W=ia.shape
    for y in range(0,H,T):
        for x in range(0,W,T):
            sl=(slice(y,y+T),slice(x,x+T))
            na,nc=ia[sl].sum(),ic[sl].sum()
            if na==0 and nc==0: continue
            sa=ea[sl][ia[sl]].mean() if na else 0; sc=ec[sl][ic[sl]].mean() if nc else 0
            if nc and sc+margin<sa: out[sl]=C[sl]
    return out
def tile_oracle(A,C,t,T,th=0.99):
    # The ceiling: the same tiles picked by their local chamfer terms
    # against the real inbetween (uses the answer; not a method).
    edt=lambda m: cv2.distanceTransform((~m).astype(np.uint8),cv2.DIST_L2,cv2.DIST_MASK_PRECISE)
    ia=gray(A)<th; ic=gray(C)<th; gt=gray(t)<th
    dt,dA,dC=edt(gt),edt(ia),edt(ic); best=A.copy(); H,W=ia.shape
    for y in range(0,H,T):
        for x in range(0,W,T):
            sl=(slice(y,y+T),slice(x,x+T))
            la=dt[sl][ia[sl]].sum()+dA[sl][gt[sl]].sum(); lc=dt[sl][ic[sl]].sum()+dC[sl][gt[sl]].sum()
            if lc<la: best[sl]=C[sl]
    return best
if __name__ == '__main__':
    T=int(sys.argv[1]) if len(sys.argv)>1 else 32; margin=float(sys.argv[2]) if len(sys.argv)>2 else 1.0
    tot={'first':[],'fb_tile':[],'tile_oracle':[]}
    for s,(kind,frac) in PICK.items():
        fr=load(s); c={k:[] for k in tot}
        for i in range(0,len(fr)-2,2):
            a,b,t=fr[i],fr[i+2],fr[i+1]
            F=fl(a,b,kind,frac); B=fl(b,a,kind,frac)
            A,ax,ay=mv_with_src(a,F); C,cx,cy=mv_with_src(b,B)
            ea=cv2.remap(fb_error(F,B),ax,ay,cv2.INTER_NEAREST); ec=cv2.remap(fb_error(B,F),cx,cy,cv2.INTER_NEAREST)
            out=choose_by_scores(A,C,ea,ec,T,margin)
            c['first'].append(cd(A,t)); c['fb_tile'].append(cd(out,t)); c['tile_oracle'].append(cd(tile_oracle(A,C,t,T),t))
        for k in tot:
            r=(np.mean(c[k])+1)/(BEST[s]+1); tot[k].append(r)
        print(s,' '.join(f'{k}:{tot[k][-1]:.3f}' for k in tot),flush=True)
    for k,v in tot.items(): print(k,'mean5',f'{np.mean(v):.3f}')
