import sys
from methods import *
PICK={'kgr_bw_hero_bar':('blur',0.01),'kgr_bw_hero_run':('blur',0.01),'supertux_snowman_walk_ink':('df',0),
      'synfig_eye_blink_ink':('blur',0.01),'synfig_eye_open_ink':('df',0)}
def dis(preset,finest=None,patch=None,stride=None,vi=None,grad=None):
    d=cv2.DISOpticalFlow_create(preset)
    if finest is not None: d.setFinestScale(finest)
    if patch: d.setPatchSize(patch)
    if stride: d.setPatchStride(stride)
    if vi is not None: d.setVariationalRefinementIterations(vi)
    if grad: d.setGradientDescentIterations(grad)
    return d
V={'medium':dis(cv2.DISOPTICAL_FLOW_PRESET_MEDIUM),
   'medium_f0':dis(cv2.DISOPTICAL_FLOW_PRESET_MEDIUM,finest=0),
   'fast':dis(cv2.DISOPTICAL_FLOW_PRESET_FAST),
   'medium_p16':dis(cv2.DISOPTICAL_FLOW_PRESET_MEDIUM,patch=16,stride=4),
   'medium_vi20':dis(cv2.DISOPTICAL_FLOW_PRESET_MEDIUM,vi=20,grad=50),
}
V2={}
try:
    V2['tvl1']=cv2.optflow.DualTVL1OpticalFlow_create()
except Exception as e: print(e)
try: V2['deepflow']=cv2.optflow.createOptFlow_DeepFlow()
except Exception as e: print(e)
V.update(V2)
res={k:[] for k in V}
for s,(kind,frac) in PICK.items():
    fr=load(s); H,W=fr[0].shape[:2]; sig=frac*min(H,W)
    line=[]
    for name,d in V.items():
        c=[]
        for i in range(0,len(fr)-2,2):
            a,b,t=fr[i],fr[i+2],fr[i+1]
            if kind=='blur': f=d.calc(g8(a,sig),g8(b,sig),None)
            else: f=d.calc(distfield(a),distfield(b),None)
            c.append(cd(splat2(a,f,0.5),t))
        r=(np.mean(c)+1)/(BEST[s]+1); res[name].append(r); line.append(f'{name}:{r:.3f}')
        print(s,name,f'{r:.3f}',flush=True)
for k,v in res.items(): print(k,'mean5',np.mean(v))
