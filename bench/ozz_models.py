"""The models bench/ozz_alternating.py and bench/ozz_instructions.py run on both sides, and the
command line of one run.

The Fox and RobotExpressive come from the ozz harness's build directory (shared/anchors/ozz/build.sh),
Sinew sampling every key of their glb (`--keys raw`); the others are glTF models converted for both
sides (bench/README.md, "Every glTF model in assets/ against ozz" and "A Mixamo-style humanoid"):
EXTRA/NAME/{skeleton,a,b}.ozz beside EXTRA/NAME-red-mesh.sinew, both reduced to 1 mm at 10 cm.
"""
import os

EXTRA_CLIPS = {'cesium': '#0,#0', 'greenman': 'walk,run', 'rsimple': '#0,#0', 'rfigure': '#0,#0', 'pab': 'walk,run'}
PROGRAMS = ['ozz-sse2', 'ozz-avx2', 'v3', 'v1', 'v1-sse2']


def models(ozz, assets, extra):
    d = f'{ozz}/data'
    found = {
        'fox': (f'{d}/fox/skeleton.ozz', f'{d}/fox/Walk.ozz', f'{d}/fox/Run.ozz', f'{assets}/Fox/Fox.glb', 'Walk,Run'),
        'robot': (f'{d}/extra/skeleton.ozz', f'{d}/extra/walk.ozz', f'{d}/extra/run.ozz',
                  f'{assets}/RobotExpressive/RobotExpressive.glb', 'Walking,Running'),
    }
    for name, clips in EXTRA_CLIPS.items():
        if extra:
            x = os.path.join(extra, name)
            found[name] = (f'{x}/skeleton.ozz', f'{x}/a.ozz', f'{x}/b.ozz', f'{x}-red-mesh.sinew', clips)
    return found


def command(found, program, model, characters, frames, ozz, v3, v1):
    """(argv, extra environment) of one run of `program` (one of PROGRAMS) on `model`."""
    skeleton, anim_a, anim_b, sinew_file, clips = found[model]
    if program.startswith('ozz'):
        return [f'{ozz}/bin/ozz_frame_bench_{program[4:]}', '--skeleton', skeleton, '--anim-a', anim_a, '--anim-b', anim_b,
                '--frames', str(frames), '--characters', str(characters)], {}
    env = {'SINEW_KERNEL_ISA': 'build'} if program == 'v1-sse2' else {}
    keys = [] if sinew_file.endswith('.sinew') else ['--keys', 'raw']  # a model file: every key, as the tables say
    return [v3 if program == 'v3' else v1, 'bench', sinew_file, '--clips', clips, '--frames', str(frames),
            '--characters', str(characters), '--threads', '1', '--json'] + keys, env
