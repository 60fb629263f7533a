#!/usr/bin/awk -f
# Which motion each expert gets, from a `uno-train --moe` run's gate_pairs.csv
# (step,pair,expert,kept,rotation_deg,translation_per_depth; the motion is the
# chosen candidate's own, self-estimated). Per expert: pairs, share, mean
# rotation, mean translation / depth, and the Pearson correlation of "this
# expert chosen" (0 / 1) with each motion magnitude over all pairs.
#
#   awk -F, -v from=STEP -f bench/train/expert_motion.awk RUN/gate_pairs.csv
BEGIN { if (from == "") from = 0 }
NR == 1 || $1 < from { next }
{
  n++; e = $3; rot = $5; tr = $6
  count[e]++; srot[e] += rot; str[e] += tr
  R[n] = rot; T[n] = tr; E[n] = e
  mr += rot; mt += tr
  if (e > maxe) maxe = e
}
END {
  if (n == 0) { print "no pairs"; exit 1 }
  mr /= n; mt /= n
  for (i = 1; i <= n; i++) { vr += (R[i] - mr) ^ 2; vt += (T[i] - mt) ^ 2 }
  printf "%d pairs from step %d; mean rotation %.3f deg, mean translation/depth %.4f\n", n, from, mr, mt
  printf "%-7s %6s %6s %9s %11s %9s %9s\n", "expert", "pairs", "share", "rot_deg", "trans/depth", "r(rot)", "r(trans)"
  for (k = 0; k <= maxe; k++) {
    c = count[k] + 0; p = c / n
    cr = 0; ct = 0
    for (i = 1; i <= n; i++) { x = (E[i] == k) - p; cr += x * (R[i] - mr); ct += x * (T[i] - mt) }
    sx = sqrt(n * p * (1 - p))
    rr = (sx > 0 && vr > 0) ? cr / (sx * sqrt(vr)) : 0
    rt = (sx > 0 && vt > 0) ? ct / (sx * sqrt(vt)) : 0
    printf "%-7d %6d %6.3f %9.3f %11.4f %9.3f %9.3f\n", k, c, p, c ? srot[k] / c : 0, c ? str[k] / c : 0, rr, rt
  }
}
