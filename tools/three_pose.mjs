// node three_pose.mjs FILE.glb CLIP T1,T2,... [--vertices]: three.js's GLTFLoader and AnimationMixer
// on FILE, printing {"samples": [{"time", "nodes": {index: matrixWorld (16, column-major)},
// "vertices": [[x, y, z], ...]}]} as JSON; the vertices (with --vertices) are those of the skinned
// meshes, in world space, node by node (nodes with a skin, in index order), primitive by primitive
// (SkinnedMesh.getVertexPosition after skeleton.update()).
import fs from 'fs';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

if (process.env.SINEW_THREE_KEEP_WEIGHTS) {
  // Diagnostic: skin with the weights as stored, as Sinew does, instead of GLTFLoader's
  // normalizeSkinWeights() (which repairs out-of-spec weights that do not sum to 1).
  THREE.SkinnedMesh.prototype.normalizeSkinWeights = function () {};
}
globalThis.self = globalThis;  // GLTFLoader's image path looks for self.URL
const [file, clipName, timesArg, flag] = process.argv.slice(2);
const withVertices = flag === '--vertices';
const console_error = console.error;
console.error = () => {};  // textures cannot be decoded without a DOM; poses do not need them
const data = fs.readFileSync(file);
const buffer = data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength);
const gltf = await new Promise((ok, fail) => new GLTFLoader().parse(buffer, '', ok, fail));
console.error = console_error;
const clip = gltf.animations.find((a) => a.name === clipName);
if (!clip) { console.error(`no clip ${clipName}`); process.exit(1); }
const nodeCount = gltf.parser.json.nodes.length;
const nodes = [];
for (let i = 0; i < nodeCount; ++i) nodes.push(await gltf.parser.getDependency('node', i));
const mixer = new THREE.AnimationMixer(gltf.scene);
const action = mixer.clipAction(clip);
action.setLoop(THREE.LoopOnce);  // sinew pose clamps times to the clip; the mixer would loop
action.clampWhenFinished = true;
action.play();
const samples = [];
for (const t of timesArg.split(',').map(Number)) {
  action.reset();  // a finished LoopOnce action stays paused, and setTime would not move it again
  mixer.setTime(t);
  gltf.scene.updateMatrixWorld(true);
  const out = {};
  nodes.forEach((n, i) => { out[i] = Array.from(n.matrixWorld.elements); });
  const sample = { time: t, nodes: out };
  if (withVertices) {
    const vertices = [];
    const v = new THREE.Vector3();
    gltf.parser.json.nodes.forEach((json, i) => {
      if (json.skin === undefined) return;
      const meshes = nodes[i].isSkinnedMesh ? [nodes[i]] : nodes[i].children.filter((c) => c.isSkinnedMesh);
      for (const mesh of meshes) {
        mesh.skeleton.update();
        const count = mesh.geometry.attributes.position.count;
        for (let k = 0; k < count; ++k) {
          mesh.getVertexPosition(k, v);
          v.applyMatrix4(mesh.matrixWorld);
          vertices.push([v.x, v.y, v.z]);
        }
      }
    });
    sample.vertices = vertices;
  }
  samples.push(sample);
}
process.stdout.write(JSON.stringify({ samples }));
