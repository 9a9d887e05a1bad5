#!/usr/bin/env python3
"""Instructions per character-frame of ozz (SSE2, AVX2) and Sinew (v3, v1, v1 with the SSE2 kernels
forced), the models of bench/ozz_alternating.py: callgrind, (Ir(3000 frames) - Ir(1000)) / 2000,
one character, one thread, so loading and warm-up cancel.

  bench/ozz_instructions.py --ozz /work/ozz-build --v3 build/dev/apps/sinew/sinew \\
      --v1 build/v1/apps/sinew/sinew [--extra /work/ozzx] [--models fox,robot,cesium]
"""
import argparse, os, re, subprocess

import ozz_models

p = argparse.ArgumentParser()
p.add_argument('--ozz', required=True)
p.add_argument('--v3', required=True)
p.add_argument('--v1', required=True)
p.add_argument('--assets', default=os.path.join(os.path.dirname(__file__), '..', 'assets'))
p.add_argument('--extra')
p.add_argument('--models', default='fox,robot')
a = p.parse_args()
models = ozz_models.models(a.ozz, a.assets, a.extra)
names = ozz_models.PROGRAMS


def ir(cmd, env):
    out = subprocess.run(['valgrind', '--tool=callgrind', '--callgrind-out-file=/dev/null'] + cmd, capture_output=True,
                         text=True, env={**os.environ, **env}).stderr
    return int(re.findall(r'Collected : (\d+)', out)[-1])


print('| model | ' + ' | '.join(names) + ' | v1-sse2 / ozz-sse2 | v3 / ozz-avx2 | v1 / v3 |')
print('|---|' + '---|' * (len(names) + 3))
for model in a.models.split(','):
    per = {}
    for name in names:
        lo, hi = (ir(*ozz_models.command(models, name, model, 1, frames, a.ozz, a.v3, a.v1)) for frames in (1000, 3000))
        per[name] = (hi - lo) / 2000
    print(f'| {model} | ' + ' | '.join(f'{per[n]:,.0f}' for n in names) +
          f" | {per['v1-sse2'] / per['ozz-sse2']:.2f} | {per['v3'] / per['ozz-avx2']:.2f} | {per['v1'] / per['v3']:.2f} |")
