# Line art, the 1/2 frame: does learn_tiles.py's chooser fail on the shared
# sequences because its synthetic training scenes never make lines appear or
# disappear? Renders (cv2, anti-aliased black lines 2-4 px on white, 384 or
# 512 px, 17 frames, numpy default_rng(seed)) scenes where they do: eyes that
# blink (the upper lid arc comes down over 2-4 frames, the iris and pupil go
# behind it, stay 0-3 frames, come back over 2-4), mouths that open and shut
# (a teeth line appears when wide open), figures whose arms and legs swing
# past each other and behind the torso (lines cut and uncut where they
# cross), hands whose fingers curl into the palm and vanish; each group
# drifts 0.5-3% of the frame a frame and turns a little. Then trains
# learn_tiles.py's models (same features, labels, weights, thresholds) on
# (a) learn_tiles' synthetic set plus these, (b) these alone, and prints its
# held-out synthetic accuracy and its table on the five moving shared
# sequences (never trained on).
# Usage: blink_scenes.py render [OUT=/tmp/blink_syn] [seeds=100-139]
#        blink_scenes.py learn [OUT=/tmp/blink_syn] [SYN=/tmp/learn_tiles_syn] [a|b|ab]
# (held out: the last 6 blink seeds; features cached as in learn_tiles.py)
import sys, os
import numpy as np, cv2
SH=16  # drawing sub-pixel shift (4 bits)
def aff(p,c,ang,s=1.0):
    # local points (N,2) about the origin -> rotated by ang, scaled, at c
    ca,sa=np.cos(ang),np.sin(ang); return np.stack([c[0]+s*(ca*p[:,0]-sa*p[:,1]),c[1]+s*(sa*p[:,0]+ca*p[:,1])],1)
def ip(p): return np.round(np.asarray(p)*SH).astype(np.int32).reshape(-1,1,2)
def line(im,p,lw,closed=False,col=0): cv2.polylines(im,[ip(p)],closed,col,int(lw),cv2.LINE_AA,4)
def fill(im,p,col=255): cv2.fillPoly(im,[ip(p)],col,cv2.LINE_AA,4)
def circ(r,n=48): t=np.linspace(0,2*np.pi,n,endpoint=False); return np.stack([r*np.cos(t),r*np.sin(t)],1)
def ell(a,b,n=64): t=np.linspace(0,2*np.pi,n,endpoint=False); return np.stack([a*np.cos(t),b*np.sin(t)],1)
def smooth(x): x=np.clip(x,0,1); return x*x*(3-2*x)
def pulses(rng,n,k=2):
    # 0..1 per frame: closes over 2-4 frames, holds 0-3, opens over 2-4, up to k times
    c=np.zeros(n); t=int(rng.integers(0,6))
    for _ in range(k):
        dc,dh,do=int(rng.integers(2,5)),int(rng.integers(0,4)),int(rng.integers(2,5))
        if t+dc+dh+do>=n+2: break
        f=np.arange(n,dtype=float)
        c=np.maximum(c,np.minimum(smooth((f-t)/dc),smooth((t+dc+dh+do-f)/do)))
        t+=dc+dh+do+int(rng.integers(1,6))
    return c
class Drift:
    def __init__(s,rng,Z,c):
        d=rng.uniform(0,2*np.pi); v=rng.uniform(0.005,0.03)*Z
        s.c,s.v,s.a0,s.w=np.array(c,float),v*np.array([np.cos(d),np.sin(d)]),rng.uniform(-0.3,0.3),rng.uniform(-0.02,0.02)
    def at(s,t): return s.c+s.v*(t-8),s.a0+s.w*(t-8)
def eye(rng,Z,rw,lw,c,sched=None):
    D=Drift(rng,Z,c); rh=rw*rng.uniform(0.4,0.65); cl=pulses(rng,17) if sched is None else sched
    gx=rng.uniform(-0.3,0.3,2)*rw; ri=rh*rng.uniform(0.5,0.8); crease=rng.random()<0.6; brow=rng.random()<0.7
    sk=rng.uniform(-0.15,0.15)
    def draw(im,t):
        c,a=D.at(t); u=1-1.75*cl[t]; x=np.linspace(-1,1,41)
        up=np.stack([x*rw,-u*rh*np.sqrt(1-x*x)+sk*rh*x],1); lo=np.stack([x*rw,0.8*rh*np.sqrt(1-x*x)+sk*rh*x],1)
        g=gx[0]+(gx[1]-gx[0])*t/16
        P=aff(np.array([[g,0.1*rh]]),c,a)[0]
        line(im,P+circ(ri),lw,True); cv2.fillPoly(im,[ip(P+circ(0.45*ri))],0,cv2.LINE_AA,4); fill(im,P+circ(0.12*ri)+[0.2*ri,-0.2*ri])
        fill(im,aff(np.vstack([up,[[1.2*rw,-3*rh],[-1.2*rw,-3*rh]]]),c,a)); fill(im,aff(np.vstack([lo,[[1.2*rw,3*rh],[-1.2*rw,3*rh]]]),c,a))
        line(im,aff(up,c,a),lw+1); line(im,aff(lo[4:-4],c,a),lw)
        if crease: line(im,aff(np.stack([x*rw*0.8,-(1.35-0.3*cl[t])*rh*np.sqrt(1-x*x)],1),c,a),max(2,lw-1))
        if brow: line(im,aff(np.stack([x*rw*1.1,-(2.1-0.25*cl[t])*rh*np.sqrt(1-0.8*x*x)],1),c,a),lw+1)
    return draw
def mouth(rng,Z,mw,lw,c):
    D=Drift(rng,Z,c); o=pulses(rng,17,3)*rng.uniform(0.5,1.0); sm=rng.uniform(-0.2,0.3)*mw
    def draw(im,t):
        c,a=D.at(t); x=np.linspace(-1,1,31); s=np.sqrt(1-x*x); b=sm*x*x
        up=np.stack([x*mw,-o[t]*0.25*mw*s+b],1); lo=np.stack([x*mw,o[t]*0.6*mw*s+b],1)
        fill(im,aff(np.vstack([up,lo[::-1]]),c,a)); line(im,aff(up,c,a),lw)
        if o[t]>0.08: line(im,aff(lo,c,a),lw)
        if o[t]>0.5: line(im,aff(np.stack([x[8:-8]*mw,(-0.13*o[t]*mw*s+b)[8:-8]],1),c,a),max(2,lw-1))
    return draw
def face(rng,Z,lw):
    R=rng.uniform(0.15,0.32)*Z; c=rng.uniform(0.3,0.7,2)*Z; D=Drift(rng,Z,c); asp=rng.uniform(0.8,1.2)
    sched=pulses(rng,17); lag=int(rng.integers(0,2)); rw=R*rng.uniform(0.2,0.3); ed=R*rng.uniform(0.35,0.5)
    Q=np.array([Z/2,Z/2])  # eyes and mouth are drawn about the middle of a scratch frame, then placed
    eyes=[eye(rng,0,rw,lw,Q,np.roll(sched,k*lag)) for k in (0,1)]; m=mouth(rng,0,R*rng.uniform(0.2,0.4),lw,Q)
    def put(im,sub,c,a,p):
        M=cv2.getRotationMatrix2D((float(Q[0]),float(Q[1])),-np.degrees(a),1.0); M[:,2]+=aff(np.array([p]),c,a)[0]-Q
        np.minimum(im,cv2.warpAffine(sub,M,im.shape[::-1],flags=cv2.INTER_LINEAR,borderValue=255),out=im)
    def draw(im,t):
        c,a=D.at(t); fill(im,aff(ell(R,R*asp),c,a)); line(im,aff(ell(R,R*asp),c,a),lw+1,True)
        for k,e in enumerate(eyes):
            sub=np.full_like(im,255); e(sub,t); put(im,sub,c,a,[(2*k-1)*ed,-0.15*R])
        sub=np.full_like(im,255); m(sub,t); put(im,sub,c,a,[0,0.5*R*asp])
    return draw
def limb(im,pts,w,lw):
    line(im,pts,w+2*lw); line(im,pts,w,col=255)
def figure(rng,Z,lw):
    S=rng.uniform(0.25,0.45)*Z; D=Drift(rng,Z,rng.uniform(0.35,0.65,2)*Z); w=S*rng.uniform(0.06,0.12)
    per=rng.uniform(8,16); amp=rng.uniform(0.4,0.8); ph=rng.uniform(0,2*np.pi); curl=pulses(rng,17)
    def seg(h,ang,bend,L):
        k=h+L*np.array([np.sin(ang),np.cos(ang)]); return np.array([h,k,k+L*np.array([np.sin(ang+bend),np.cos(ang+bend)])])
    def draw(im,t):
        c,a=D.at(t); q=2*np.pi*t/per+ph; hip=np.array([0,0.2*S]); sh=np.array([0,-0.45*S])
        legs=[seg(hip,s*amp*np.sin(q),-0.4*max(0,np.sin(q+s*1.2)),0.35*S) for s in (1,-1)]
        arms=[seg(sh,-s*amp*np.sin(q),0.5,0.28*S) for s in (1,-1)]
        P=lambda p: aff(p,c,a)
        limb(im,P(arms[1]),w*0.8,lw); limb(im,P(legs[1]),w,lw)
        limb(im,P(np.array([sh,hip])),2.2*w,lw); limb(im,P(legs[0]),w,lw)
        hd=np.array([0,-0.62*S]); fill(im,P(hd+circ(0.14*S))); line(im,P(hd+circ(0.14*S)),lw,True)
        limb(im,P(arms[0]),w*0.8,lw)
        # the front hand: fingers curl into the palm (drawn behind it)
        hc=arms[0][2]; d=(arms[0][2]-arms[0][1]); d/=np.linalg.norm(d)+1e-9; n=np.array([-d[1],d[0]])
        for k in range(4):
            b=hc+n*(k-1.5)*0.45*w; L=0.7*w+(0.9*w)*(1-curl[t])*(1-0.15*abs(k-1.5))
            limb(im,P(np.array([b,b+d*L])),0.35*w,max(2,lw-1))
        pl=hc+ell(0.75*w,0.75*w)@np.array([[d[0],d[1]],[n[0],n[1]]]); fill(im,P(pl)); line(im,P(pl),max(2,lw-1),True)
    return draw
def hand(rng,Z,lw):
    # a big open hand whose fingers fold away one after another
    S=rng.uniform(0.15,0.3)*Z; D=Drift(rng,Z,rng.uniform(0.3,0.7,2)*Z); cur=[pulses(rng,17) for _ in range(5)]
    fw=S*rng.uniform(0.15,0.22)
    def draw(im,t):
        c,a=D.at(t); P=lambda p: aff(p,c,a)
        for k in range(5):
            ang=-0.9+0.45*k if k<4 else 1.3; base=np.array([0.55*S*np.sin(ang),-0.45*S*np.cos(ang)])
            L=(0.2+0.8*(1-cur[k][t]))*S*(0.9 if k<4 else 0.6); dirn=np.array([np.sin(ang*0.6),-np.cos(ang*0.6)])
            limb(im,P(np.array([base,base+dirn*L])),fw,lw)
        fill(im,P(ell(0.5*S,0.55*S))); line(im,P(ell(0.5*S,0.55*S)),lw,True)
    return draw
def scene(seed):
    rng=np.random.default_rng(seed); Z=384 if seed%2 else 512; lw=int(rng.integers(2,5)); kind=seed%4; parts=[]
    if kind==0:
        rw=rng.uniform(0.2,0.32)*Z; n=int(rng.integers(1,3)); sched=pulses(rng,17)
        for k in range(n): parts.append(eye(rng,Z,rw*(0.8 if n==2 else 1),lw,((0.5 if n==1 else 0.28+0.44*k)*Z,rng.uniform(0.4,0.6)*Z),sched if rng.random()<0.7 else None))
    elif kind==1: parts=[face(rng,Z,lw) for _ in range(int(rng.integers(1,3)))]
    elif kind==2: parts=[figure(rng,Z,lw) for _ in range(int(rng.integers(1,3)))]
    else: parts=[face(rng,Z,lw),hand(rng,Z,lw)] if rng.random()<0.5 else [figure(rng,Z,lw),hand(rng,Z,lw)]
    out=[]
    for t in range(17):
        im=np.full((Z,Z),255,np.uint8)
        for p in parts: p(im,t)
        out.append(im)
    return out
def seeds(arg):
    a,b=arg.split('-'); return list(range(int(a),int(b)+1))
if __name__=='__main__':
    mode=sys.argv[1] if len(sys.argv)>1 else 'render'; OUT=sys.argv[2] if len(sys.argv)>2 else '/tmp/blink_syn'
    if mode=='render':
        for s in seeds(sys.argv[3] if len(sys.argv)>3 else '100-139'):
            d=f'{OUT}/s{s}'; os.makedirs(d,exist_ok=True)
            for i,im in enumerate(scene(s)): cv2.imwrite(f'{d}/{i+1:04d}.png',cv2.cvtColor(im,cv2.COLOR_GRAY2BGR))
            print('rendered',d,flush=True)
        sys.exit()
    SYN=sys.argv[3] if len(sys.argv)>3 else '/tmp/learn_tiles_syn'; which=sys.argv[4] if len(sys.argv)>4 else 'ab'
    argv=sys.argv; sys.argv=argv[:1]; import learn_tiles as L; sys.argv=argv  # its defaults (T=32)
    L.SYN=OUT; B=L.build(); L.SYN=SYN; O=L.build()
    bs=sorted(np.unique(B['S'])); hold=list(L.HOLD)+[int(s) for s in bs[-6:]]
    cat=lambda *R: {k:np.concatenate([r[k] for r in R]) for k in ('X','D','S')}
    for w in which:
        print(f'==== ({w}) '+('learn_tiles synthetic set + blink scenes' if w=='a' else 'blink scenes alone'),flush=True)
        L.run(cat(O,B) if w=='a' else cat(B),hold)
