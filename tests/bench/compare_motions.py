#!/usr/bin/env python3
"""Two trajectory CSVs of payload-cli (maxpayload --csv, limit --trajectory-csv, solve --csv)
compared joint by joint: the largest |q_a(t) - q_b(t)| over the motion (b interpolated
linearly onto a's times), each motion's range per joint, and the share of the time each
torque has the same sign in both. Angles in degrees (prismatic joints: millimetres are not
converted, read the column's unit).

  tests/bench/compare_motions.py A.csv B.csv
"""
import bisect
import csv
import math
import sys


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    data = [[float(x) for x in row] for row in rows[1:] if row]
    return header, data


def columns(header, prefix):
    return [i for i, name in enumerate(header) if name.split(" ")[0].rstrip("0123456789") == prefix]


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    ha, a = load(sys.argv[1])
    hb, b = load(sys.argv[2])
    qa, qb = columns(ha, "q"), columns(hb, "q")
    ua, ub = columns(ha, "u"), columns(hb, "u")
    if len(qa) != len(qb) or not qa:
        print("compare_motions.py: the files do not have the same joints", file=sys.stderr)
        return 2
    tb = [row[0] for row in b]

    def at(t, col):  # b's column at time t, linear between samples
        k = min(max(bisect.bisect_right(tb, t) - 1, 0), len(tb) - 2)
        w = (t - tb[k]) / (tb[k + 1] - tb[k])
        return (1.0 - w) * b[k][col] + w * b[k + 1][col]

    print(f"{'joint':6} {'max |dq| deg':>12} {'A range deg':>20} {'B range deg':>20} {'same torque sign':>17}")
    for j, (ca, cb) in enumerate(zip(qa, qb)):
        dq = max(abs(row[ca] - at(row[0], cb)) for row in a)
        ra = [row[ca] for row in a]
        rb = [row[cb] for row in b]
        same = sum(1 for row in a if (row[ua[j]] > 0) == (at(row[0], ub[j]) > 0)) / len(a) if ua else float("nan")
        print(f"q{j + 1:<5} {math.degrees(dq):12.1f} "
              f"{'[%.1f, %.1f]' % (math.degrees(min(ra)), math.degrees(max(ra))):>20} "
              f"{'[%.1f, %.1f]' % (math.degrees(min(rb)), math.degrees(max(rb))):>20} {100 * same:16.0f}%")
    return 0


if __name__ == "__main__":
    sys.exit(main())
