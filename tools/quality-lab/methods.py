from lab import *
def g8(im,sigma=0):
    g=gray(im)
    if sigma>0: g=cv2.GaussianBlur(g,(0,0),sigma)
    return np.clip(g*255+0.5,0,255).astype(np.uint8)
DIS=cv2.DISOpticalFlow_create(cv2.DISOPTICAL_FLOW_PRESET_MEDIUM)
def flow(a,b,sigma=0,dis=DIS):
    return dis.calc(g8(a,sigma),g8(b,sigma),None)
def warp(im,f,k):
    H,W=f.shape[:2]; x,y=np.meshgrid(np.arange(W,dtype=np.float32),np.arange(H,dtype=np.float32))
    return cv2.remap(im,x-k*f[...,0],y-k*f[...,1],cv2.INTER_LINEAR,borderMode=cv2.BORDER_CONSTANT,borderValue=(1,1,1))
def repeat(a,b): return a
def xfade(a,b): return 0.5*a+0.5*b
def flowavg(a,b,sigma=0):
    F=flow(a,b,sigma);B=flow(b,a,sigma)
    return 0.5*warp(a,F,0.5)+0.5*warp(b,B,0.5)
def splat(im,f,k):
    # forward-splat ink (1-im) of im along k*f, max at destination (nearest pixel)
    H,W=f.shape[:2]; ink=1-im
    y,x=np.nonzero(gray(ink)>0.004)
    tx=np.rint(x+k*f[y,x,0]).astype(int); ty=np.rint(y+k*f[y,x,1]).astype(int)
    ok=(tx>=0)&(tx<W)&(ty>=0)&(ty<H)
    out=np.zeros_like(im)
    for c in range(3):
        np.maximum.at(out[...,c],(ty[ok],tx[ok]),ink[y[ok],x[ok],c])
    return 1-out
def distfield(im,clip=30):
    line=(gray(im)<0.9).astype(np.uint8)
    d=cv2.distanceTransform(1-line,cv2.DIST_L2,5)
    return np.clip(255-d*255/clip,0,255).astype(np.uint8)
def flow_df(a,b,clip=30,dis=DIS):
    return dis.calc(distfield(a,clip),distfield(b,clip),None)
def dist_to_lines(im,th=0.9):
    line=(gray(im)<th).astype(np.uint8)
    return cv2.distanceTransform(1-line,cv2.DIST_L2,5)
def splat_sel(a,b,sigmas=(0,2,4,8),df=True,k=0.5,ret_flow=False):
    cands=[np.zeros(a.shape[:2]+(2,),np.float32)]
    for s in sigmas: cands.append(flow(a,b,s))
    if df: cands.append(flow_df(a,b)); cands.append(flow_df(a,b,10))
    D=dist_to_lines(b); H,W=D.shape
    x,y=np.meshgrid(np.arange(W,dtype=np.float32),np.arange(H,dtype=np.float32))
    costs=[]
    for f in cands:
        c=cv2.remap(D,x+f[...,0],y+f[...,1],cv2.INTER_LINEAR,borderMode=cv2.BORDER_CONSTANT,borderValue=1e3)
        c=cv2.GaussianBlur(c,(0,0),3)  # regional agreement
        costs.append(c)
    idx=np.argmin(np.stack(costs),0)
    F=np.take_along_axis(np.stack(cands),idx[None,...,None].repeat(2,-1),0)[0]
    if ret_flow: return F
    return splat(a,F,k)
def union(p,q): return np.minimum(p,q)
def splat_footprint(shape,fx,fy,ink,thr=0.2):
    # ink (N×3) lands at (fx, fy) on the 2×2 pixels whose bilinear weight
    # exceeds thr, max at each destination; returns the drawing (1 − ink).
    H,W=shape[:2]; out=np.zeros(shape,np.float32)
    x0=np.floor(fx).astype(int); y0=np.floor(fy).astype(int)
    for dx in (0,1):
        for dy in (0,1):
            tx=x0+dx; ty=y0+dy
            w=(1-np.abs(fx-tx))*(1-np.abs(fy-ty))
            ok=(tx>=0)&(tx<W)&(ty>=0)&(ty<H)&(w>thr)
            for c in range(3):
                np.maximum.at(out[...,c],(ty[ok],tx[ok]),ink[ok,c])
    return 1-out
def splat2(im,f,k):
    ink=1-im
    y,x=np.nonzero(gray(ink)>0.004)
    return splat_footprint(im.shape,x+k*f[y,x,0],y+k*f[y,x,1],ink[y,x])
