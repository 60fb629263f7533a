// Decodes the bytes `uno run --mavlink` sent (a capture file) with the npm
// package node-mavlink, an implementation nobody on the uno team wrote, and
// checks every field against the TUM trajectory file of the same run:
//   node check_mavlink.mjs CAPTURE TRAJECTORY FRAMES SYSTEM COMPONENT RESETS
// Exits 0 when everything matches, 1 with one line per mismatch otherwise.
// The frame conventions are re-derived here (not taken from uno's code):
// world MAV_FRAME_LOCAL_FRD, body MAV_FRAME_BODY_FRD, forward = optical z,
// right = optical x, down = optical y.
import { readFileSync } from 'node:fs';
import { Readable } from 'node:stream';
import { MavLinkPacketSplitter, MavLinkPacketParser, minimal, common } from 'node-mavlink';

const [capturePath, trajectoryPath, framesText, systemText, componentText, resetsText] = process.argv.slice(2);
const expected = { frames: +framesText, system: +systemText, component: +componentText, resets: +resetsText };
const errors = [];
const fail = (text) => { if (errors.length < 40) errors.push(text); };

// ---- the trajectory: t tx ty tz qx qy qz qw, camera-to-world, optical axes
const poses = readFileSync(trajectoryPath, 'utf8').split('\n').filter((l) => l.trim() && !l.startsWith('#')).map((l) => {
  const v = l.trim().split(/\s+/).map(Number);
  return { t: v[0], p: [v[1], v[2], v[3]], q: [v[7], v[4], v[5], v[6]] };  // q as w x y z
});

const quatToMat = ([w, x, y, z]) => [
  [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
  [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
  [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
];
const mul = (A, B) => A.map((row) => [0, 1, 2].map((j) => row[0] * B[0][j] + row[1] * B[1][j] + row[2] * B[2][j]));
const T = (A) => [0, 1, 2].map((i) => [0, 1, 2].map((j) => A[j][i]));
const apply = (A, v) => A.map((row) => row[0] * v[0] + row[1] * v[1] + row[2] * v[2]);
// optical -> FRD: FRD x = optical z, FRD y = optical x, FRD z = optical y
const P = [[0, 0, 1], [1, 0, 0], [0, 1, 0]];
const frd = (pose) => ({ R: mul(mul(P, quatToMat(pose.q)), T(P)), p: apply(P, pose.p) });
// rotation vector of a rotation matrix (angle < pi)
const logSO3 = (R) => {
  const c = Math.min(1, Math.max(-1, (R[0][0] + R[1][1] + R[2][2] - 1) / 2));
  const angle = Math.acos(c);
  const w = [R[2][1] - R[1][2], R[0][2] - R[2][0], R[1][0] - R[0][1]];
  const k = angle < 1e-9 ? 0.5 : angle / (2 * Math.sin(angle));
  return w.map((x) => x * k);
};

const close = (a, b, tol) => Math.abs(a - b) <= tol * Math.max(1, Math.abs(b));
const checkVec = (what, got, want, tol) => {
  for (let i = 0; i < want.length; i++) if (!close(got[i], want[i], tol)) fail(`${what}[${i}] = ${got[i]}, expected ${want[i]}`);
};

// ---- decode
const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY };
const splitter = new MavLinkPacketSplitter();
const packets = [];
Readable.from([readFileSync(capturePath)]).pipe(splitter).pipe(new MavLinkPacketParser())
  .on('data', (packet) => packets.push(packet))
  .on('end', () => {
    check();
    console.log(`node-mavlink: ${splitter.validPackages} valid, ${splitter.invalidPackages} invalid frames; ` +
                `${packets.filter((p) => p.header.msgid === 331).length} ODOMETRY, ` +
                `${packets.filter((p) => p.header.msgid === 0).length} HEARTBEAT; ${poses.length} trajectory poses`);
    for (const e of errors) console.log('MISMATCH ' + e);
    process.exit(errors.length === 0 ? 0 : 1);
  });

function check() {
  if (splitter.invalidPackages !== 0) fail(`${splitter.invalidPackages} frame(s) failed node-mavlink's CRC check`);
  let seq = null;
  const odometry = [];
  let heartbeats = 0;
  for (const packet of packets) {
    const h = packet.header;
    if (h.magic !== 0xfd) fail(`frame ${h.seq}: not MAVLink 2 (magic ${h.magic})`);
    if (h.sysid !== expected.system || h.compid !== expected.component) fail(`frame ${h.seq}: ids ${h.sysid}/${h.compid}`);
    if (seq !== null && h.seq !== (seq + 1) % 256) fail(`sequence ${seq} -> ${h.seq}`);
    seq = h.seq;
    const clazz = REGISTRY[h.msgid];
    if (!clazz) { fail(`unknown message ${h.msgid}`); continue; }
    const m = packet.protocol.data(packet.payload, clazz);
    if (h.msgid === 0) {
      heartbeats++;
      if (m.type !== 18 || m.autopilot !== 8 || m.systemStatus !== 4 || m.mavlinkVersion !== 3) {
        fail(`HEARTBEAT fields ${JSON.stringify(m)}`);
      }
    } else if (h.msgid === 331) {
      odometry.push(m);
    } else {
      fail(`unexpected message ${h.msgid}`);
    }
  }
  if (heartbeats < 1) fail('no HEARTBEAT');
  if (odometry.length !== expected.frames) fail(`${odometry.length} ODOMETRY for ${expected.frames} frames`);
  checkOdometry(odometry);
}

function checkOdometry(odometry) {
  let next = 0;  // the next trajectory pose
  let previous = null;  // the FRD pose of the previous message, if it had one
  let resets = 0;
  for (const m of odometry) {
    if (m.frameId !== 20 || m.childFrameId !== 12 || m.estimatorType !== 2) fail(`frames ${m.frameId}/${m.childFrameId}`);
    if (!Number.isNaN(m.poseCovariance[0]) || !Number.isNaN(m.velocityCovariance[0])) fail('covariance[0] is not NaN');
    if (m.resetCounter < resets) fail(`reset_counter went back to ${m.resetCounter}`);
    const reset = m.resetCounter !== resets;
    resets = m.resetCounter;
    if (m.quality === -1) {
      if (![m.x, m.y, m.z, ...m.q].every(Number.isNaN)) fail(`t=${m.timeUsec}: failed quality with a pose`);
      previous = null;
      continue;
    }
    if (m.quality !== 100 && m.quality !== 50) fail(`quality ${m.quality}`);
    const pose = poses[next++];
    if (!pose) { fail(`ODOMETRY at ${m.timeUsec} us beyond the trajectory`); continue; }
    const wantUs = BigInt(Math.round(pose.t * 1e6));
    if (m.timeUsec !== wantUs) fail(`time_usec ${m.timeUsec}, trajectory ${wantUs}`);
    const now = frd(pose);
    checkVec(`t=${pose.t} position`, [m.x, m.y, m.z], now.p, 1e-5);
    const R = quatToMat(m.q);
    for (let i = 0; i < 3; i++) checkVec(`t=${pose.t} attitude row ${i}`, R[i], now.R[i], 1e-5);
    if (previous && !reset) {
      const dt = pose.t - previous.t;
      const vWorld = now.p.map((x, i) => (x - previous.p[i]) / dt);
      checkVec(`t=${pose.t} velocity`, [m.vx, m.vy, m.vz], apply(T(now.R), vWorld), 2e-3);
      const w = logSO3(mul(T(previous.R), now.R)).map((x) => x / dt);
      checkVec(`t=${pose.t} angular rate`, [m.rollspeed, m.pitchspeed, m.yawspeed], w, 2e-3);
    } else if (![m.vx, m.vy, m.vz].every(Number.isNaN)) {
      fail(`t=${pose.t}: velocity without a previous pose`);
    }
    previous = { ...now, t: pose.t };
  }
  if (next !== poses.length) fail(`${poses.length - next} trajectory poses without an ODOMETRY`);
  if (resets !== expected.resets) fail(`final reset_counter ${resets}, expected ${expected.resets}`);
}
