from methods import *
import sys
def evaluate_select(cands, seqs, metric='cd'):
    res={}
    for s in seqs:
        fr=load(s); cut=fr[0::2]
        sc={}
        for n,m in cands.items():
            v=[]
            for i in range(len(cut)-2):
                a,t,b=cut[i],cut[i+1],cut[i+2]
                if np.array_equal(a,b): continue
                pr=m(a,b); v.append(cd(pr,t) if metric=='cd' else -psnr(pr,t))
            sc[n]=np.mean(v) if v else 0
        first=next(iter(sc)); pick=min(sc,key=sc.get)
        if sc[pick]>0.95*sc[first]: pick=first
        m=cands[pick]; c=[];p=[]
        for k in range(0,len(fr)-2,2):
            a,b,t=fr[k],fr[k+2],fr[k+1]
            pr=a.copy() if np.array_equal(a,b) else m(a,b)
            c.append(cd(pr,t)); p.append(psnr(pr,t))
        res[s]=(np.mean(c),np.mean(p),pick)
        print(s,pick,{k:round(v,1) for k,v in sc.items()},flush=True)
    return res
if __name__=='__main__':
    C={'splat2_s4':lambda a,b: splat2(a,flow(a,b,4),0.5),'splat2_s8':lambda a,b: splat2(a,flow(a,b,8),0.5),
       'splat2_df':lambda a,b: splat2(a,flow_df(a,b),0.5),'splat_s2':lambda a,b: splat(a,flow(a,b,2),0.5),'repeat':repeat}
    r=evaluate_select(C,LINE)
    report('select',r)
