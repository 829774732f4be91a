from methods import *
V={
 'sel':lambda a,b: splat_sel(a,b),
 'sel_nodf':lambda a,b: splat_sel(a,b,df=False),
 'sel_union':lambda a,b: union(splat_sel(a,b),splat_sel(b,a)),
}
import sys
for n in (sys.argv[1:] or V):
    report(n,evaluate(V[n],LINE))
