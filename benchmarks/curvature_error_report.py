#!/usr/bin/env python3
"""What the mean-curvature error of a match run is made of (BENCHMARKS.md, "What limits the
curvature target"). Pure Python (no numpy), mirroring libmatch/eval/curvature.cc: cotangent mean
curvature per vertex at unit area, error ||P H~ - H||_X with the source's lumped mass.

  benchmarks/curvature_error_report.py OUT            # a match output directory
  benchmarks/curvature_error_report.py OUT --gt-vts ../shared/data/tosca_noniso/corres/8_man_01.vts \
      ../shared/data/tosca_noniso/corres/8_woman_01.vts

prints the initial and the result map's error with the raw curvatures, with |H| clamped at each
mesh's 99th percentile and with H averaged over 1-rings; how much of the change the 0.1 % of
vertices with the largest rise carry; with --gt-vts, the error of the ground-truth map against the
initial map's on the ground-truth vertices.
"""
import argparse
import json
import math
import os
def read_off(path):
    toks = open(path).read().split()
    i = 0
    if toks[0].upper().startswith('OFF'):
        i = 1
    nv, nf = int(toks[i]), int(toks[i+1]); i += 3
    V = [(float(toks[i+3*k]), float(toks[i+3*k+1]), float(toks[i+3*k+2])) for k in range(nv)]
    i += 3*nv
    F = []
    for k in range(nf):
        n = int(toks[i]); F.append((int(toks[i+1]), int(toks[i+2]), int(toks[i+3]))); i += n+1
    return V, F
def sub(a,b): return (a[0]-b[0],a[1]-b[1],a[2]-b[2])
def dot(a,b): return a[0]*b[0]+a[1]*b[1]+a[2]*b[2]
def cross(a,b): return (a[1]*b[2]-a[2]*b[1],a[2]*b[0]-a[0]*b[2],a[0]*b[1]-a[1]*b[0])
def norm(a): return math.sqrt(dot(a,a))
def mesh_info(V, F):
    nv = len(V); K = [[0.0]*3 for _ in range(nv)]; A = [0.0]*nv; N = [[0.0]*3 for _ in range(nv)]
    mass = [0.0]*nv; total = 0.0
    for f in F:
        x = [V[f[0]], V[f[1]], V[f[2]]]
        c = cross(sub(x[1],x[0]), sub(x[2],x[0])); da = norm(c)
        for k in range(3):
            for d in range(3): N[f[k]][d] += c[d]
        if not da > 0: continue
        total += da/2
        for k in range(3): mass[f[k]] += da/6
        cot = []; obt = []
        for k in range(3):
            a = sub(x[(k+1)%3], x[k]); b = sub(x[(k+2)%3], x[k])
            cot.append(dot(a,b)/da); obt.append(dot(a,b) < 0)
        anyo = any(obt)
        for k in range(3):
            i = f[k]; tj = sub(x[k], x[(k+1)%3]); tl = sub(x[k], x[(k+2)%3])
            for d in range(3): K[i][d] += 0.5*(cot[(k+2)%3]*tj[d] + cot[(k+1)%3]*tl[d])
            if not anyo: A[i] += (dot(tj,tj)*cot[(k+2)%3] + dot(tl,tl)*cot[(k+1)%3])/8
            else: A[i] += da/2*(0.5 if obt[k] else 0.25)
    H = [0.0]*nv
    for i in range(nv):
        n = norm(N[i])
        if n > 0 and A[i] > 0: H[i] = 0.5*dot(K[i], N[i])/n/A[i]
    s = math.sqrt(total)
    H = [h*s for h in H]                # unit area
    mass = [m/total for m in mass]
    return H, mass
def neighbours(nv, F):
    nb = [set() for _ in range(nv)]
    for f in F:
        for k in range(3):
            nb[f[k]].add(f[(k+1)%3]); nb[f[k]].add(f[(k+2)%3])
    return nb
def smooth(H, mass, nb, steps):
    for _ in range(steps):
        H = [(mass[i]*H[i] + sum(mass[j]*H[j] for j in nb[i]))/(mass[i] + sum(mass[j] for j in nb[i])) for i in range(len(H))]
    return H
def read_map(path):
    P = []
    for line in open(path):
        if line.startswith('#') or line.startswith('source_vertices'): continue
        t = line.split()
        if len(t) == 4: P.append((int(t[0]), float(t[1]), float(t[2]), float(t[3])))
    return P
def pull(P, Ft, Ht):
    return [b0*Ht[Ft[f][0]] + b1*Ht[Ft[f][1]] + b2*Ht[Ft[f][2]] for f,b0,b1,b2 in P]
def error(P, Ft, Ht, H, mass, subset=None):
    p = pull(P, Ft, Ht)
    idx = range(len(H)) if subset is None else subset
    return math.sqrt(sum(mass[i]*(p[i]-H[i])**2 for i in idx))


def clamp(H, q=0.99):
    c = sorted(abs(h) for h in H)[int(q * (len(H) - 1))]
    return [max(-c, min(c, h)) for h in H]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('run', help='a match output directory (summary.json, initial_map.txt, map.txt)')
    ap.add_argument('--gt-vts', nargs=2, metavar=('A', 'B'),
                    help='dense ground truth (1-based .vts, line k of A <-> line k of B)')
    a = ap.parse_args()
    s = json.load(open(os.path.join(a.run, 'summary.json')))
    Vs, Fs = read_off(s['source']); Vt, Ft = read_off(s['target'])
    Hs, ms = mesh_info(Vs, Fs); Ht, mt = mesh_info(Vt, Ft)
    nbs, nbt = neighbours(len(Vs), Fs), neighbours(len(Vt), Ft)
    Pi = read_map(os.path.join(a.run, 'initial_map.txt')); Pr = read_map(os.path.join(a.run, 'map.txt'))
    fields = {'raw': (Hs, Ht), 'clamped at the 99th |H| percentile': (clamp(Hs), clamp(Ht)),
              'averaged once over 1-rings': (smooth(Hs, ms, nbs, 1), smooth(Ht, mt, nbt, 1)),
              'averaged twice over 1-rings': (smooth(Hs, ms, nbs, 2), smooth(Ht, mt, nbt, 2))}
    for name, (h, ht) in fields.items():
        ei, er = error(Pi, Ft, ht, h, ms), error(Pr, Ft, ht, h, ms)
        print(f'{name:36s} initial {ei:.3f}  result {er:.3f}  ratio {er / ei:.3f}')
    pi, pr = pull(Pi, Ft, Ht), pull(Pr, Ft, Ht)
    rise = sorted(range(len(Hs)), key=lambda i: ms[i] * ((pr[i] - Hs[i]) ** 2 - (pi[i] - Hs[i]) ** 2), reverse=True)
    total = sum(ms[i] * ((pr[i] - Hs[i]) ** 2 - (pi[i] - Hs[i]) ** 2) for i in range(len(Hs)))
    k = max(1, len(Hs) // 1000)
    top = rise[:k]
    print(f'squared error change {total:+.1f}; the {k} vertices (0.1 %) of largest rise: '
          f'{sum(ms[i] * ((pr[i] - Hs[i]) ** 2 - (pi[i] - Hs[i]) ** 2) for i in top):+.1f}, '
          f'source |H| {sum(abs(Hs[i]) for i in top) / k:.1f}, result |PH~| {sum(abs(pr[i]) for i in top) / k:.1f}')
    if a.gt_vts:
        A = [int(l.split()[0]) - 1 for l in open(a.gt_vts[0]) if l.strip()]
        B = [int(l.split()[0]) - 1 for l in open(a.gt_vts[1]) if l.strip()]
        corner = {}
        for fi, f in enumerate(Ft):
            for c in range(3): corner.setdefault(f[c], (fi, c))
        Pg = list(Pi)
        for u, v in zip(A, B):
            fi, c = corner[v]; b = [0.0] * 3; b[c] = 1.0; Pg[u] = (fi, *b)
        sub = sorted(set(A)); w = math.sqrt(sum(ms[i] for i in sub))
        for name in ('raw', 'averaged twice over 1-rings'):
            h, ht = fields[name]
            ei, eg = error(Pi, Ft, ht, h, ms, sub) / w, error(Pg, Ft, ht, h, ms, sub) / w
            print(f'on the {len(sub)} ground-truth vertices ({name}): initial {ei:.3f}  ground truth {eg:.3f}  ratio {eg / ei:.3f}')


if __name__ == '__main__':
    main()
