// The checks of uno's Foxglove channels that the live view
// (check_foxglove.mjs) and the MCAP file (check_mcap.mjs) share: both carry
// the same channels with the same texts. `got` holds each channel's
// messages by topic without "/uno/" ({ json, t }, t the log time in ns);
// each check reports through fail(text).
import { readFileSync } from 'node:fs';

export const close = (a, b, tolerance = 1e-6) => Math.abs(a - b) <= tolerance;

// A TUM trajectory: [t, x, y, z, qx, qy, qz, qw] per pose.
export function readTrajectory(path) {
  return readFileSync(path, 'utf8').split('\n').filter((l) => l.trim() && !l.startsWith('#'))
    .map((l) => l.trim().split(/\s+/).map(Number));
}

export function checkPose(fail, where, p, want) {
  [p.position.x, p.position.y, p.position.z].forEach((v, i) => { if (!close(v, want[1 + i])) fail(`${where} position[${i}] ${v} vs ${want[1 + i]}`); });
  const q = p.orientation;
  const dot = q.x * want[4] + q.y * want[5] + q.z * want[6] + q.w * want[7];
  if (!close(Math.abs(dot), 1)) fail(`${where} orientation differs (|dot| ${Math.abs(dot)})`);
}

// Every /uno/pose against the trajectory, one /uno/state per frame, the last /uno/path along the whole trajectory.
export function checkPoseChannels(fail, got, poses, frames) {
  if (got.pose.length !== poses.length) fail(`${got.pose.length} /uno/pose messages, ${poses.length} poses in the trajectory`);
  got.pose.forEach(({ json, t }, i) => {
    const want = poses[i];
    if (!want) return;
    const stamp = json.timestamp.sec + json.timestamp.nsec * 1e-9;
    if (!close(stamp, want[0]) || !close(Number(t) * 1e-9, want[0])) fail(`pose ${i}: time ${stamp} vs ${want[0]}`);
    if (json.frame_id !== 'world') fail(`pose ${i}: frame_id ${json.frame_id}`);
    checkPose(fail, `pose ${i} (t=${want[0]})`, json.pose, want);
  });
  if (got.state.length !== frames) fail(`${got.state.length} /uno/state messages for ${frames} frames`);
  got.state.forEach(({ json }, i) => { if (json.index !== i || typeof json.keyframe !== 'boolean') fail(`state ${i}: ${JSON.stringify(json)}`); });
  const path = got.path.at(-1)?.json;
  if (!path) { fail('no /uno/path message'); return; }
  if (path.frame_id !== 'world' || path.poses.length !== poses.length) fail(`the last path: ${path.frame_id}, ${path.poses.length} poses of ${poses.length}`);
  path.poses.forEach((p, i) => { if (poses[i]) checkPose(fail, `path pose ${i}`, p, poses[i]); });
}

// One /uno/image (a whole, not flat, mono8 image of width x height), its
// /uno/features (on it, as many as its /uno/stages says are tracked) and
// its /uno/stages (every VO stage, adding up to the total).
export function checkFrameMessages(fail, where, image, features, stages, width, height) {
  if (image.encoding !== 'mono8' || image.frame_id !== 'camera' || image.width !== width || image.height !== height || image.step !== width) {
    fail(`${where}: ${image.encoding} ${image.frame_id} ${image.width}x${image.height} step ${image.step}, expected ${width}x${height}`);
  }
  const pixels = Buffer.from(image.data, 'base64');
  if (pixels.length !== image.step * image.height) fail(`${where}: ${pixels.length} bytes of pixels`);
  let sum = 0, sum2 = 0;
  for (const v of pixels) { sum += v; sum2 += v * v; }
  const mean = sum / pixels.length;
  if (!(sum2 / pixels.length - mean * mean > 25)) fail(`${where}: a flat image (mean ${mean})`);
  if (!features || !stages) { fail(`${where}: no features or stage times of its time`); return; }
  const inside = (p) => p.x >= -0.5 && p.x <= width - 0.5 && p.y >= -0.5 && p.y <= height - 0.5;
  if (features.points.length !== 2 || !features.points.every((g) => g.type === 1 && g.points.every(inside))) fail(`${where}: features off the image`);
  else {
    const [withLandmark, trackOnly] = features.points;
    if (withLandmark.points.length !== stages.landmarks || withLandmark.points.length + trackOnly.points.length !== stages.tracked) {
      fail(`${where}: ${withLandmark.points.length}+${trackOnly.points.length} points, stages say ${stages.landmarks} of ${stages.tracked}`);
    }
  }
  if (stages.tracked < 20) fail(`${where}: only ${stages.tracked} tracked features`);
  checkStageTimes(fail, where, stages);
}

const kStageNames = ['affine_refinement', 'bundle_solve', 'corners', 'depth_prior', 'initialisation', 'klt', 'pnp',
  'pyramid', 'templates', 'total', 'triangulation'].join();

export function checkStageTimes(fail, where, stages) {
  const names = Object.keys(stages.ms_per_frame);
  if (names.slice().sort().join() !== kStageNames) fail(`${where}: stage names ${names}`);
  const sum = names.filter((n) => n !== 'total').reduce((a, n) => a + stages.ms_per_frame[n], 0);
  if (!close(sum, stages.ms_per_frame.total, 1e-3 * Math.max(1, sum)) || !(stages.ms_per_frame.total > 0)) {
    fail(`${where}: stage total ${stages.ms_per_frame.total} vs ${sum}`);
  }
}
