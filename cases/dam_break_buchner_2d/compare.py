"""Compare the P1 gauges of a dam_break_buchner_2d run with Buchner (2002): window means of
p/(rho g H) against T = t sqrt(g/H). Usage: python3 compare.py OUT (the simulate --out folder)."""
import csv, math, os, sys
out=sys.argv[1]  # the --out folder of the simulate run
H=0.6; g=9.81; rho=1000
REF = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'reference', 'buchner_2002_dam_break_wall_pressure_P1_trixi.csv')
ref=[l.strip().split(',') for l in open(REF) if not l.startswith('#')][1:]
ref=[(float(a),float(b)) for a,b in ref]
r=list(csv.reader(open(out+'/dam_break_buchner_2d/simulate/gauges.csv')));h=r[0]
iw=h.index('p1_wall'); iff=h.index('p1_fluid')
sim=[(float(x[0])*math.sqrt(g/H), float(x[iw])/(rho*g*H), float(x[iff])/(rho*g*H)) for x in r[1:]]
def interp(T):
    for (a,pa),(b,pb) in zip(ref,ref[1:]):
        if a<=T<=b: return pa+(pb-pa)*(T-a)/(b-a)
    return None
for lo,hi in [(2.0,2.6),(2.6,3.2),(3.2,4.5),(4.5,5.5),(5.5,6.2),(6.2,7.3)]:
    pts=[(s,interp(s[0])) for s in sim if lo<=s[0]<hi and interp(s[0]) is not None]
    if not pts: continue
    mw=sum(p[0][1] for p in pts)/len(pts); mf=sum(p[0][2] for p in pts)/len(pts); mr=sum(p[1] for p in pts)/len(pts)
    print(f"T {lo}-{hi}: ref {mr:.3f}  wall {mw:.3f}  fluid {mf:.3f}  (n={len(pts)})")
pk=max(sim[:],key=lambda s:s[1] if s[0]<4 else -1)
print("first-impact peak wall %.3f at T=%.2f; fluid peak %.3f; ref peak 0.687 at 2.77"%(pk[1],pk[0],max(s[2] for s in sim if s[0]<4)))
