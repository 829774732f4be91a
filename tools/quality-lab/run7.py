from methods import *
def sig(a): return max(1.5, min(a.shape[:2])*0.01)
def fb_gate(a,b,th=2.0,scale=1.0):
    s=sig(a); F=flow(a,b,s); B=flow(b,a,s)
    # forward-backward error at each pixel of a
    Bw=warp(B, -F, 1.0) if False else None
    H,W=F.shape[:2]; x,y=np.meshgrid(np.arange(W,dtype=np.float32),np.arange(H,dtype=np.float32))
    Bs=cv2.remap(B,x+F[...,0],y+F[...,1],cv2.INTER_LINEAR,borderMode=cv2.BORDER_REPLICATE)
    err=np.linalg.norm(F+Bs,axis=-1)
    mag=np.linalg.norm(F,axis=-1)
    ok=(err< th+0.1*mag*scale).astype(np.float32)
    return splat2(a,F*ok[...,None],0.5)
V={
 'base':lambda a,b: splat2(a,flow(a,b,sig(a)),0.5),
 'fb2':lambda a,b: fb_gate(a,b,2),
 'fb5':lambda a,b: fb_gate(a,b,5),
 'fb1_s3':lambda a,b: fb_gate(a,b,1,3),
}
import sys
for n in (sys.argv[1:] or V):
    report(n,evaluate(V[n],LINE))
