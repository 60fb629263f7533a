#!/usr/bin/env python3
"""Scale drift of a monocular trajectory: estimated over true path length in
the first and the second half of the frames both have a pose in (TUM files,
matched by time within 20 ms). Prints: ratio_first ratio_second second/first."""
import sys


def read_tum(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith('#') or not line.strip():
                continue
            v = [float(x) for x in line.split()]
            rows.append((v[0], v[1:4]))
    return rows


def length(points):
    return sum(sum((a - b) ** 2 for a, b in zip(p, q)) ** 0.5 for p, q in zip(points, points[1:]))


def main():
    est, gt = read_tum(sys.argv[1]), read_tum(sys.argv[2])
    pairs, j = [], 0
    for t, p in est:
        while j + 1 < len(gt) and abs(gt[j + 1][0] - t) <= abs(gt[j][0] - t):
            j += 1
        if gt and abs(gt[j][0] - t) <= 0.02:
            pairs.append((p, gt[j][1]))
    if len(pairs) < 4:
        print("n/a n/a n/a")
        return
    half = len(pairs) // 2
    ratios = []
    for part in (pairs[:half + 1], pairs[half:]):
        true_m = length([g for _, g in part])
        ratios.append(length([e for e, _ in part]) / true_m if true_m > 0 else float('nan'))
    print(f"{ratios[0]:.4g} {ratios[1]:.4g} {ratios[1] / ratios[0]:.4f}")


main()
