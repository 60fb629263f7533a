// Reads the MCAP file `uno run --out RUN.mcap` wrote with the npm package
// @mcap/core (Foxglove's reader, not uno's code) and checks it against the
// TUM trajectory and the camera of the same replay:
//   node check_mcap.mjs RUN.mcap TRAJECTORY FRAMES WIDTH HEIGHT FX FY CX CY DEFERRED
// (the source camera's calibration as `uno run` prints it; DEFERRED: the
// frame copies the run's `mcap:` line says were deferred).
// - indexed reading (summary, statistics, chunk indexes, summary CRC);
// - streaming reading with CRC validation (chunk CRCs, the data section);
// - the live view's seven channels, schemas and JSON encoding;
// - every /uno/pose against the trajectory, one /uno/state per frame, the
//   last /uno/path along the whole trajectory, at most one path a second;
// - the image channels at most every 200 ms of capture time (exactly the
//   frames that rate picks when no copy was deferred): each /uno/image a
//   whole mono8 image of the calibration's size, its /uno/features on it and
//   as many as /uno/stages says are tracked, the stage names, and the
//   /uno/camera_info K matrix: the camera's, scaled to the image;
// - a power loss: the file cut at many points (around and inside every
//   chunk) must still give, streamed, exactly the messages of every chunk
//   complete before the cut.
// Exits 0 when everything holds, 1 with one line per failure.
import { readFileSync } from 'node:fs';
import { McapIndexedReader, McapStreamReader } from '@mcap/core';
import { checkFrameMessages, checkPoseChannels, close, readTrajectory } from './channel_checks.mjs';

const [mcapPath, trajectoryPath, framesText, ...cameraText] = process.argv.slice(2);
const [camWidth, camHeight, fx, fy, cx, cy, deferred] = cameraText.map(Number);
const bytes = new Uint8Array(readFileSync(mcapPath));
const errors = [];
const fail = (text) => { if (errors.length < 40) errors.push(text); };
const poses = readTrajectory(trajectoryPath);

function stream(prefix) {
  const reader = new McapStreamReader({ validateCrcs: true });
  reader.append(prefix);
  const messages = [];
  const channels = new Map();
  for (let record; (record = reader.nextRecord());) {
    if (record.type === 'Channel') channels.set(record.id, record.topic);
    if (record.type === 'Message') messages.push({ topic: channels.get(record.channelId), logTime: record.logTime });
  }
  return { messages, done: reader.done() };
}

const readable = {
  size: async () => BigInt(bytes.length),
  read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
};

const reader = await McapIndexedReader.Initialize({ readable });
const wantChannels = ['/uno/camera_info:foxglove.CameraCalibration', '/uno/features:foxglove.ImageAnnotations',
  '/uno/image:foxglove.RawImage', '/uno/path:foxglove.PosesInFrame', '/uno/pose:foxglove.PoseInFrame',
  '/uno/stages:uno.StageTimes', '/uno/state:uno.TrackingState'].join();
const channels = [...reader.channelsById.values()];
const gotChannels = channels.map((c) => `${c.topic}:${reader.schemasById.get(c.schemaId)?.name}`).sort().join();
if (gotChannels !== wantChannels) fail(`channels ${gotChannels}`);
for (const c of channels) if (c.messageEncoding !== 'json') fail(`${c.topic}: encoding ${c.messageEncoding}`);
for (const s of reader.schemasById.values()) {
  try { JSON.parse(new TextDecoder().decode(s.data)); } catch (e) { fail(`${s.name}: schema is not JSON`); }
  if (s.encoding !== 'jsonschema') fail(`${s.name}: schema encoding ${s.encoding}`);
}

const decoder = new TextDecoder();
const got = { pose: [], state: [], path: [], image: [], features: [], camera_info: [], stages: [] };
let total = 0;
for await (const m of reader.readMessages()) {
  const topic = reader.channelsById.get(m.channelId).topic;
  got[topic.slice(5)].push({ json: JSON.parse(decoder.decode(m.data)), t: m.logTime });
  total++;
}

checkPoseChannels(fail, got, poses, +framesText);
checkPath();
checkFrameChannels();
const stats = reader.statistics;
if (!stats || Number(stats.messageCount) !== total) fail(`statistics ${stats && stats.messageCount} messages, read ${total}`);
if (reader.chunkIndexes.length < 2) fail(`${reader.chunkIndexes.length} chunk(s): the cut test needs several`);

// The paths but the last (written at the end) at least a second apart.
function checkPath() {
  for (let i = 1; i + 1 < got.path.length; i++) {
    if (got.path[i].t - got.path[i - 1].t < 1000000000n) fail(`paths ${i - 1} and ${i} under a second apart`);
  }
}

// The frames 5 Hz of capture time picks: the first, then the first at least 200 ms after the last picked.
function pickedFrames() {
  const picked = [];
  for (const { t } of got.state) if (picked.length === 0 || t - picked.at(-1) >= 200000000n) picked.push(t);
  return picked;
}

function checkFrameChannels() {
  const picked = pickedFrames();
  const imageTimes = got.image.map(({ t }) => t);
  if (deferred === 0 && imageTimes.join() !== picked.join()) fail(`images at ${imageTimes}, expected ${picked}`);
  if (got.image.length < 2) fail(`${got.image.length} images`);
  for (let i = 1; i < imageTimes.length; i++) if (imageTimes[i] - imageTimes[i - 1] < 200000000n) fail(`images ${i - 1}, ${i} under 200 ms apart`);
  const stateTimes = new Set(got.state.map(({ t }) => t));
  for (const list of ['features', 'camera_info', 'stages']) {
    if (got[list].map(({ t }) => t).join() !== imageTimes.join()) fail(`/uno/${list} not one per image, at its time`);
  }
  const width = Math.round(camWidth * Math.min(1, 320 / camWidth, 240 / camHeight));
  const height = Math.round(camHeight * Math.min(1, 320 / camWidth, 240 / camHeight));
  const sx = width / camWidth, sy = height / camHeight;
  const wantK = [fx * sx, 0, (cx + 0.5) * sx - 0.5, 0, fy * sy, (cy + 0.5) * sy - 0.5, 0, 0, 1];
  got.image.forEach(({ json, t }, i) => {
    const where = `image ${i} (t=${t})`;
    if (!stateTimes.has(t)) fail(`${where}: no frame of its time`);
    const stamp = BigInt(json.timestamp.sec) * 1000000000n + BigInt(json.timestamp.nsec);
    if (stamp !== t) fail(`${where}: stamped ${stamp}`);
    checkFrameMessages(fail, where, json, got.features[i]?.json, got.stages[i]?.json, width, height);
    const c = got.camera_info[i]?.json;
    if (!c) return;
    if (c.width !== width || c.height !== height || c.frame_id !== 'camera') fail(`${where}: camera_info ${c.width}x${c.height} ${c.frame_id}`);
    if (c.K.length !== 9 || !c.K.every((k, j) => close(k, wantK[j]))) fail(`${where}: camera_info K ${c.K}, expected ${wantK}`);
    if (c.P.length !== 12 || c.P[0] !== c.K[0] || c.P[2] !== c.K[2] || c.P[5] !== c.K[4] || c.P[6] !== c.K[5]) fail(`${where}: camera_info P ${c.P}`);
    if (c.distortion_model !== 'plumb_bob' || c.D.length !== 5) fail(`${where}: camera_info D ${c.distortion_model} ${c.D}`);
  });
}

const whole = stream(bytes);
if (!whole.done) fail('the stream reader did not reach the footer');
if (whole.messages.length !== total) fail(`streamed ${whole.messages.length} messages of ${total}`);

const perChunk = messagesPerChunk();
// Power loss: cuts through the header, schemas and channels (every 97th
// byte before the first chunk), and around and inside every chunk: its
// first bytes, seven points inside (images included), its last bytes.
const cutPoints = new Set();
const firstChunk = reader.chunkIndexes.length > 0 ? Number(reader.chunkIndexes[0].chunkStartOffset) : bytes.length;
for (let cut = 8; cut < firstChunk; cut += 97) cutPoints.add(cut);
for (const c of reader.chunkIndexes) {
  const start = Number(c.chunkStartOffset), end = start + Number(c.chunkLength);
  for (const d of [-1, 0, 1, 2, 30]) cutPoints.add(start + d);
  for (let k = 1; k <= 7; k++) cutPoints.add(start + Math.floor(((end - start) * k) / 8));
  for (const d of [-2, -1, 0, 1]) cutPoints.add(end + d);
}
let cuts = 0;
for (const cut of [...cutPoints].filter((c) => c > 0 && c < bytes.length).sort((a, b) => a - b)) {
  cuts++;
  let streamed;
  try { streamed = stream(bytes.subarray(0, cut)).messages; } catch (e) { fail(`cut at ${cut}: ${e.message}`); continue; }
  const complete = reader.chunkIndexes.filter((c) => Number(c.chunkStartOffset + c.chunkLength) <= cut).length;
  const wantCount = perChunk.slice(0, complete).reduce((a, b) => a + b, 0);
  if (streamed.length !== wantCount) fail(`cut at ${cut}: ${streamed.length} messages, expected ${wantCount} (${complete} complete chunks)`);
  for (let i = 0; i < streamed.length; i++) {
    if (streamed[i].logTime !== whole.messages[i].logTime || streamed[i].topic !== whole.messages[i].topic) { fail(`cut at ${cut}: message ${i} differs`); break; }
  }
}

// Messages in each chunk, in file order, from a streamed read that keeps chunk boundaries.
function messagesPerChunk() {
  const r = new McapStreamReader({ validateCrcs: true, includeChunks: true });
  r.append(bytes);
  const counts = [];
  for (let record; (record = r.nextRecord());) {
    if (record.type === 'Chunk') counts.push(0);
    if (record.type === 'Message') counts[counts.length - 1]++;
  }
  return counts;
}

console.log(`@mcap/core: ${reader.chunkIndexes.length} chunks, ${got.pose.length} poses, ${got.state.length} states, ` +
  `${got.path.length} paths, ${got.image.length} images (with features, calibration, stage times); ${cuts} cuts checked`);
for (const e of errors) console.log('FAIL ' + e);
process.exit(errors.length === 0 ? 0 : 1);
