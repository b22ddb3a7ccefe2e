#!/usr/bin/env python3
"""Two brdf-emit --scene runs into one --out-dir at once, many rounds: the
folder must end as one whole run left it, that run's files and its
manifest, never one run's manifest beside the other's files (issue #34,
G20: 17 of 60 rounds mixed them).

usage: concurrent-runs.py WORK_DIR EXAMPLES_DIR ROUNDS"""
import filecmp, json, os, shutil, subprocess, sys

work, examples, rounds = sys.argv[1], os.path.abspath(sys.argv[2]), int(sys.argv[3])
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
scenes = {}
for tag, f0 in (('a', 0.04), ('b', 0.05)):
    path = os.path.join(work, tag + '.json')
    # 40 materials that differ (a shared output is written once), and differ
    # between the two scenes: a file of one run beside another is visible.
    json.dump({'targets': ['glsl', 'hlsl', 'cpp'],
               'materials': [{'name': 'm%d' % k, 'brdf': os.path.join(examples, 'ggx.brdf'),
                              'bind': {'alpha': 0.02 + 0.02 * k, 'f0': f0}} for k in range(40)]},
              open(path, 'w'))
    scenes[tag] = path
    subprocess.run(['brdf-emit', '--scene=' + path, '--out-dir=' + os.path.join(work, 'alone-' + tag)], check=True,
                   stderr=subprocess.DEVNULL)

def same(a, b):
    names = sorted(os.listdir(a))
    return names == sorted(os.listdir(b)) and all(filecmp.cmp(os.path.join(a, n), os.path.join(b, n), shallow=False)
                                                  for n in names)

mixed = 0
for r in range(rounds):
    out = os.path.join(work, 'together')
    shutil.rmtree(out, ignore_errors=True)
    runs = [subprocess.Popen(['brdf-emit', '--scene=' + scenes[t], '--out-dir=' + out], stderr=subprocess.DEVNULL)
            for t in ('a', 'b')]
    if any(p.wait() != 0 for p in runs):
        sys.exit('a run failed')
    if not (same(out, os.path.join(work, 'alone-a')) or same(out, os.path.join(work, 'alone-b'))):
        mixed += 1
print(f'{mixed} of {rounds} rounds mixed the two runs')
sys.exit(1 if mixed else 0)
