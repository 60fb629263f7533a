// Reads the MCAP file `uno run --out RUN.mcap` wrote with the npm package
// @mcap/core (Foxglove's reader, not uno's code) and checks it against the
// TUM trajectory of the same replay:
//   node check_mcap.mjs RUN.mcap TRAJECTORY FRAMES
// - indexed reading (summary, statistics, chunk indexes, summary CRC);
// - streaming reading with CRC validation (chunk CRCs, the data section);
// - every /uno/pose against the trajectory, one /uno/state per frame;
// - a power loss: the file cut at many points must still give, streamed,
//   exactly the messages of every chunk complete before the cut.
// Exits 0 when everything holds, 1 with one line per failure.
import { readFileSync } from 'node:fs';
import { McapIndexedReader, McapStreamReader } from '@mcap/core';

const [mcapPath, trajectoryPath, framesText] = process.argv.slice(2);
const bytes = new Uint8Array(readFileSync(mcapPath));
const errors = [];
const fail = (text) => { if (errors.length < 40) errors.push(text); };
const poses = readFileSync(trajectoryPath, 'utf8').split('\n').filter((l) => l.trim() && !l.startsWith('#'))
  .map((l) => l.trim().split(/\s+/).map(Number));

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
const topics = [...reader.channelsById.values()].map((c) => c.topic).sort();
if (topics.join() !== '/uno/pose,/uno/state') fail(`channels ${topics}`);
const schemas = [...reader.schemasById.values()].map((s) => s.name).sort();
if (schemas.join() !== 'foxglove.PoseInFrame,uno.TrackingState') fail(`schemas ${schemas}`);
const decoder = new TextDecoder();
let next = 0, states = 0;
for await (const m of reader.readMessages()) {
  const topic = reader.channelsById.get(m.channelId).topic;
  const data = JSON.parse(decoder.decode(m.data));
  if (topic === '/uno/state') { states++; continue; }
  const want = poses[next++];
  if (!want) { fail('more poses than the trajectory'); continue; }
  const t = data.timestamp.sec + data.timestamp.nsec * 1e-9;
  if (Math.abs(t - want[0]) > 1e-6 || Math.abs(Number(m.logTime) * 1e-9 - want[0]) > 1e-6) fail(`time ${t} vs ${want[0]}`);
  const p = data.pose.position, q = data.pose.orientation;
  [p.x, p.y, p.z].forEach((v, i) => { if (Math.abs(v - want[1 + i]) > 1e-6) fail(`t=${want[0]} position[${i}] ${v} vs ${want[1 + i]}`); });
  const dot = q.x * want[4] + q.y * want[5] + q.z * want[6] + q.w * want[7];
  if (Math.abs(Math.abs(dot) - 1) > 1e-6) fail(`t=${want[0]} orientation differs (|dot| ${Math.abs(dot)})`);
  if (data.frame_id !== 'world') fail(`frame_id ${data.frame_id}`);
}
if (next !== poses.length) fail(`${next} poses in the MCAP, ${poses.length} in the trajectory`);
if (states !== +framesText) fail(`${states} /uno/state messages for ${framesText} frames`);
const stats = reader.statistics;
if (!stats || Number(stats.messageCount) !== next + states) fail(`statistics ${stats && stats.messageCount}`);
if (reader.chunkIndexes.length < 2) fail(`${reader.chunkIndexes.length} chunk(s): the cut test needs several`);

const whole = stream(bytes);
if (!whole.done) fail('the stream reader did not reach the footer');
if (whole.messages.length !== next + states) fail(`streamed ${whole.messages.length} messages`);

const perChunk = messagesPerChunk();
// Power loss: cut everywhere (every 97th byte), compare with the chunks complete before the cut.
let cuts = 0;
for (let cut = 8; cut < bytes.length; cut += 97, cuts++) {
  let got;
  try { got = stream(bytes.subarray(0, cut)).messages; } catch (e) { fail(`cut at ${cut}: ${e.message}`); continue; }
  const complete = reader.chunkIndexes.filter((c) => Number(c.chunkStartOffset + c.chunkLength) <= cut).length;
  const wantCount = perChunk.slice(0, complete).reduce((a, b) => a + b, 0);
  if (got.length !== wantCount) fail(`cut at ${cut}: ${got.length} messages, expected ${wantCount} (${complete} complete chunks)`);
  for (let i = 0; i < got.length; i++) {
    if (got[i].logTime !== whole.messages[i].logTime || got[i].topic !== whole.messages[i].topic) { fail(`cut at ${cut}: message ${i} differs`); break; }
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

console.log(`@mcap/core: ${reader.chunkIndexes.length} chunks, ${next} poses, ${states} states; ${cuts} cuts checked`);
for (const e of errors) console.log('FAIL ' + e);
process.exit(errors.length === 0 ? 0 : 1);
