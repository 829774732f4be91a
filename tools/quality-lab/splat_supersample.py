import sys
from methods import *
PICK={'kgr_bw_hero_bar':('blur',0.01),'kgr_bw_hero_run':('blur',0.01),'supertux_snowman_walk_ink':('df',0),
      'synfig_eye_blink_ink':('blur',0.01),'synfig_eye_open_ink':('df',0)}
def splat_ss(im,f,k,n=2,thr=0.2):
    H,W=f.shape[:2]
    # sample source at 1/n px spacing (bilinear), splat each sample with a 2x2 footprint
    ys=(np.arange(H*n,dtype=np.float32)+0.5)/n-0.5; xs=(np.arange(W*n,dtype=np.float32)+0.5)/n-0.5
    X,Y=np.meshgrid(xs,ys)
    imu=cv2.remap(im,X,Y,cv2.INTER_LINEAR,borderMode=cv2.BORDER_REPLICATE)
    fu=cv2.remap(f,X,Y,cv2.INTER_LINEAR,borderMode=cv2.BORDER_REPLICATE)
    ink=1-imu
    yy,xx=np.nonzero(gray(ink)>0.004)
    return splat_footprint(im.shape,X[yy,xx]+k*fu[yy,xx,0],Y[yy,xx]+k*fu[yy,xx,1],ink[yy,xx],thr)
V={'splat2':lambda a,f: splat2(a,f,0.5),'ss2':lambda a,f: splat_ss(a,f,0.5,2),'ss2_t35':lambda a,f: splat_ss(a,f,0.5,2,0.35),'ss1_t35':lambda a,f: splat_ss(a,f,0.5,1,0.35)}
res={k:[] for k in V}
for s,(kind,frac) in PICK.items():
    fr=load(s); H,W=fr[0].shape[:2]; sig=frac*min(H,W)
    F=(lambda a,b: flow(a,b,sig)) if kind=='blur' else flow_df
    fl=[(fr[i],fr[i+2],fr[i+1],F(fr[i],fr[i+2])) for i in range(0,len(fr)-2,2)]
    for name,m in V.items():
        r=(np.mean([cd(m(a,f),t) for a,b,t,f in fl])+1)/(BEST[s]+1); res[name].append(r)
        print(s,name,f'{r:.3f}',flush=True)
for k,v in res.items(): print(k,'mean5',f'{np.mean(v):.3f}')
