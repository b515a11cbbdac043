#!/usr/bin/env python3
"""The table of docs/prove.md ("The catalogue's proofs"), made from the proofs report's JSON:
per claim, the degrees proved (with the back-end where QEPCAD B, the positivity or the Hermite
certificate gave the proof alone), which
independent back-ends re-checked them, and what stayed undecided or was refuted.

  python3 tools/proofs_table.py reports/generated/proofs/report.json

A degree counts as proved when every part of it is (an iff's two directions, or the conjuncts
of a claim with a [symmetry], some of them proved from their mirror image's proof); its
re-checks are those that every one of those proofs had."""
import json
import re
import sys


def runs(labels):
    """'n = 3 … 6; n = 8' from labels of the form 'n = K', other labels kept as they are."""
    out, nums = [], []
    for label in labels:
        m = re.fullmatch(r'n = (\d+)', label)
        if m:
            nums.append(int(m.group(1)))
        else:
            out.append(label if label else 'the claim')
    nums.sort()
    i = 0
    while i < len(nums):
        j = i
        while j + 1 < len(nums) and nums[j + 1] == nums[j] + 1:
            j += 1
        if i == j:
            out.append('n = %d' % nums[i])
        elif j == i + 1:
            out.append('n = %d, %d' % (nums[i], nums[j]))
        else:
            out.append('n = %d … %d' % (nums[i], nums[j]))
        i = j + 1
    return '; '.join(out)


def checker(agreed):
    if agreed.startswith('positivity'):
        return 'positivity certificate'
    if agreed.startswith('Hermite'):
        return 'Hermite certificate'
    if agreed.startswith('qepcad'):
        return 'QEPCAD B'
    return 'Routh' if '(routh)' in agreed else 'Liénard–Chipart'


def row(claim):
    parts = claim.get('parts') or [dict(claim, label='')]
    by_label = {p['label']: p for p in parts}
    # Group the parts of one degree (their 'n'); a part without one is its own group.
    groups = {}
    for p in parts:
        key = 'n = %d' % p['n'] if 'n' in p else p['label']
        groups.setdefault(key, []).append(p)
    proved, refuted, undecided, symmetric = [], [], [], []
    checks, qepcad, certified, hermite = {}, [], [], []
    for key, ps in groups.items():
        if any(p.get('verdict') == 'refuted' for p in ps):
            refuted.append(key)
            continue
        if not all(p.get('verdict') == 'confirmed' and p.get('strength') == 'proved' for p in ps):
            undecided.append(key)
            continue
        proved.append(key)
        sources = [by_label[p['by_symmetry']] if p.get('by_symmetry') else p for p in ps]
        if any(p.get('by_symmetry') for p in ps):
            symmetric.append(key)
        if all(s.get('backend', '').startswith('qepcad') for s in sources):
            qepcad.append(key)
        if all(s.get('backend', '') == 'positivity certificate' for s in sources):
            certified.append(key)
        if all(s.get('backend', '') == 'Hermite certificate' for s in sources):
            hermite.append(key)
        common = None
        for s in sources:
            mine = {checker(a) for a in s.get('agreed_by', [])}
            common = mine if common is None else common & mine
        for c in common or ():
            checks.setdefault(c, []).append(key)
    unchecked = [k for k in proved if not any(k in v for v in checks.values())]
    normalised = any(p.get('normalised') for p in parts if p.get('strength') == 'proved')
    rechecked = '; '.join('%s (%s)' % (c, runs(v)) if len(v) < len(proved) else c for c, v in sorted(checks.items()))
    if unchecked:
        rechecked += ('; ' if rechecked else '') + '%s by none' % runs(unchecked)
    text = runs(proved)
    if proved and not undecided and not refuted and len(proved) > 1 and not any(k.startswith('n = ') for k in proved):
        text = 'yes (%d parts)' % len(proved)  # a split claim's conjuncts, every one proved
    if qepcad:
        text += ' (%s by QEPCAD B)' % runs(qepcad)
    if certified:
        text += ' (%s by the positivity certificate)' % runs(certified)
    if hermite:
        text += ' (%s by the Hermite certificate)' % runs(hermite)
    if symmetric:
        text += ' (%s through the symmetry)' % runs(symmetric)
    last = runs(undecided)
    if refuted:
        last = (last + '; ' if last else '') + 'refuted for %s' % runs(refuted)
    text = text.replace('the claim (the claim by QEPCAD B)', 'by QEPCAD B')
    text = text.replace('the claim (the claim by the positivity certificate)', 'by the positivity certificate')
    text = text.replace('the claim', 'yes')
    rechecked = rechecked.replace('the claim by none', 'none')
    return '| `%s`%s | %s | %s | %s |' % (claim['id'], ' (scale-normalised)' if normalised else '', text or '—',
                                         rechecked or '—', last)


def main():
    report = json.load(open(sys.argv[1]))
    print('| claim | proved for (z3 4.8.12; QEPCAD B 1.74, the positivity or the Hermite certificate where named) | re-checked by | not decided, or refuted |')
    print('|---|---|---|---|')
    for claim in report['claims']:
        print(row(claim))


if __name__ == '__main__':
    main()
