// Watches `uno run --foxglove` with Foxglove's own client, the npm package
// @foxglove/ws-protocol (over the ws package's WebSocket), not uno's code:
//   node check_foxglove.mjs TRAJECTORY FRAMES UNO [ARGS...]
// starts `UNO ARGS --foxglove 127.0.0.1:0 --foxglove-wait --out TRAJECTORY`
// and connects three clients:
// - "watcher": subscribes to every channel and decodes every message;
//   each /uno/pose must equal the trajectory file's pose of its time, one
//   /uno/state per frame, and the last /uno/path must end at the last pose;
//   each /uno/image a whole mono8 image of the /uno/camera_info size, with
//   an /uno/features of the same time whose points lie on it and number
//   what /uno/stages says was tracked, and the stage times add up;
// - "leaver": subscribes to /uno/state and drops the connection (no close
//   handshake) after a few messages, mid-stream;
// - "sleeper": subscribes to everything and stops reading.
// Neither of the last two may stall the run: uno must exit 0 on time.
// Exits 0 when everything holds, 1 with one line per failure.
import { spawn } from 'node:child_process';
import protocol from '@foxglove/ws-protocol';
import WebSocket from 'ws';
import { checkFrameMessages, checkPoseChannels, checkStageTimes, readTrajectory } from './channel_checks.mjs';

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
const allTopics = ['/uno/pose', '/uno/path', '/uno/state', '/uno/image', '/uno/features', '/uno/camera_info', '/uno/stages'];
const sleeper = connect('sleeper', allTopics, () => { sleeper.ws._socket.pause(); });
await sleeper.subscribed;
const got = { pose: [], state: [], path: [], image: [], features: [], camera_info: [], stages: [] };
const watcher = connect('watcher', allTopics, (topic, json, t) => {
  got[topic.slice(5)].push({ json, t });
});
await watcher.subscribed;
const code = await exited;
clearTimeout(timer);
await new Promise((r) => setTimeout(r, 200));
if (code !== 0) fail(`uno exited ${code}:\n${output}`);

if (watcher.serverInfo?.name !== 'uno') fail(`serverInfo ${JSON.stringify(watcher.serverInfo)}`);
const advertised = watcher.channels.map((c) => `${c.topic}:${c.schemaName}:${c.encoding}`).sort().join();
const wantAdvertised = ['/uno/camera_info:foxglove.CameraCalibration:json', '/uno/features:foxglove.ImageAnnotations:json',
  '/uno/image:foxglove.RawImage:json', '/uno/path:foxglove.PosesInFrame:json', '/uno/pose:foxglove.PoseInFrame:json',
  '/uno/stages:uno.StageTimes:json', '/uno/state:uno.TrackingState:json'].join();
if (advertised !== wantAdvertised) fail(`advertised ${advertised}`);
for (const c of watcher.channels) { try { JSON.parse(c.schema); } catch (e) { fail(`${c.topic}: schema is not JSON`); } }

const poses = readTrajectory(trajectoryPath);
checkPoseChannels(fail, got, poses, frames);
checkFrameChannels(poses);
if (leaverGot.n < 3) fail(`the leaver got ${leaverGot.n} messages`);
const summary = /foxglove: (.*)/.exec(output);
if (!summary || !/3 clients/.test(summary[1])) fail(`summary: ${summary ? summary[1] : 'none'}`);
watcher.client.close();

// The image channels: sampled frames (at most 5 Hz, the first frame always), each image with its features, its
// calibration and its stage times of the same time.
function checkFrameChannels(poses) {
  const calibration = got.camera_info.at(-1)?.json;
  if (!calibration) { fail('no /uno/camera_info message'); return; }
  const { width, height, K, P, D } = calibration;
  if (!(width > 0 && width <= 320 && height > 0 && height <= 240)) fail(`camera_info ${width}x${height}`);
  if (K.length !== 9 || !(K[0] > 0 && K[4] > 0 && K[2] > 0 && K[2] < width && K[5] > 0 && K[5] < height) || K[8] !== 1) fail(`camera_info K ${K}`);
  if (P.length !== 12 || P[0] !== K[0] || P[2] !== K[2] || P[6] !== K[5]) fail(`camera_info P ${P} vs K ${K}`);
  if (!['plumb_bob', 'kannala_brandt'].includes(calibration.distortion_model) || D.length < 4) fail(`camera_info D ${calibration.distortion_model} ${D}`);
  if (got.image.length < 1) fail('no /uno/image message');
  if (got.image.length > got.stages.length) fail(`${got.image.length} images, ${got.stages.length} stage times`);
  const times = new Set(poses.map((p) => p[0].toFixed(6)));
  const byTime = (list) => new Map(list.map(({ json, t }) => [String(t), json]));
  const features = byTime(got.features), stages = byTime(got.stages);
  got.image.forEach(({ json, t }, i) => {
    if (!times.has((Number(t) * 1e-9).toFixed(6))) fail(`image ${i}: time ${t} is no frame's in the trajectory`);
    checkFrameMessages(fail, `image ${i}`, json, features.get(String(t)), stages.get(String(t)), width, height);
  });
  let frames = 0;
  got.stages.forEach(({ json }, i) => {
    frames += json.frames;
    checkStageTimes(fail, `stages ${i}`, json);
  });
  if (frames > got.state.length) fail(`the stage times cover ${frames} frames of ${got.state.length}`);
}
sleeper.ws.terminate();

if (errors.length) { console.log(errors.join('\n')); process.exit(1); }
console.log(`foxglove: ${got.pose.length} poses, ${got.state.length} states, ${got.path.length} paths, ${got.image.length} images (with features, calibration, stage times) decoded by @foxglove/ws-protocol; ${summary[1]}`);
