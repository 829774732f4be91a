from methods import *
V={
 'splat2_s4':lambda a,b: splat2(a,flow(a,b,4),0.5),
 'splat2_s4_union':lambda a,b: union(splat2(a,flow(a,b,4),0.5),splat2(b,flow(b,a,4),0.5)),
 'splat2_s8':lambda a,b: splat2(a,flow(a,b,8),0.5),
 'splat2_df':lambda a,b: splat2(a,flow_df(a,b),0.5),
 'splat2_df_union':lambda a,b: union(splat2(a,flow_df(a,b),0.5),splat2(b,flow_df(b,a),0.5)),
}
import sys
for n in (sys.argv[1:] or V):
    report(n,evaluate(V[n],LINE))
