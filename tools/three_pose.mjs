// node three_pose.mjs FILE.glb CLIP T1,T2,... : three.js's GLTFLoader and AnimationMixer on FILE,
// printing {"samples": [{"time", "nodes": {index: matrixWorld (16, column-major)}}]} as JSON.
import fs from 'fs';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

globalThis.self = globalThis;  // GLTFLoader's image path looks for self.URL
const [file, clipName, timesArg] = process.argv.slice(2);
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
  samples.push({ time: t, nodes: out });
}
process.stdout.write(JSON.stringify({ samples }));
