#!/usr/bin/env python3
"""Alternating timing runs of ozz (SSE2, AVX2) and Sinew (v3, v1, v1 with the SSE2 kernels forced).

One thread, ns per character-frame, medians (minima) of RUNS rounds, the programs' order rotating
each round. Models: the Fox and RobotExpressive from the ozz harness's build directory
(shared/anchors/ozz/build.sh), and glTF models converted for both sides: bench/ozz_models.py.
Instruction counts of the same runs: bench/ozz_instructions.py.

  bench/ozz_alternating.py --ozz /work/ozz-build --v3 build/dev/apps/sinew/sinew \
      --v1 build/v1/apps/sinew/sinew [--extra /work/ozzx] [--models fox,robot,cesium] [--runs 7]
"""
import argparse, json, os, statistics, subprocess

import ozz_models

p = argparse.ArgumentParser()
p.add_argument('--ozz', required=True, help='the ozz harness build directory (bin/, data/)')
p.add_argument('--v3', required=True)
p.add_argument('--v1', required=True)
p.add_argument('--assets', default=os.path.join(os.path.dirname(__file__), '..', 'assets'))
p.add_argument('--extra', help='directory of glTF models converted for both sides')
p.add_argument('--models', default='fox,robot')
p.add_argument('--ks', default='1,100')
p.add_argument('--runs', type=int, default=7)
a = p.parse_args()

models = ozz_models.models(a.ozz, a.assets, a.extra)
names = ozz_models.PROGRAMS


def command(name, model, k):
    return ozz_models.command(models, name, model, k, max(200, 200000 // k), a.ozz, a.v3, a.v1)


ks = [int(k) for k in a.ks.split(',')]
chosen = a.models.split(',')
times = {}
for r in range(a.runs):
    for model in chosen:
        for k in ks:
            for name in names[r % len(names):] + names[:r % len(names)]:
                cmd, env = command(name, model, k)
                out = subprocess.run(cmd, capture_output=True, text=True, check=True, env={**os.environ, **env}).stdout
                times.setdefault((model, k, name), []).append(json.loads(out[out.index('{'):])['ns_per_character_frame'])
print('| model, characters | ' + ' | '.join(names) + ' | v1-sse2 / ozz-sse2 |')
print('|---' * (len(names) + 2) + '|')
for model in chosen:
    for k in ks:
        med = {n: statistics.median(times[(model, k, n)]) for n in names}
        cells = [f'{med[n]:,.0f} ({min(times[(model, k, n)]):,.0f})' for n in names]
        print(f'| {model}, {k} | ' + ' | '.join(cells) + f' | {med["v1-sse2"] / med["ozz-sse2"]:.2f} |')
