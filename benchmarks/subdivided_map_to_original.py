#!/usr/bin/env python3
# Usage: subdivided_map_to_original.py FINE_TARGET.off ORIGINAL_TARGET.off MAP N OUT_MAP
# A map onto the 2x midpoint-subdivided target, re-expressed on the original target (same surface):
# subdivided face f lies in original face f // 16 (MidpointSubdivide numbering); first N source rows.
import sys
def load_off(p):
    f=open(p); assert f.readline().strip()=='OFF'
    nv,nf,_=map(int,f.readline().split())
    V=[tuple(map(float,f.readline().split()[:3])) for _ in range(nv)]
    F=[tuple(map(int,f.readline().split()[1:4])) for _ in range(nf)]
    return V,F
fine,coarse,mapfile,n,out=sys.argv[1],sys.argv[2],sys.argv[3],int(sys.argv[4]),sys.argv[5]
Vf,Ff=load_off(fine); Vc,Fc=load_off(coarse)
rows=[l for l in open(mapfile).read().split('\n')[2:] if l.strip()][:n]
sub=lambda a,b:[a[i]-b[i] for i in range(3)]
dot=lambda a,b:sum(a[i]*b[i] for i in range(3))
res=[];worst=0
for l in rows:
    p=l.split(); f=int(p[0]); b=list(map(float,p[1:4]))
    x=[sum(b[j]*Vf[Ff[f][j]][i] for j in range(3)) for i in range(3)]
    fc=f//16; A=[Vc[k] for k in Fc[fc]]
    e0=sub(A[0],A[2]); e1=sub(A[1],A[2]); r=sub(x,A[2])
    a00,a01,a11=dot(e0,e0),dot(e0,e1),dot(e1,e1); b0,b1=dot(e0,r),dot(e1,r)
    det=a00*a11-a01*a01; u=(a11*b0-a01*b1)/det; v=(a00*b1-a01*b0)/det
    bc=[u,v,1-u-v]; worst=min(worst,min(bc))
    bc=[max(0.0,c) for c in bc]; s=sum(bc); bc=[c/s for c in bc]
    res.append("%d %.17g %.17g %.17g"%(fc,bc[0],bc[1],bc[2]))
open(out,'w').write("# libmatch surface map\nsource_vertices %d target_vertices %d target_faces %d\n"%(n,len(Vc),len(Fc))+"\n".join(res)+"\n")
print("rows",n,"most negative barycentric",worst)
