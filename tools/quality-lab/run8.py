from methods import *
def sig(a): return max(1.5, min(a.shape[:2])*0.01)
base=lambda a,b: splat2(a,flow(a,b,sig(a)),0.5)
def clean(p,l): return np.minimum(1,p/l)
V={'c0.8':lambda a,b: clean(base(a,b),0.8),'c0.95':lambda a,b: clean(base(a,b),0.95),}
for n in V: report(n,evaluate(V[n],LINE))
