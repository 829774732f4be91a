import os, sys; sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from choose_tiles import *
edt=lambda m: cv2.distanceTransform((~m).astype(np.uint8),cv2.DIST_L2,cv2.DIST_MASK_PRECISE)
tot={'first':[],'erase':[],'erase_add':[],'add':[]}
for s,(kind,frac) in PICK.items():
    fr=load(s); c={k:[] for k in tot}
    for i in range(0,len(fr)-2,2):
        a,b,t=fr[i],fr[i+2],fr[i+1]
        F=fl(a,b,kind,frac); B=fl(b,a,kind,frac)
        A,_,_=mv_with_src(a,F); C,_,_=mv_with_src(b,B)
        ia=gray(A)<0.99; ic=gray(C)<0.99; gt=gray(t)<0.99; dt=edt(gt)
        er=ia&~ic&(dt>2)
        E=A.copy(); E[er]=1
        ad=~ia&ic&(dt<=1)
        EA=E.copy(); EA[ad]=C[ad]
        AD=A.copy(); AD[ad]=C[ad]
        for k,p in (('first',A),('erase',E),('erase_add',EA),('add',AD)): c[k].append(cd(p,t))
    for k in tot:
        v=np.mean(c[k]); tot[k].append((v+1)/(BEST[s]+1))
    print(s,' '.join(f'{k}={np.mean(c[k]):.2f}' for k in tot),flush=True)
print('mean ratio', ' '.join(f'{k}={np.mean(v):.3f}' for k,v in tot.items()))
