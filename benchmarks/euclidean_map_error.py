#!/usr/bin/env python3
# Usage: euclidean_map_error.py TARGET.obj GROUND_TRUTH_MAP MAP [MAP ...]
# Mean Euclidean distance between a map's points and the ground-truth points on the target, / sqrt(area)
import sys, math
def load_obj(p):
    V=[];F=[]
    for l in open(p):
        s=l.split()
        if not s: continue
        if s[0]=='v': V.append(tuple(map(float,s[1:4])))
        elif s[0]=='f': F.append(tuple(int(x.split('/')[0])-1 for x in s[1:4]))
    return V,F
def load_map(p):
    return [tuple(l.split()) for l in open(p).read().split('\n')[2:] if l.strip()]
V,F=load_obj(sys.argv[1])
area=0
for a,b,c in F:
    u=[V[b][i]-V[a][i] for i in range(3)]; w=[V[c][i]-V[a][i] for i in range(3)]
    x=(u[1]*w[2]-u[2]*w[1],u[2]*w[0]-u[0]*w[2],u[0]*w[1]-u[1]*w[0]); area+=0.5*math.sqrt(sum(t*t for t in x))
def pt(r):
    f=int(r[0]); b=list(map(float,r[1:4]))
    return [sum(b[j]*V[F[f][j]][i] for j in range(3)) for i in range(3)]
for m in sys.argv[3:]:
    M=load_map(m); G=load_map(sys.argv[2]); assert len(M)==len(G)
    d=[math.dist(pt(a),pt(b)) for a,b in zip(M,G)]
    d.sort()
    print(m, "rows",len(d),"mean %.5f median %.5f p90 %.5f"%(sum(d)/len(d)/math.sqrt(area), d[len(d)//2]/math.sqrt(area), d[int(0.9*len(d))]/math.sqrt(area)))
