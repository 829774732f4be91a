# Line art, the 1/2 frame: where the move x -> x + F(x)/2 folds (area change
# det(I + ∇F/2) of the flow blurred by `s` px, below `th`), several lines land
# on the same pixels; there take the second drawing moved back (C) instead of
# the first moved forward (A). Scores each moved drawing's ink by its source
# pixel's compression max(0, 1 - det), carried to the destination through the
# source coordinates of mv_with_src, and picks C (a) per tile with
# choose_by_scores, (b) per region without tiles: "A's source folds, C's does
# not", dilated by `r` px, pasted whole (values copied, never blended), also
# grown along where A and C disagree, or kept only where its border falls
# where A and C agree (no cut lines), (c) with the fb error of choose_tiles
# added to (a) or required by (b). Usage: fold_choice.py [s=1.5]
# [th=0.5] [r=4] [crops: folder for before/after PNGs of the worst fold]
from choose_tiles import *
def area(F,k=0.5,s=1.5):
    G=cv2.GaussianBlur(F,(0,0),s) if s>0 else F; d=lambda c,x,y: cv2.Sobel(G[...,c],cv2.CV_32F,x,y,ksize=3)/8
    return (1+k*d(0,1,0))*(1+k*d(1,0,1))-k*k*d(0,0,1)*d(1,1,0)
def region(A,C,fa,fc,r,grow=0,seam=0,th=0.99):
    # C pasted inside whole regions of "A folded, C not", dilated by r; with
    # grow, each region is extended through the connected A/C disagreement
    # it touches (at most grow px further); with seam, a region is kept only
    # where A and C agree (ink or paper) on that share of its border pixels
    disk=lambda n: cv2.getStructuringElement(cv2.MORPH_ELLIPSE,(2*n+1,2*n+1))
    M=cv2.dilate((fa&~fc).astype(np.uint8),disk(r))
    if grow:
        ia,ic=gray(A)<th,gray(C)<th; D=cv2.dilate((ia^ic).astype(np.uint8),disk(1))|M
        n,lab=cv2.connectedComponents(D); keep=np.zeros(n,bool); keep[np.unique(lab[M>0])]=True; keep[0]=False
        M=(keep[lab]&(cv2.dilate(M,disk(grow))>0)).astype(np.uint8)
    if seam:
        ag=(gray(A)<th)==(gray(C)<th); n,lab=cv2.connectedComponents(M); m=np.zeros(M.shape,bool)
        for j in range(1,n):
            R=(lab==j).astype(np.uint8); e=(cv2.dilate(R,disk(1))>0)&(R==0)
            if ag[e].mean()>=seam: m|=R>0
        M=m.astype(np.uint8)
    out=A.copy(); m=M>0; out[m]=C[m]; return out,m
if __name__ == '__main__':
    s=float(sys.argv[1]) if len(sys.argv)>1 else 1.5; th=float(sys.argv[2]) if len(sys.argv)>2 else 0.5
    r=int(sys.argv[3]) if len(sys.argv)>3 else 4; crops=sys.argv[4] if len(sys.argv)>4 else None
    V=['first','second','fb_tile']+[f'fold_tile{m}' for m in (0.05,0.1,0.2,0.4)]+['fb+4fold_tile','fb+8fold_tile',f'region{r}',f'region{r}+grow16',f'region{r}+grow32',f'region{r}+seam0.9',f'region{r}+seam0.97','region&fb','tile_oracle']
    tot={k:[] for k in V}
    for q,(kind,frac) in PICK.items():
        fr=load(q); c={k:[] for k in tot}; worst=(-1,)
        for i in range(0,len(fr)-2,2):
            a,b,t=fr[i],fr[i+2],fr[i+1]
            F=fl(a,b,kind,frac); B=fl(b,a,kind,frac)
            A,ax,ay=mv_with_src(a,F); C,cx,cy=mv_with_src(b,B)
            at=lambda e,x,y: cv2.remap(e.astype(np.float32),x,y,cv2.INTER_NEAREST)
            ea,ec=at(fb_error(F,B),ax,ay),at(fb_error(B,F),cx,cy)
            da,dc=at(area(F,0.5,s),ax,ay),at(area(B,0.5,s),cx,cy); ka,kc=np.maximum(0,1-da),np.maximum(0,1-dc)
            o={'first':A,'second':C,'fb_tile':choose_by_scores(A,C,ea,ec,32,1),'tile_oracle':tile_oracle(A,C,t,32)}
            for m in (0.05,0.1,0.2,0.4): o[f'fold_tile{m}']=choose_by_scores(A,C,ka,kc,32,m)
            for w in (4,8): o[f'fb+{w}fold_tile']=choose_by_scores(A,C,ea+w*ka,ec+w*kc,32,1)
            o[f'region{r}'],m0=region(A,C,da<th,dc<th,r)
            o[f'region{r}+grow16'],_=region(A,C,da<th,dc<th,r,16); o[f'region{r}+grow32'],_=region(A,C,da<th,dc<th,r,32)
            for e in (0.9,0.97): o[f'region{r}+seam{e}'],_=region(A,C,da<th,dc<th,r,0,e)
            o['region&fb'],_=region(A,C,(da<th)&(ea>ec+1),dc<th,r)
            for k in V: c[k].append(cd(o[k],t))
            # the worst fold: most of A's ink over folded source
            n=((gray(A)<0.99)&(da<th)).sum()
            if crops and n>worst[0]: worst=(n,q,i,a,b,t,A,C,o[f'region{r}'],o[f'region{r}+grow16'],m0,da<th)
        if crops:
            n,q,i,*ims,m0,fa=worst; K=cv2.blur((fa&(gray(ims[3])<0.99)).astype(np.float32),(48,48)); y,x=np.unravel_index(K.argmax(),K.shape)
            H,W=fa.shape; y0,x0=max(0,min(H-96,y-48)),max(0,min(W-96,x-48)); sl=(slice(y0,y0+96),slice(x0,x0+96))
            ims[-2]=ims[-2].copy(); ims[-2][m0&(gray(ims[-2])>=0.99)]=(1,0.85,0.85)  # region shown pink (the picture only)
            row=np.concatenate([np.pad(im[sl],((2,2),(2,2),(0,0)),constant_values=0.5) for im in ims],1)
            row=cv2.resize(row,None,fx=3,fy=3,interpolation=cv2.INTER_NEAREST)
            f=f'{crops}/fold_{q}_{i}.png'; cv2.imwrite(f,cv2.cvtColor((row*255).astype(np.uint8),cv2.COLOR_RGB2BGR))
            print('crop',f,'at',(y0,x0),'panels: first, second, truth, A, C, region, region+grow16 (pink: the region)')
        for k in tot: tot[k].append((np.mean(c[k])+1)/(BEST[q]+1))
        print(q,' '.join(f'{k}:{tot[k][-1]:.3f}' for k in tot),flush=True)
    for k,v in tot.items(): print(k,'mean5',f'{np.mean(v):.3f}')
