#!/usr/bin/env python3
# Compares compasseval --log results image by image: for each run folder and each variant, how
# many within-20-deg and mirror verdicts it gained and lost against the direct frames, the
# share's difference, and over all runs a two-sided sign test (gains and losses equally likely?).
#   verdicts.py OUT   (OUT/<venue>-<seed>/{direct,q90,q100,folds4,c420}.json, as study.sh writes)
import glob, json, math, statistics, sys
from math import comb

def sign_test(gained, lost):
    n, k = gained + lost, max(gained, lost)
    return 1.0 if n == 0 else min(1.0, 2 * sum(comb(n, i) for i in range(k, n + 1)) / 2 ** n)

def verdicts(evaluation, key):
    return {j['frame']: (None if not j['judged'] else j['peakError'] <= 20.0 if key == 'within20' else j['mirrorRejected'])
            for j in evaluation['images']}

share = {'within20': 'withinTwenty', 'rejected': 'mirrorRejected'}
for variant in ['q90', 'q100', 'c420', 'folds4']:
    for key in share:
        gained = lost = 0
        differences = []
        for run in sorted(glob.glob(sys.argv[1] + '/*-*')):
            direct, other = (json.load(open(f'{run}/{name}.json')) for name in ('direct', variant))
            a, b = verdicts(direct, key), verdicts(other, key)
            both = [f for f in a if a[f] is not None and b.get(f) is not None]
            g, l = sum(1 for f in both if b[f] and not a[f]), sum(1 for f in both if a[f] and not b[f])
            gained, lost = gained + g, lost + l
            d = 100 * (other['all'][share[key]] - direct['all'][share[key]])
            differences.append(d)
            print(f'{variant:6} {key:8} {run.split("/")[-1]:15} {d:+5.1f} points (+{g} / -{l})')
        print(f'{variant:6} {key:8} all: {gained + lost} changed, {gained} gained, {lost} lost (sign test p {sign_test(gained, lost):.3f}); '
              f'difference {statistics.mean(differences):+.2f} +- {statistics.stdev(differences):.2f} points '
              f'({min(differences):+.1f} to {max(differences):+.1f}), within 2 points: '
              f'{sum(1 for d in differences if abs(d) <= 2.0 + 1e-9)} of {len(differences)}\n')
