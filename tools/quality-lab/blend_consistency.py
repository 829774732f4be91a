import sys
from colour import *
SHARES=(0,0.25,0.5,0.75,1)
def parts(a,b,sigma=2):
    F=flow(a,b,sigma);B=flow(b,a,sigma)
    wa=warp(a,F,0.5); wb_F=warp(b,F,-0.5)
    wb=warp(b,B,0.5); wa_B=warp(a,B,-0.5)
    ea=np.abs(wa-wb_F).sum(-1,keepdims=True); eb=np.abs(wb-wa_B).sum(-1,keepdims=True)
    return wa,wb,ea,eb
def flowmix(p,tau):
    wa,wb,ea,eb=p
    if tau is None: return 0.5*wa+0.5*wb
    ka=np.exp(-ea/tau); kb=np.exp(-eb/tau)
    return (ka*wa+kb*wb+1e-6*(wa+wb))/(ka+kb+2e-6)
TAUS=(None,0.3,0.1,0.03)
res={t:{s:[] for s in SHARES} for t in TAUS}; pick={t:[] for t in TAUS}
for seq in COLOR:
    fr=load(seq); cut=fr[0::2]
    held=[];
    for k in range(0,len(fr)-2,2):
        a,b,t=fr[k],fr[k+2],fr[k+1]
        held.append((a,b,t,None if np.array_equal(a,b) else parts(a,b)))
    cal=[]
    for i in range(len(cut)-2):
        a,t,b=cut[i],cut[i+1],cut[i+2]
        if np.array_equal(a,b): continue
        cal.append((a,b,t,parts(a,b)))
    line=[]
    for tau in TAUS:
        sc={}
        for s in SHARES:
            ps=[psnr(a if p is None else s*flowmix(p,tau)+(1-s)*xfade(a,b),t) for a,b,t,p in held]
            sc[s]=np.mean(ps)-BESTP[seq]; res[tau][s].append(sc[s])
        err={s:sum(((s*flowmix(p,tau)+(1-s)*xfade(a,b)-t)**2).mean() for a,b,t,p in cal) for s in SHARES}
        ps_=min(SHARES,key=lambda s:err[s]) if cal else 1
        pick[tau].append(sc[ps_])
        line.append(f'tau{tau}: s1 {sc[1]:+.2f} pick{ps_} {sc[ps_]:+.2f}')
    print(f'{seq:28s}',' | '.join(line),flush=True)
for tau in TAUS:
    print('tau',tau,' '.join(f'{s}:{np.mean(v):+.3f}' for s,v in res[tau].items()),'picked',f'{np.mean(pick[tau]):+.3f}')
