from methods import *
def clean(p,level=0.8): return np.minimum(1,p/level)
def thr(p,t): 
    g=gray(p); out=p.copy(); out[g>=t]=1; return out
V={
 'flow_s2':lambda a,b: flowavg(a,b,2),
 'flow_s4':lambda a,b: flowavg(a,b,4),
 'flow_clean':lambda a,b: clean(flowavg(a,b)),
 'flow_s2_clean':lambda a,b: clean(flowavg(a,b,2)),
 'flow_thr0.6':lambda a,b: thr(flowavg(a,b),0.6),
 'flow_thr0.4':lambda a,b: thr(flowavg(a,b),0.4),
 'single_a':lambda a,b: warp(a,flow(a,b),0.5),
 'single_a_s2':lambda a,b: warp(a,flow(a,b,2),0.5),
 'min_s2':lambda a,b: np.minimum(warp(a,flow(a,b,2),0.5),warp(b,flow(b,a,2),0.5)),
}
import sys
for n in (sys.argv[1:] or V):
    report(n,evaluate(V[n],LINE))
