from methods import *
V={
 'splat_a':lambda a,b: splat(a,flow(a,b),0.5),
 'splat_a_s2':lambda a,b: splat(a,flow(a,b,2),0.5),
 'splat_a_s4':lambda a,b: splat(a,flow(a,b,4),0.5),
 'splat_a_df':lambda a,b: splat(a,flow_df(a,b),0.5),
 'single_a_df':lambda a,b: warp(a,flow_df(a,b),0.5),
 'splat_a_df10':lambda a,b: splat(a,flow_df(a,b,10),0.5),
}
import sys
for n in (sys.argv[1:] or V):
    report(n,evaluate(V[n],LINE))
