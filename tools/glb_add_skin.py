#!/usr/bin/env python3
# glb_add_skin.py IN.glb OUT.glb: gives a glb without a skin (Assimp's export of an animation-only FBX)
# one skin of every node, its inverse binds the inverse rest world matrices, so that Sinew and ozz's
# gltf2ozz both see a skeleton (bench/README.md, "A Mixamo-style humanoid against ozz").
import json, struct, sys
def mat_from_trs(n):
    if 'matrix' in n:
        m = n['matrix']; return [[m[c*4+r] for c in range(4)] for r in range(4)]
    t = n.get('translation', [0,0,0]); x,y,z,w = n.get('rotation', [0,0,0,1]); s = n.get('scale', [1,1,1])
    R = [[1-2*(y*y+z*z), 2*(x*y-z*w), 2*(x*z+y*w)],[2*(x*y+z*w), 1-2*(x*x+z*z), 2*(y*z-x*w)],[2*(x*z-y*w), 2*(y*z+x*w), 1-2*(x*x+y*y)]]
    return [[R[r][0]*s[0], R[r][1]*s[1], R[r][2]*s[2], t[r]] for r in range(3)] + [[0,0,0,1]]
def mul(a, b): return [[sum(a[r][k]*b[k][c] for k in range(4)) for c in range(4)] for r in range(4)]
def inv(m):
    a = [row[:] + [1.0 if i == r else 0.0 for i in range(4)] for r, row in enumerate(m)]
    for c in range(4):
        p = max(range(c, 4), key=lambda r: abs(a[r][c])); a[c], a[p] = a[p], a[c]
        d = a[c][c]; a[c] = [v / d for v in a[c]]
        for r in range(4):
            if r != c: f = a[r][c]; a[r] = [v - f * w for v, w in zip(a[r], a[c])]
    return [row[4:] for row in a]
b = open(sys.argv[1], 'rb').read()
jl, _ = struct.unpack_from('<II', b, 12)
j = json.loads(b[20:20 + jl]); off = 20 + jl
bl, _ = struct.unpack_from('<II', b, off); binc = bytearray(b[off + 8: off + 8 + bl])
nodes = j['nodes']; world = {}
def walk(i, parent):
    world[i] = mul(parent, mat_from_trs(nodes[i]))
    for c in nodes[i].get('children', []): walk(c, world[i])
I = [[1.0 if r == c else 0.0 for c in range(4)] for r in range(4)]
for root in j['scenes'][j.get('scene', 0)]['nodes']: walk(root, I)
joints = sorted(world)
while len(binc) % 16: binc.append(0)
start = len(binc)
for i in joints:
    m = inv(world[i]); binc += struct.pack('<16f', *[m[r][c] for c in range(4) for r in range(4)])
j['bufferViews'].append({'buffer': 0, 'byteOffset': start, 'byteLength': 64 * len(joints)})
j['accessors'].append({'bufferView': len(j['bufferViews']) - 1, 'componentType': 5126, 'count': len(joints), 'type': 'MAT4'})
j['skins'] = [{'joints': joints, 'inverseBindMatrices': len(j['accessors']) - 1, 'skeleton': joints[0]}]
j['buffers'][0]['byteLength'] = len(binc)
js = json.dumps(j).encode(); js += b' ' * (-len(js) % 4)
out = struct.pack('<III', 0x46546C67, 2, 12 + 8 + len(js) + 8 + len(binc)) + struct.pack('<II', len(js), 0x4E4F534A) + js + struct.pack('<II', len(binc), 0x004E4942) + bytes(binc)
open(sys.argv[2], 'wb').write(out)
print(len(joints), 'joints')
