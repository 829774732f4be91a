# Line art: instead of splatting ink pixels (which leaves gaps where the
# flow stretches a line), splat the flow itself to the middle, fill the
# destinations nothing landed on from their neighbours, and sample the
# first drawing backward along that inverted flow. A destination keeps the
# sampled ink only if the source pixel it samples moves (by its own flow)
# to within `tol` px of it: that rejects the ghost a hole would otherwise
# sample where a moving line used to be.
import sys
from methods import *
PICK={'kgr_bw_hero_bar':('blur',0.01),'kgr_bw_hero_run':('blur',0.01),'supertux_snowman_walk_ink':('df',0),
      'synfig_eye_blink_ink':('blur',0.01),'synfig_eye_open_ink':('df',0)}

def invert_flow(a,F,k):
    H,W=F.shape[:2]
    y,x=np.mgrid[0:H,0:W]
    tx=np.rint(x+k*F[...,0]).astype(int).ravel(); ty=np.rint(y+k*F[...,1]).astype(int).ravel()
    ok=(tx>=0)&(tx<W)&(ty>=0)&(ty<H)
    # ink lands on top of paper: write in order of increasing ink, last wins
    ink=(1-gray(a)).ravel()
    order=np.argsort(ink[ok],kind='stable')
    src=np.nonzero(ok)[0][order]
    G=np.zeros((H*W,2),np.float32); have=np.zeros(H*W,np.float32)
    dst=ty[src]*W+tx[src]
    G[dst,0]=x.ravel()[src]; G[dst,1]=y.ravel()[src]; have[dst]=1
    return G.reshape(H,W,2),have.reshape(H,W)

def fill(G,have,sigmas=(1,2,4,8,16,32)):
    # normalized convolution, growing until every hole has a value
    out=G.copy(); m=have.copy()
    for s in sigmas:
        if m.min()>0: break
        w=cv2.GaussianBlur(have,(0,0),s)
        gx=cv2.GaussianBlur(G[...,0]*have,(0,0),s); gy=cv2.GaussianBlur(G[...,1]*have,(0,0),s)
        new=(m==0)&(w>1e-3)
        out[new,0]=gx[new]/w[new]; out[new,1]=gy[new]/w[new]; m[new]=1
    return out,m

def inverse_warp(a,F,k=0.5,tol=1.5,rel=0.0,maxsigma=32,nearest=0):
    H,W=F.shape[:2]
    S,have=invert_flow(a,F,k)   # source coordinates per destination
    S,m=fill(S,have,[x for x in (1,2,4,8,16,32) if x<=maxsigma])
    sx=S[...,0].astype(np.float32); sy=S[...,1].astype(np.float32)
    out=cv2.remap(a,sx,sy,cv2.INTER_NEAREST if nearest else cv2.INTER_LINEAR,borderMode=cv2.BORDER_CONSTANT,borderValue=(1,1,1))
    fx=cv2.remap(F[...,0],sx,sy,cv2.INTER_LINEAR); fy=cv2.remap(F[...,1],sx,sy,cv2.INTER_LINEAR)
    yy,xx=np.mgrid[0:H,0:W]
    err=np.hypot(sx+k*fx-xx,sy+k*fy-yy)
    bad=(err>np.maximum(tol,rel*k*np.hypot(fx,fy)))|(m==0)
    out[bad]=1
    return out

if __name__=='__main__':
    tols=[tuple(float(v) for v in t.split(',')) for t in sys.argv[1:]] or [(1.0,0.0)]
    res={'splat2':[]}; res.update({f'inv{t}':[] for t in tols})
    for s,(kind,frac) in PICK.items():
        fr=load(s); H,W=fr[0].shape[:2]; sig=frac*min(H,W)
        c={k:[] for k in res}
        for i in range(0,len(fr)-2,2):
            a,b,t=fr[i],fr[i+2],fr[i+1]
            f=flow(a,b,sig) if kind=='blur' else flow_df(a,b)
            c['splat2'].append(cd(splat2(a,f,0.5),t))
            for tl in tols: c[f'inv{tl}'].append(cd(inverse_warp(a,f,0.5,*tl),t))
        for k in res:
            r=(np.mean(c[k])+1)/(BEST[s]+1); res[k].append(r)
        print(s,' '.join(f'{k}:{res[k][-1]:.3f}' for k in res),flush=True)
    for k,v in res.items(): print(k,'mean5',f'{np.mean(v):.3f}')
