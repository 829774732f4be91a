import cv2, numpy as np, json, os, sys, glob
DATA='/work/shared/data'
def load(seq):
    fs=sorted(glob.glob(f'{DATA}/{seq}/*.png'))
    return [cv2.cvtColor(cv2.imread(f),cv2.COLOR_BGR2RGB).astype(np.float32)/255 for f in fs]
def gray(im): return im@np.array([0.299,0.587,0.114],np.float32)
def cd(p,t,th=0.99):
    gp,gt=gray(p)<th,gray(t)<th
    H,W=gt.shape; diag=np.hypot(H,W); n=H*W*diag
    def s(x,o):
        if x.sum()==0: return o.sum()*diag
        d=cv2.distanceTransform((~x).astype(np.uint8),cv2.DIST_L2,cv2.DIST_MASK_PRECISE)
        return d[o].sum()
    return (s(gp,gt)+s(gt,gp))/n*0.5*1e5
def psnr(p,t):
    m=((p.astype(np.float64)-t)**2).mean()
    return 100 if m<=0 else min(100,10*np.log10(1/m))
def info(seq): return json.load(open(f'{DATA}/{seq}/info.json'))
SEQS=sorted(os.path.basename(d) for d in glob.glob(DATA+'/*') if os.path.isdir(d))
LINE=[s for s in SEQS if info(s)['style'].startswith('lineart')]
COLOR=[s for s in SEQS if s not in LINE]
def evaluate(method, seqs, verbose=False):
    res={}
    for s in seqs:
        fr=load(s); c=[];p=[]
        for k in range(0,len(fr)-2,2):
            a,b,t=fr[k],fr[k+2],fr[k+1]
            pr=a.copy() if np.array_equal(a,b) else method(a,b)
            c.append(cd(pr,t)); p.append(psnr(pr,t))
        res[s]=(np.mean(c),np.mean(p))
        if verbose: print(s,res[s],flush=True)
    return res
BEST={'kgr_bw_hero_bar': 165.6, 'kgr_bw_hero_run': 118.8, 'kgr_egypt_hero_run_ink': 43.0, 'supertux_snowman_walk_ink': 33.7, 'synfig_eye_blink_ink': 26.1, 'synfig_eye_open_ink': 1.8, 'synfig_kid_idle_ink': 0.1}
def report(name,r):
    ratios={k:(v[0]+1)/(BEST[k]+1) for k,v in r.items() if k in BEST}
    print(f'{name:28s} mean ratio {np.mean(list(ratios.values())):.3f} ', ' '.join(f'{k[:14]}={r[k][0]:.1f}({ratios[k]:.2f})' for k in ratios),flush=True)
