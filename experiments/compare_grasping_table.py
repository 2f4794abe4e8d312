#!/usr/bin/env python3
"""The tables of docs/baselines.md from a compare_grasping results.jsonl (standard library only).

    python3 experiments/compare_grasping_table.py results/compare_grasping_t2/results.jsonl

top 1 = the best grasp's bullet_check verdict is success (check_success); top 5 = any of the
best five is. Every rate is over all trials of the row (no grasp = failure), with its Wilson 95 %
score interval and k/n.
"""
import json, math, statistics, sys, collections
def wilson(k, n, z=1.959964):
    if n == 0: return (float('nan'),)*2
    p=k/n; d=1+z*z/n; c=(p+z*z/(2*n))/d; h=z*math.sqrt(p*(1-p)/n+z*z/(4*n*n))/d
    return (100*max(0,c-h), 100*min(1,c+h))
recs=[json.loads(l) for l in open(sys.argv[1])]
order=[]
for r in recs:
    if r['synthesizer'] not in order: order.append(r['synthesizer'])
def top5(r):
    v=(r.get('verdicts') or {}).get('bullet_check')
    if not v: return False
    return any(c.get('outcome')=='success' for c in v.get('checks',[])[:5])
def fmt(k,n):
    lo,hi=wilson(k,n); return f"{100*k/n:.0f} % [{lo:.0f}, {hi:.0f}] ({k}/{n})"
print("| algorithm | n | grasp found | success top 1 [95 % CI] | success top 5 [95 % CI] | table_single top 1 | shelf + fridge top 1 | median grasp time [s] | top-1 failure modes |")
print("|---|---|---|---|---|---|---|---|---|")
for s in order:
    rs=[r for r in recs if r['synthesizer']==s]; n=len(rs)
    found=sum(1 for r in rs if r.get('grasp_found'))
    k1=sum(1 for r in rs if r.get('check_success')); k5=sum(1 for r in rs if top5(r))
    tab=[r for r in rs if r['scene'].startswith('table_single')]; enc=[r for r in rs if not r['scene'].startswith('table_single')]
    t=[r['stages']['grasp']['time_s'] for r in rs if 'grasp' in r['stages'] and 'time_s' in r['stages']['grasp']]
    modes=collections.Counter()
    for r in rs:
        if r.get('check_success'): continue
        modes[r.get('check_outcome') or ('no_grasp' if not r.get('grasp_found') else r.get('status'))]+=1
    m=', '.join(f"{k} {v}" for k,v in modes.most_common())
    print(f"| `{s}` | {n} | {100*found/n:.0f} % | {fmt(k1,n)} | {fmt(k5,n)} | {sum(1 for r in tab if r.get('check_success'))}/{len(tab)} | {sum(1 for r in enc if r.get('check_success'))}/{len(enc)} | {statistics.median(t):.3f} | {m} |")
objs=sorted(set(r['scene'].split('/')[1] for r in recs))
print()
print("| algorithm | "+" | ".join(objs)+" |")
print("|---|"+"---|"*len(objs))
for s in order:
    cells=[]
    for o in objs:
        rs=[r for r in recs if r['synthesizer']==s and r['scene'].split('/')[1]==o]
        k=sum(1 for r in rs if r.get('check_success')); n=len(rs); lo,hi=wilson(k,n)
        cells.append(f"{k}/{n} [{lo:.0f}, {hi:.0f}]")
    print(f"| `{s}` | "+" | ".join(cells)+" |")
