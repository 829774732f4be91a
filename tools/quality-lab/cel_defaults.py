# Colour: what calibration sees and what each (blur, warp share) scores on the
# held-out frames, cels moved forward as in the product, at factor 2 or 4;
# writes cel_FACTOR[_syn].pkl for cel_policies.py. With a folder of
# sequences made by make-synthetic-sequence (cel_* inside), those instead.
# Usage: cel_defaults.py FACTOR [SYNTHETIC_DIR]
import sys
import pickle
from cels_forward import *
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
