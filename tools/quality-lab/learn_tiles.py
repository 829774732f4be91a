# Line art, the 1/2 frame: a learned per-tile choice between the first
# drawing's moved lines (A) and the second's moved back (C). Trained only on
# synthetic sequences (never ../shared/data): per T px tile, cheap features
# seen without the answer (A's and C's ink, fb error, fold compression, how
# far each drawing's flow carries its lines from the other's, the chamfer of
# A against C, flow size, ink lost by the move) and the tile_oracle label (C
# where its local chamfer terms against the real inbetween are lower),
# weighted by the difference of those terms (capped at its 99th centile).
# Fits a weighted logistic regression (features, or with their pairwise
# products; L2) and boosted depth-2 trees, numpy only, deterministic; prints
# accuracy on held-out synthetic seeds (next to the fb rule of
# choose_tiles.py), then applies the models to the five moving line-art
# sequences as choose_tiles.py does (C only where p(C better) > 0.5, 0.6,
# 0.7; "/both": trained and applied only on tiles where A and C both have
# ink, as fb_tile). Training set, from the repo root (seeds
# 10-39 motion 0.02-0.06, 40-54 motion 0.08-0.12 for walk-cycle sized moves;
# 35-39 and 50-54 held out; --scan is left out: its paper grain is < 0.99):
#   for s in $(seq 10 54); do if [ $s -lt 40 ]; then m=$(echo "0.02 0.03 0.04 0.05 0.06" | cut -d' ' -f$((s%5+1)))
#     else m=$(echo "0.08 0.10 0.12" | cut -d' ' -f$((s%3+1))); fi; z=$((s%2 ? 384 : 512))
#     build/tools/make-synthetic-sequence /tmp/learn_tiles_syn/s$s --seed $s --style line --motion $m --size $z; done
# Usage: learn_tiles.py [SYNDIR=/tmp/learn_tiles_syn] [T=32]
# (features cached in SYNDIR/features_T.npz; delete it after changing them)
from fold_choice import *
SYN=sys.argv[1] if len(sys.argv)>1 else '/tmp/learn_tiles_syn'; T=int(sys.argv[2]) if len(sys.argv)>2 else 32
HOLD=list(range(35,40))+list(range(50,55))
def loadf(d):
    return [cv2.cvtColor(cv2.imread(f),cv2.COLOR_BGR2RGB).astype(np.float32)/255 for f in sorted(glob.glob(f'{d}/*.png'))]
def edt(m): return cv2.distanceTransform((~m).astype(np.uint8),cv2.DIST_L2,cv2.DIST_MASK_PRECISE)
def src_err(a,b,F,th=0.99):
    # match_tiles.py: for each pixel p of a, distance from p+F(p) to b's nearest ink
    H,W=a.shape[:2]; yy,xx=np.mgrid[0:H,0:W].astype(np.float32)
    return cv2.remap(edt(gray(b)<th),xx+F[...,0],yy+F[...,1],cv2.INTER_LINEAR,borderMode=cv2.BORDER_REPLICATE)
NAMES=['logna','lognc','inkdiff','fbA','fbC','fbdiff','foldA','foldC','folddiff','matchA','matchC','matchdiff',
       'AtoC','CtoA','ACdiff','flowA','flowC','lostA','lostC','lostdiff','fbimg','flowimg']
def triplet(a,b,kind,frac,th=0.99):
    # A, C and per tile (y, x, features) for one triplet
    F=fl(a,b,kind,frac); B=fl(b,a,kind,frac)
    A,ax,ay=mv_with_src(a,F); C,cx,cy=mv_with_src(b,B)
    at=lambda e,x,y: cv2.remap(e.astype(np.float32),x,y,cv2.INTER_NEAREST)
    fa,fc=fb_error(F,B),fb_error(B,F)
    ea,ec=at(fa,ax,ay),at(fc,cx,cy)
    ka,kc=at(np.maximum(0,1-area(F)),ax,ay),at(np.maximum(0,1-area(B)),cx,cy)
    ma,mc=at(src_err(a,b,F),ax,ay),at(src_err(b,a,B),cx,cy)
    ga,gc=at(np.hypot(F[...,0],F[...,1]),ax,ay),at(np.hypot(B[...,0],B[...,1]),cx,cy)
    ia,ic=gray(A)<th,gray(C)<th; dA,dC=np.minimum(edt(ia),32),np.minimum(edt(ic),32)
    # ink the move sampled but rejected (mv_with_src's tolerance or holes)
    la_=(at(gray(a),ax,ay)<th)&~ia; lc_=(at(gray(b),cx,cy)<th)&~ic
    g=[float(fa[gray(a)<th].mean()) if (gray(a)<th).any() else 0.0, float(np.hypot(F[...,0],F[...,1]).mean())]
    H,W=ia.shape; rows=[]
    for y in range(0,H,T):
        for x in range(0,W,T):
            sl=(slice(y,y+T),slice(x,x+T)); A_,C_=ia[sl],ic[sl]; na,nc=A_.sum(),C_.sum()
            if na==0 and nc==0: continue
            m=lambda e,k,n: float(e[sl][k].mean()) if n else 0.0
            sa,sc=m(ea,A_,na),m(ec,C_,nc); qa,qc=m(ka,A_,na),m(kc,C_,nc); ra,rc=m(ma,A_,na),m(mc,C_,nc)
            u,v=m(dC,A_,na),m(dA,C_,nc); lA,lC=la_[sl].sum()/(na+1),lc_[sl].sum()/(nc+1)
            rows.append((y,x,[np.log1p(na),np.log1p(nc),(na-nc)/(na+nc+1),sa,sc,sa-sc,qa,qc,qa-qc,ra,rc,ra-rc,
                              u,v,u-v,m(ga,A_,na),m(gc,C_,nc),lA,lC,lA-lC]+g))
    return A,C,ea,ec,rows
def labels(A,C,t,rows,th=0.99):
    # tile_oracle's terms: (la - lc), > 0 where C is better
    ia,ic,gt=gray(A)<th,gray(C)<th,gray(t)<th; dt_,dA,dC=edt(gt),edt(ia),edt(ic)
    out=[]
    for y,x,_ in rows:
        sl=(slice(y,y+T),slice(x,x+T))
        out.append(dt_[sl][ia[sl]].sum()+dA[sl][gt[sl]].sum()-dt_[sl][ic[sl]].sum()-dC[sl][gt[sl]].sum())
    return out
def build():
    f=f'{SYN}/features_{T}.npz'
    if os.path.exists(f): return dict(np.load(f))
    X,D,S,I,CD=[],[],[],[],[]
    for d in sorted(glob.glob(f'{SYN}/s*')):
        s=int(os.path.basename(d)[1:]); fr=loadf(d)
        for i in range(len(fr)-2):
            a,b,t=fr[i],fr[i+2],fr[i+1]
            A,C,ea,ec,rows=triplet(a,b,'blur',0.01)
            X+= [r[2] for r in rows]; D+=labels(A,C,t,rows); S+=[s]*len(rows); I+=[i]*len(rows)
        print('features',d,len(X),flush=True)
    r=dict(X=np.array(X,np.float64),D=np.array(D),S=np.array(S),I=np.array(I)); np.savez(f,**r); return r
# ---- models (numpy only)
def prods(Z): n=Z.shape[1]; return np.hstack([Z]+[Z[:,i:i+1]*Z[:,i:] for i in range(n)])
class Logistic:
    def __init__(s,lam=1e-3,pairs=True): s.lam,s.pairs=lam,pairs
    def feats(s,X):
        Z=(X-s.mu)/s.sd; Z=prods(Z) if s.pairs else Z
        return np.hstack([np.ones((len(Z),1)),(Z-s.mu2)/s.sd2])
    def fit(s,X,y,w):
        s.mu,s.sd=X.mean(0),X.std(0)+1e-9; Z=(X-s.mu)/s.sd; Z=prods(Z) if s.pairs else Z
        s.mu2,s.sd2=Z.mean(0),Z.std(0)+1e-9; Z=s.feats(X); w=w/w.mean(); b=np.zeros(Z.shape[1])
        R=s.lam*len(Z)*np.eye(len(b)); R[0,0]=0
        for _ in range(30):  # Newton / IRLS
            p=1/(1+np.exp(-np.clip(Z@b,-30,30))); g=Z.T@(w*(p-y))+R@b
            Hs=(Z*(w*p*(1-p))[:,None]).T@Z+R; step=np.linalg.solve(Hs,g); b-=step
            if np.abs(step).max()<1e-6: break
        s.b=b; return s
    def p(s,X): return 1/(1+np.exp(-np.clip(s.feats(X)@s.b,-30,30)))
class Trees:
    # gradient-boosted depth-2 trees on quantile bins, logistic loss, weighted
    def __init__(s,n=150,lr=0.1,bins=32,minw=20.0): s.n,s.lr,s.nb,s.minw=n,lr,bins,minw
    def bin(s,X): return np.stack([np.searchsorted(s.edges[j],X[:,j],side='right') for j in range(X.shape[1])],1)
    def split(s,Bn,g,h,idx):
        best=(0,None,None)
        if len(idx)<2: return best
        G0,H0=g[idx].sum(),h[idx].sum()
        for j in range(Bn.shape[1]):
            cg=np.cumsum(np.bincount(Bn[idx,j],g[idx],s.nb+1)); ch=np.cumsum(np.bincount(Bn[idx,j],h[idx],s.nb+1))
            ok=(ch>s.minw)&(H0-ch>s.minw)
            if not ok.any(): continue
            gain=np.where(ok,cg**2/(ch+1e-9)+(G0-cg)**2/(H0-ch+1e-9)-G0**2/H0,-1); k=int(gain.argmax())
            if gain[k]>best[0]: best=(gain[k],j,k)
        return best
    def fit(s,X,y,w):
        s.edges=[np.unique(np.quantile(X[:,j],np.linspace(0,1,s.nb+1)[1:-1])) for j in range(X.shape[1])]
        Bn=s.bin(X); w=w/w.mean(); F=np.zeros(len(X)); s.trees=[]; s.gain=np.zeros(X.shape[1])
        for _ in range(s.n):
            p=1/(1+np.exp(-F)); g=w*(p-y); h=w*p*(1-p); idx=np.arange(len(X))
            _,j,k=s.split(Bn,g,h,idx)
            if j is None: break
            s.gain[j]+=_; L=idx[Bn[:,j]<=k]; R=idx[Bn[:,j]>k]; node=[j,k]
            for part in (L,R):
                gn,jj,kk=s.split(Bn,g,h,part)
                if jj is None: leaves=[part]; node.append((None,None,[-g[part].sum()/(h[part].sum()+1)]))
                else:
                    s.gain[jj]+=gn; a,c=part[Bn[part,jj]<=kk],part[Bn[part,jj]>kk]
                    node.append((jj,kk,[-g[a].sum()/(h[a].sum()+1),-g[c].sum()/(h[c].sum()+1)]))
            s.trees.append(node); F+=s.lr*s.raw1(node,Bn)
        return s
    def raw1(s,node,Bn):
        j,k,L,R=node; out=np.zeros(len(Bn)); left=Bn[:,j]<=k
        for m,(jj,kk,v) in ((left,L),(~left,R)):
            if jj is None: out[m]=v[0]
            else: out[m]=np.where(Bn[m,jj]<=kk,v[0],v[1])
        return out
    def p(s,X):
        Bn=s.bin(X); return 1/(1+np.exp(-s.lr*sum(s.raw1(n,Bn) for n in s.trees)))
def fbrule(X,margin=1.0):
    # choose_tiles.py's fb_tile: C where it has ink and sc + margin < sa
    return ((X[:,NAMES.index('lognc')]>0)&(X[:,NAMES.index('fbC')]+margin<X[:,NAMES.index('fbA')])).astype(float)
def paste(A,C,rows,pc):
    out=A.copy()
    for (y,x,_),q in zip(rows,pc):
        if q: out[y:y+T,x:x+T]=C[y:y+T,x:x+T]
    return out
def both(X): return (X[:,NAMES.index('logna')]>0)&(X[:,NAMES.index('lognc')]>0)
def run(R,hold=HOLD):
    # train on R (build()'s arrays) less the seeds in hold, print held-out accuracy and the shared table
    X,D,S=R['X'],R['D'],R['S']; keep=D!=0; X,D,S=X[keep],D[keep],S[keep]
    y=(D>0).astype(float); w=np.abs(D); tr=~np.isin(S,hold); te=~tr; bo=both(X)
    print(f'tiles: train {tr.sum()} ({len(np.unique(S[tr]))} seqs), held out {te.sum()} ({len(np.unique(S[te]))} seqs: seeds {list(hold)}), C better on {y[tr].mean():.2f} of train tiles ({(w*y)[tr].sum()/w[tr].sum():.2f} by weight); both A and C inked on {bo.mean():.2f} ({(w*bo).sum()/w.sum():.2f} by weight)')
    wc=np.minimum(w,np.quantile(w[tr],0.99))
    # "/both": trained and applied only where A and C both have ink in the
    # tile (as fb_tile, which never blanks a tile nor fills an empty one)
    M={}
    for k,mk in (('logistic',lambda: Logistic(1e-3,False)),('logistic_pairs',lambda: Logistic(1e-3,True)),('trees',lambda: Trees())):
        M[k]=(mk().fit(X[tr],y[tr],wc[tr]),False); M[k+'/both']=(mk().fit(X[tr&bo],y[tr&bo],wc[tr&bo]),True)
    def pC(k,X,th):
        m,b=M[k]; q=m.p(X)>th
        return q&both(X) if b else q
    # held-out: accuracy (plain, weighted by |la - lc|) and the chamfer terms it saves, as a share of the oracle's
    def held(name,pc):
        ok=(pc>0.5)==(y>0.5); acc=ok[te].mean(); wacc=(w*ok)[te].sum()/w[te].sum(); gain=(D*(pc>0.5))[te].sum()/(D*(D>0))[te].sum()
        print(f'held-out {name:24s} acc {acc:.3f} weighted acc {wacc:.3f} share of the oracle gain {gain:+.3f}',flush=True)
    held('always A',np.zeros(len(y))); held('fb_tile',fbrule(X))
    for k in M:
        for th in (0.5,0.6,0.7): held(f'{k} >{th}',pC(k,X,th))
    for k in ('trees','trees/both'):
        g=M[k][0].gain; o=np.argsort(-g); print(f'{k}: split gain share',' '.join(f'{NAMES[j]}:{g[j]/g.sum():.2f}' for j in o[:10]))
    for k in ('logistic','logistic/both'):
        b=M[k][0].b[1:]; o=np.argsort(-np.abs(b)); print(f'{k}: standardized coefficients (+: C)',' '.join(f'{NAMES[j]}:{b[j]:+.2f}' for j in o[:10]))
    # the five moving shared sequences, as choose_tiles.py's main loop
    V=['first','fb_tile']+[f'{k} >{th}' for k in M for th in (0.5,0.6,0.7)]+['tile_oracle']
    tot={k:[] for k in V}
    for s,(kind,frac) in PICK.items():
        fr=load(s); c={k:[] for k in tot}
        for i in range(0,len(fr)-2,2):
            a,b,t=fr[i],fr[i+2],fr[i+1]
            A,C,ea,ec,rows=triplet(a,b,kind,frac); Xs=np.array([r[2] for r in rows])
            c['first'].append(cd(A,t)); c['fb_tile'].append(cd(choose_by_scores(A,C,ea,ec,T,1.0),t)); c['tile_oracle'].append(cd(tile_oracle(A,C,t,T),t))
            for k in M:
                for th in (0.5,0.6,0.7): c[f'{k} >{th}'].append(cd(paste(A,C,rows,pC(k,Xs,th)),t))
        for k in tot: tot[k].append((np.mean(c[k])+1)/(BEST[s]+1))
        print('done',s,flush=True)
    print(f'{"":26s} mean5  '+' '.join(f'{s[:12]:>12s}' for s in PICK))
    for k,v in tot.items(): print(f'{k:26s} {np.mean(v):.3f}  '+' '.join(f'{x:12.3f}' for x in v))
if __name__=='__main__': run(build())
