import sys
from methods import *
PICK={'kgr_bw_hero_bar':('blur',0.01),'kgr_bw_hero_run':('blur',0.01),'supertux_snowman_walk_ink':('df',0),
      'synfig_eye_blink_ink':('blur',0.01),'synfig_eye_open_ink':('df',0)}
KS=[0.25,0.35,0.5,0.65,0.75]
for s,(kind,frac) in PICK.items():
    fr=load(s); H,W=fr[0].shape[:2]; sig=frac*min(H,W)
    F=(lambda a,b: flow(a,b,sig)) if kind=='blur' else flow_df
    held={k:[] for k in KS}; cal={k:[] for k in KS}
    for i in range(0,len(fr)-2,2):
        a,b,t=fr[i],fr[i+2],fr[i+1]; f=F(a,b)
        for k in KS: held[k].append(cd(splat2(a,f,k),t))
    cut=fr[0::2]
    for i in range(len(cut)-2):
        a,t,b=cut[i],cut[i+1],cut[i+2]
        if np.array_equal(a,b): continue
        f=F(a,b)
        for k in KS: cal[k].append(cd(splat2(a,f,k),t))
    print(s,'held',' '.join(f'{k}:{(np.mean(held[k])+1)/(BEST[s]+1):.3f}' for k in KS),'| cal',' '.join(f'{k}:{np.mean(cal[k]) if cal[k] else 0:.1f}' for k in KS),flush=True)
