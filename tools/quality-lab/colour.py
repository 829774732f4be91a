from methods import *
BESTP={'frozenbubble_penguin_shoot':26.68,'hedgewars_hog_juggle':20.72,'kgr_default_hero_run':12.30,'kgr_egypt_hero_run':31.02,'supertux_plant_burning':19.43,'supertux_snowman_walk':18.61,'supertux_tux_small_walk':15.27,'supertux_tux_walk':16.52,'synfig_eye_blink':25.41,'synfig_eye_open':36.65,'synfig_kid_idle':57.66}
def feats(a,b,sig=2):
    F=flow(a,b,sig);B=flow(b,a,sig)
    return [a,b,warp(a,F,0.5),warp(b,B,0.5)]
def run(seqs,sig=2,ridge=1e-3):
    out={}
    for s in seqs:
        fr=load(s); cut=fr[0::2]
        X=[];Y=[]
        for i in range(len(cut)-2):
            a,t,b=cut[i],cut[i+1],cut[i+2]
            if np.array_equal(a,b): continue
            f=feats(a,b,sig); X.append(np.stack([x.ravel() for x in f],1)); Y.append(t.ravel())
        if X:
            X=np.concatenate(X).astype(np.float64);Y=np.concatenate(Y).astype(np.float64)
            w=np.linalg.solve(X.T@X+ridge*len(Y)*np.eye(X.shape[1]),X.T@Y)
            # shrink toward the flow average
            w=0.5*w+0.5*np.array([0,0,0.5,0.5])
        else: w=np.array([0,0,0.5,0.5])
        p=[]
        for k in range(0,len(fr)-2,2):
            a,b,t=fr[k],fr[k+2],fr[k+1]
            pr=a.copy() if np.array_equal(a,b) else np.clip(sum(wi*x for wi,x in zip(w,feats(a,b,sig))),0,1)
            p.append(psnr(pr,t))
        out[s]=np.mean(p)
        print(f'{s:28s} {out[s]:.2f} best {BESTP[s]:.2f} diff {out[s]-BESTP[s]:+.2f} w={np.round(w,2)}',flush=True)
    print('mean diff',np.mean([out[s]-BESTP[s] for s in out]))
if __name__=="__main__": run(COLOR)
