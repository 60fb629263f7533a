// Watches `uno run --foxglove` with Foxglove's own client, the npm package
// @foxglove/ws-protocol (over the ws package's WebSocket), not uno's code:
//   node check_foxglove.mjs TRAJECTORY FRAMES UNO [ARGS...]
// starts `UNO ARGS --foxglove 127.0.0.1:0 --foxglove-wait --out TRAJECTORY`
// and connects three clients:
// - "watcher": subscribes to every channel and decodes every message;
//   each /uno/pose must equal the trajectory file's pose of its time, one
//   /uno/state per frame, and the last /uno/path must end at the last pose;
// - "leaver": subscribes to /uno/state and drops the connection (no close
//   handshake) after a few messages, mid-stream;
// - "sleeper": subscribes to everything and stops reading.
// Neither of the last two may stall the run: uno must exit 0 on time.
// Exits 0 when everything holds, 1 with one line per failure.
import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import protocol from '@foxglove/ws-protocol';
import WebSocket from 'ws';

const { FoxgloveClient } = protocol;

const [trajectoryPath, framesText, uno, ...args] = process.argv.slice(2);
const frames = +framesText;
const errors = [];
const fail = (text) => { if (errors.length < 40) errors.push(text); };
const decoder = new TextDecoder();

const child = spawn(uno, [...args, '--foxglove', '127.0.0.1:0', '--foxglove-wait', '--out', trajectoryPath]);
let output = '';
child.stdout.on('data', (d) => { output += d; });
const url = await new Promise((resolve, reject) => {
  let err = '';
  child.stderr.on('data', (d) => {
    err += d;
    output += d;
    const m = /live view on (ws:\/\/\S+)/.exec(err);
    if (m) resolve(m[1]);
  });
  child.on('exit', (code) => reject(new Error(`uno exited (${code}) before listening:\n${output}`)));
});
const exited = new Promise((resolve) => child.on('exit', (code) => resolve(code)));
const timer = setTimeout(() => { fail('uno did not finish within 120 s'); child.kill('SIGKILL'); }, 120000);

// A client that subscribes to `topics` once advertised; onMessage(topic, json, raw) for each message.
function connect(name, topics, onMessage) {
  const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  const topicBySubscription = new Map();
  const state = { ws, client, serverInfo: null, channels: [], subscribed: null };
  state.subscribed = new Promise((resolve) => {
    client.on('serverInfo', (info) => { state.serverInfo = info; });
    client.on('advertise', (channels) => {
      state.channels.push(...channels);
      for (const c of channels) if (topics.includes(c.topic)) topicBySubscription.set(client.subscribe(c.id), c.topic);
      resolve();
    });
  });
  client.on('error', (e) => { if (name === 'watcher') fail(`${name}: ${e.message}`); });
  client.on('message', ({ subscriptionId, timestamp, data }) => {
    const topic = topicBySubscription.get(subscriptionId);
    if (!topic) { fail(`${name}: message for unknown subscription ${subscriptionId}`); return; }
    const text = decoder.decode(data);
    let json;
    try { json = JSON.parse(text); } catch (e) { fail(`${name}: ${topic}: not JSON: ${text.slice(0, 80)}`); return; }
    onMessage(topic, json, timestamp);
  });
  return state;
}

const leaverGot = { n: 0 };
const leaver = connect('leaver', ['/uno/state'], () => {
  if (++leaverGot.n === 3) leaver.ws.terminate();
});
await leaver.subscribed;
const sleeper = connect('sleeper', ['/uno/pose', '/uno/path', '/uno/state'], () => { sleeper.ws._socket.pause(); });
await sleeper.subscribed;
const got = { pose: [], state: [], path: [] };
const watcher = connect('watcher', ['/uno/pose', '/uno/path', '/uno/state'], (topic, json, t) => {
  got[topic.slice(5)].push({ json, t });
});
await watcher.subscribed;
const code = await exited;
clearTimeout(timer);
await new Promise((r) => setTimeout(r, 200));
if (code !== 0) fail(`uno exited ${code}:\n${output}`);

if (watcher.serverInfo?.name !== 'uno') fail(`serverInfo ${JSON.stringify(watcher.serverInfo)}`);
const advertised = watcher.channels.map((c) => `${c.topic}:${c.schemaName}:${c.encoding}`).sort().join();
if (advertised !== '/uno/path:foxglove.PosesInFrame:json,/uno/pose:foxglove.PoseInFrame:json,/uno/state:uno.TrackingState:json') fail(`advertised ${advertised}`);
for (const c of watcher.channels) { try { JSON.parse(c.schema); } catch (e) { fail(`${c.topic}: schema is not JSON`); } }

const poses = readFileSync(trajectoryPath, 'utf8').split('\n').filter((l) => l.trim() && !l.startsWith('#'))
  .map((l) => l.trim().split(/\s+/).map(Number));
const close = (a, b) => Math.abs(a - b) <= 1e-6;
function checkPose(where, p, want) {
  [p.position.x, p.position.y, p.position.z].forEach((v, i) => { if (!close(v, want[1 + i])) fail(`${where} position[${i}] ${v} vs ${want[1 + i]}`); });
  const q = p.orientation;
  const dot = q.x * want[4] + q.y * want[5] + q.z * want[6] + q.w * want[7];
  if (!close(Math.abs(dot), 1)) fail(`${where} orientation differs (|dot| ${Math.abs(dot)})`);
}
if (got.pose.length !== poses.length) fail(`${got.pose.length} /uno/pose messages, ${poses.length} poses in the trajectory`);
got.pose.forEach(({ json, t }, i) => {
  const want = poses[i];
  if (!want) return;
  const stamp = json.timestamp.sec + json.timestamp.nsec * 1e-9;
  if (!close(stamp, want[0]) || !close(Number(t) * 1e-9, want[0])) fail(`pose ${i}: time ${stamp} vs ${want[0]}`);
  if (json.frame_id !== 'world') fail(`pose ${i}: frame_id ${json.frame_id}`);
  checkPose(`pose ${i} (t=${want[0]})`, json.pose, want);
});
if (got.state.length !== frames) fail(`${got.state.length} /uno/state messages for ${frames} frames`);
got.state.forEach(({ json }, i) => { if (json.index !== i || typeof json.keyframe !== 'boolean') fail(`state ${i}: ${JSON.stringify(json)}`); });
const path = got.path.at(-1)?.json;
if (!path) fail('no /uno/path message');
else {
  if (path.poses.length !== poses.length) fail(`the last path has ${path.poses.length} poses, the trajectory ${poses.length}`);
  path.poses.forEach((p, i) => { if (poses[i]) checkPose(`path pose ${i}`, p, poses[i]); });
}
if (leaverGot.n < 3) fail(`the leaver got ${leaverGot.n} messages`);
const summary = /foxglove: (.*)/.exec(output);
if (!summary || !/3 clients/.test(summary[1])) fail(`summary: ${summary ? summary[1] : 'none'}`);
watcher.client.close();
sleeper.ws.terminate();

if (errors.length) { console.log(errors.join('\n')); process.exit(1); }
console.log(`foxglove: ${got.pose.length} poses, ${got.state.length} states, ${got.path.length} paths decoded by @foxglove/ws-protocol; ${summary[1]}`);
