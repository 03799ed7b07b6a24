#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# One navpost run against the simulator's truth: prints one JSON line of consistency numbers.
#   navpost_mc_eval.py OUT_DIR TRUTH_CSV ALPHA BETA GAMMA K [--gap START_S,DURATION_S]
#                      [--first-eight-end T_S] [--survey START_S,END_S]
# --first-eight-end: the forward filter's calibration and sigma at that truth time (the end of
# traj03x2's first eight: the calibration a single eight gives). --survey: the horizontal error,
# sigma and rms(error/sigma), smoothed and forward, between those truth times.
# Truth time: the recording's monotonic origin is 1000 s and IMU frames arrive 1.5 ms late (tests/daemon/wire_timeline.hpp) and
# navsim's wire UTC starts at 2026-01-01T00:00:00Z, so truth t = t_s - 1000 - 0.0015 = utc - 1767225600.
# The errors are taken on t_s (the filter's own time base); the best time shift and the UTC
# column's offset against t_s are reported to expose a time mismatch.
import argparse, bisect, csv, json, math, re, sys

MONO_ORIGIN_S = 1000.0
IMU_DELAY_S = 0.0015  # kWireImuDelayNs: navd's time base is the IMU frame's receive time
UTC_AT_SIM_ZERO = 1767225600.0
R_EARTH_M = 6371000.0
SKIP_FIRST_S = 60.0  # after alignment: the first minute's large attitude errors are not linear

def read_csv(path):
    with open(path) as f:
        r = csv.reader(f)
        head = next(r)
        rows = [[float(x) if x != '' else math.nan for x in row] for row in r]
    return {h: i for i, h in enumerate(head)}, rows

def wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0

class Truth:
    def __init__(self, path):
        self.c, self.rows = read_csv(path)
        self.t = [r[0] for r in self.rows]
    def at(self, t):
        i = bisect.bisect_left(self.t, t)
        if i <= 0 or i >= len(self.t):
            return None
        a, b = self.rows[i - 1], self.rows[i]
        w = (t - a[0]) / (b[0] - a[0])
        out = {}
        for k, j in self.c.items():
            if k == 'yaw_deg':
                out[k] = a[j] + w * wrap_deg(b[j] - a[j])
            else:
                out[k] = a[j] + w * (b[j] - a[j])
        return out

def errors(row, c, tr, prefix=''):
    p = prefix
    lat0 = math.radians(tr['lat_deg'])
    dn = math.radians(row[c[p + 'lat_deg']] - tr['lat_deg']) * R_EARTH_M
    de = math.radians(row[c[p + 'lon_deg']] - tr['lon_deg']) * R_EARTH_M * math.cos(lat0)
    dd = -(row[c[p + 'h_m']] - tr['h_m'])
    droll = math.radians(wrap_deg(row[c[p + 'roll_deg']] - tr['roll_deg']))
    dpitch = math.radians(wrap_deg(row[c[p + 'pitch_deg']] - tr['pitch_deg']))
    dhead = math.radians(wrap_deg(row[c[p + 'heading_deg']] - tr['yaw_deg']))
    psi = math.radians(tr['yaw_deg'])
    # Small-angle body roll/pitch errors as the NED tilt the sigma columns are of.
    tn = math.cos(psi) * droll - math.sin(psi) * dpitch
    te = math.sin(psi) * droll + math.cos(psi) * dpitch
    return {'n': dn, 'e': de, 'd': dd, 'tilt_n': math.degrees(tn), 'tilt_e': math.degrees(te),
            'heading': math.degrees(dhead)}

SIG = {'n': 'sigma_n_m', 'e': 'sigma_e_m', 'd': 'sigma_d_m', 'tilt_n': 'sigma_tilt_n_deg',
       'tilt_e': 'sigma_tilt_e_deg', 'heading': 'sigma_heading_deg'}

def read_cal(path):
    text = open(path).read()
    def vec(key):
        m = re.search(r'^' + key + r' = \[([^\]]*)\]', text, re.M)
        return [float(x) for x in m.group(1).split(',')]
    def num(key):
        return float(re.search(r'^' + key + r' = (\S+)', text, re.M).group(1))
    return {p: vec(p + 'misalignment_deg') + [num(p + 'scale_factor')] for p in ('', 'forward_')} | \
           {'sigma_' + p: vec(p + 'sigma_misalignment_deg') + [num(p + 'sigma_scale_factor')] for p in ('', 'forward_')}

def aggregate(paths):
    """The Monte Carlo's summary over the runs of each JSON-lines file (one set each)."""
    for path in paths:
        runs = [json.loads(l) for l in open(path) if l.strip()]
        if not runs:
            continue
        name = path.rsplit('/', 1)[-1].rsplit('.', 1)[0]
        print(f'## set {name}: {len(runs)} runs')
        print(f'last row smoothed - forward, max over runs: {max(r["last_row_max_diff"] for r in runs):.3g}')
        print(f'rows with a smoothed sigma above the forward one: {sum(r["sigma_above_forward_rows"] for r in runs)}'
              f' (largest excess {max(r["sigma_above_forward_max"] for r in runs):.3g})')
        n = sum(r['z2_n'] for r in runs)
        for tag, key in (('smoothed', 'z2_sum'), ('forward', 'fwd_z2_sum')):
            pooled = {k: math.sqrt(sum(r[key][k] for r in runs) / n) for k in SIG}
            print(f'rms(error/sigma) {tag}, pooled over {n} rows: ' + ', '.join(f'{k} {v:.2f}' for k, v in pooled.items()))
        per_run = sorted(math.sqrt(0.5 * (r['rms_z']['n'] ** 2 + r['rms_z']['e'] ** 2)) for r in runs)
        print(f'per-run smoothed horizontal rms(error/sigma): min {per_run[0]:.2f}, median {per_run[len(per_run) // 2]:.2f},'
              f' max {per_run[-1]:.2f}')
        print(f'rms horizontal error smoothed, mean over runs: {sum(r["rms_horizontal_error_m"] for r in runs) / len(runs):.3f} m;'
              f' best truth shift (ms) per run: {sorted(r["best_truth_shift_ms"] for r in runs)}')
        if all('utc_minus_ts_s' in r for r in runs):
            print(f'utc_unix_s - truth time: mean {sum(r["utc_minus_ts_s"][1] for r in runs) / len(runs) * 1e3:.2f} ms')
        names = ['alpha', 'beta', 'gamma', 'k']
        zs = [math.sqrt(sum((r['cal_err'][i] / r['cal_sigma'][i]) ** 2 for r in runs) / len(runs)) for i in range(4)]
        fz = [math.sqrt(sum((r['fwd_cal_err'][i] / r['fwd_cal_sigma'][i]) ** 2 for r in runs) / len(runs)) for i in range(4)]
        ratio = [sorted(r['cal_sigma'][i] / r['fwd_cal_sigma'][i] for r in runs) for i in range(4)]
        sig = [sum(r['cal_sigma'][i] for r in runs) / len(runs) for i in range(4)]
        print('calibration rms(error/sigma) smoothed: ' + ', '.join(f'{a} {z:.2f}' for a, z in zip(names, zs)))
        print('calibration rms(error/sigma) forward final: ' + ', '.join(f'{a} {z:.2f}' for a, z in zip(names, fz)))
        print('calibration smoothed sigma / forward final sigma (min..max): ' +
              ', '.join(f'{a} {q[0]:.3f}..{q[-1]:.3f}' for a, q in zip(names, ratio)))
        print('calibration mean smoothed sigma: ' + ', '.join(f'{a} {v:.4g}' for a, v in zip(names, sig)) + ' (deg, deg, deg, -)')
        if all('first_eight' in r for r in runs):
            f1 = [r['first_eight'] for r in runs]
            z1 = [math.sqrt(sum((f['fwd_cal_err'][i] / f['fwd_cal_sigma'][i]) ** 2 for f in f1) / len(f1)) for i in range(4)]
            s1 = [sum(f['fwd_cal_sigma'][i] for f in f1) / len(f1) for i in range(4)]
            e1 = [math.sqrt(sum(f['fwd_cal_err'][i] ** 2 for f in f1) / len(f1)) for i in range(4)]
            e2 = [math.sqrt(sum(r['cal_err'][i] ** 2 for r in runs) / len(runs)) for i in range(4)]
            q = [sorted(r['cal_sigma'][i] / f['fwd_cal_sigma'][i] for r, f in zip(runs, f1)) for i in range(4)]
            print(f'first eight only (forward at {f1[0]["t_s"]:.1f} s): mean sigma ' +
                  ', '.join(f'{a} {v:.4g}' for a, v in zip(names, s1)) + '; rms error ' +
                  ', '.join(f'{a} {v:.4g}' for a, v in zip(names, e1)) + '; rms(error/sigma) ' +
                  ', '.join(f'{a} {z:.2f}' for a, z in zip(names, z1)))
            print('both (smoothed): mean sigma ' + ', '.join(f'{a} {v:.4g}' for a, v in zip(names, sig)) +
                  '; rms error ' + ', '.join(f'{a} {v:.4g}' for a, v in zip(names, e2)))
            print('sigma both / first only: mean-of-sigma ratio ' +
                  ', '.join(f'{a} {sig[i] / s1[i]:.3f}' for i, a in enumerate(names)) + '; per run min..median..max ' +
                  ', '.join(f'{a} {v[0]:.3f}..{v[len(v) // 2]:.3f}..{v[-1]:.3f}' for a, v in zip(names, q)) +
                  '; rms-error ratio ' + ', '.join(f'{a} {e2[i] / e1[i]:.3f}' for i, a in enumerate(names)))
        if all('survey_end' in r for r in runs) and all('first_eight' in r for r in runs):
            se = [r['survey_end'] for r in runs]
            s2 = [sum(f['fwd_cal_sigma'][i] for f in se) / len(se) for i in range(4)]
            z2 = [math.sqrt(sum((f['fwd_cal_err'][i] / f['fwd_cal_sigma'][i]) ** 2 for f in se) / len(se)) for i in range(4)]
            print(f'forward at the survey\'s end ({se[0]["t_s"]:.1f} s): mean sigma ' +
                  ', '.join(f'{a} {v:.4g}' for a, v in zip(names, s2)) + '; rms(error/sigma) ' +
                  ', '.join(f'{a} {z:.2f}' for a, z in zip(names, z2)) + '; sigma / first eight only ' +
                  ', '.join(f'{a} {s2[i] / s1[i]:.3f}' for i, a in enumerate(names)) + '; both / survey end ' +
                  ', '.join(f'{a} {sig[i] / s2[i]:.3f}' for i, a in enumerate(names)))
        if all('live' in r for r in runs):
            lv = [r['live'] for r in runs]
            ls = [sum(x['cal_sigma'][i] for x in lv) / len(lv) for i in range(4)]
            le = [math.sqrt(sum(x['cal_err'][i] ** 2 for x in lv) / len(lv)) for i in range(4)]
            lz = [math.sqrt(sum((x['cal_err'][i] / x['cal_sigma'][i]) ** 2 for x in lv) / len(lv)) for i in range(4)]
            e2 = [math.sqrt(sum(r['cal_err'][i] ** 2 for r in runs) / len(runs)) for i in range(4)]
            acc = sorted(x['accept_s'] for x in lv)
            print(f'navd live (a session from 1 s, accepted at convergence: {acc[0]:.0f}..{acc[len(acc) // 2]:.0f}..{acc[-1]:.0f} s):'
                  ' mean sigma ' + ', '.join(f'{a} {v:.4g}' for a, v in zip(names, ls)) + '; rms error ' +
                  ', '.join(f'{a} {v:.4g}' for a, v in zip(names, le)) + '; rms(error/sigma) ' +
                  ', '.join(f'{a} {z:.2f}' for a, z in zip(names, lz)))
            print('navpost / navd live: mean-sigma ratio ' + ', '.join(f'{a} {sig[i] / ls[i]:.3f}' for i, a in enumerate(names)) +
                  '; rms-error ratio ' + ', '.join(f'{a} {e2[i] / le[i]:.3f}' for i, a in enumerate(names)))
        if all('survey' in r for r in runs):
            n = sum(r['survey']['n'] for r in runs)
            sv = {k: sum(r['survey'][k] for r in runs) for k in ('sm_e2', 'fw_e2', 'sm_s2', 'fw_s2', 'sm_z2', 'fw_z2')}
            print(f'survey between the eights ({n} rows): horizontal rms error smoothed {math.sqrt(sv["sm_e2"] / n):.3f} m,'
                  f' forward {math.sqrt(sv["fw_e2"] / n):.3f} m; rms sigma_h smoothed {math.sqrt(sv["sm_s2"] / n):.3f} m,'
                  f' forward {math.sqrt(sv["fw_s2"] / n):.3f} m; rms(error/sigma) N+E smoothed'
                  f' {math.sqrt(sv["sm_z2"] / (2 * n)):.2f}, forward {math.sqrt(sv["fw_z2"] / (2 * n)):.2f};'
                  f' max error over runs smoothed {max(r["survey"]["sm_max"] for r in runs):.2f} m,'
                  f' forward {max(r["survey"]["fw_max"] for r in runs):.2f} m')
        if all('gap_mid_error_m' in r for r in runs):
            g = [r['gap_mid_error_m'] for r in runs]
            sm = math.sqrt(sum(x['smoothed'] ** 2 for x in g) / len(g))
            fw = math.sqrt(sum(x['forward'] ** 2 for x in g) / len(g))
            q = sorted(x['smoothed'] / x['forward'] for x in g)
            print(f'gap middle (+-10 s), max horizontal error: smoothed rms {sm:.2f} m, forward rms {fw:.2f} m,'
                  f' ratio {sm / fw:.3f}; per run min {q[0]:.3f} median {q[len(q) // 2]:.3f} max {q[-1]:.3f};'
                  f' runs <= 1/3: {sum(x <= 1 / 3 for x in q)}/{len(q)}')
            ss = [x['smoothed_sigma_h_m'] for x in g if x['smoothed_sigma_h_m']]
            fs = [x['forward_sigma_h_m'] for x in g if x.get('forward_sigma_h_m')]
            if ss and fs:
                print(f'gap middle horizontal sigma: smoothed {sum(ss) / len(ss):.2f} m, forward {sum(fs) / len(fs):.2f} m')
        print()

def main():
    if len(sys.argv) > 2 and sys.argv[1] == '--aggregate':
        aggregate(sys.argv[2:])
        return
    ap = argparse.ArgumentParser()
    ap.add_argument('out'); ap.add_argument('truth')
    ap.add_argument('cal', type=float, nargs=4)
    ap.add_argument('--gap')
    ap.add_argument('--first-eight-end', type=float)
    ap.add_argument('--survey')
    ap.add_argument('--live', help="navd --replay's summary JSON of the run with a calibration accepted at convergence")
    ap.add_argument('--live-accept-s', type=float)
    a = ap.parse_args()
    c, rows = read_csv(a.out + '/trajectory.csv')
    tr = Truth(a.truth)
    res = {}
    # (1a) the last row: smoothed == forward.
    last = rows[-1]
    res['last_row_max_diff'] = max(abs(last[c[k]] - last[c['fwd_' + k]]) for k in
                                   ['lat_deg', 'lon_deg', 'h_m', 'vn_mps', 'roll_deg', 'heading_deg'] + list(SIG.values()))
    # (1b) smoothed sigma <= forward sigma, every row, every sigma column.
    sig_cols = [k for k in c if k.startswith('sigma_')]
    worst = 0.0
    n_viol = 0
    for r in rows:
        for k in sig_cols:
            d = r[c[k]] - r[c['fwd_' + k]]
            worst = max(worst, d)
            n_viol += d > 1e-6 * max(1.0, r[c['fwd_' + k]])
    res['sigma_above_forward_max'] = worst
    res['sigma_above_forward_rows'] = n_viol
    # (1c) normalised errors, smoothed and forward, on t_s; time offsets as a diagnostic.
    t0 = rows[0][c['t_s']]
    z2 = {k: [0.0, 0] for k in SIG}
    fz2 = {k: [0.0, 0] for k in SIG}
    utc_minus_ts = []
    gap_sm, gap_fwd = [], []
    for r in rows:
        t = r[c['t_s']] - MONO_ORIGIN_S - IMU_DELAY_S
        if not math.isnan(r[c['utc_unix_s']]):
            utc_minus_ts.append((r[c['utc_unix_s']] - UTC_AT_SIM_ZERO) - t)
        if r[c['t_s']] - t0 < SKIP_FIRST_S:
            continue
        x = tr.at(t)
        if x is None:
            continue
        e, fe = errors(r, c, x), errors(r, c, x, 'fwd_')
        for k, s in SIG.items():
            z2[k][0] += (e[k] / r[c[s]]) ** 2; z2[k][1] += 1
            fz2[k][0] += (fe[k] / r[c['fwd_' + s]]) ** 2; fz2[k][1] += 1
        if a.gap:
            g0, gd = (float(v) for v in a.gap.split(','))
            if abs(t - (g0 + 0.5 * gd)) <= 10.0:
                gap_sm.append(math.hypot(e['n'], e['e']))
                gap_fwd.append(math.hypot(fe['n'], fe['e']))
    res['z2_sum'] = {k: v[0] for k, v in z2.items()}
    res['z2_n'] = z2['n'][1]
    res['fwd_z2_sum'] = {k: v[0] for k, v in fz2.items()}
    res['rms_z'] = {k: math.sqrt(v[0] / v[1]) for k, v in z2.items()}
    res['fwd_rms_z'] = {k: math.sqrt(v[0] / v[1]) for k, v in fz2.items()}
    if utc_minus_ts:
        res['utc_minus_ts_s'] = [min(utc_minus_ts), sum(utc_minus_ts) / len(utc_minus_ts), max(utc_minus_ts)]
    # Best shift of the truth time for the smoothed horizontal position (a time mismatch shows here).
    best = None
    for ms in range(-100, 101, 5):
        s2 = 0.0; n = 0
        for r in rows[::5]:
            if r[c['t_s']] - t0 < SKIP_FIRST_S:
                continue
            x = tr.at(r[c['t_s']] - MONO_ORIGIN_S - IMU_DELAY_S + ms * 1e-3)
            if x is None:
                continue
            e = errors(r, c, x)
            s2 += e['n'] ** 2 + e['e'] ** 2; n += 1
        rms = math.sqrt(s2 / n)
        if best is None or rms < best[1]:
            best = (ms, rms)
        if ms == 0:
            res['rms_horizontal_error_m'] = rms
    res['best_truth_shift_ms'] = best[0]
    res['rms_horizontal_error_best_shift_m'] = best[1]
    if a.gap:
        res['gap_mid_error_m'] = {'smoothed': max(gap_sm), 'forward': max(gap_fwd),
                                  'smoothed_sigma_h_m': None}
        mid = [r for r in rows if abs(r[c['t_s']] - MONO_ORIGIN_S - sum(float(v) * w for v, w in zip(a.gap.split(','), (1, 0.5)))) <= 0.6]
        if mid:
            r = mid[0]
            res['gap_mid_error_m']['smoothed_sigma_h_m'] = math.hypot(r[c['sigma_n_m']], r[c['sigma_e_m']])
            res['gap_mid_error_m']['forward_sigma_h_m'] = math.hypot(r[c['fwd_sigma_n_m']], r[c['fwd_sigma_e_m']])
    # (3) calibration: smoothed and forward-final errors and sigma.
    cal = read_cal(a.out + '/calibration.toml')
    res['cal_true'] = a.cal
    res['cal_err'] = [cal[''][i] - a.cal[i] for i in range(4)]
    res['cal_sigma'] = cal['sigma_']
    res['fwd_cal_err'] = [cal['forward_'][i] - a.cal[i] for i in range(4)]
    res['fwd_cal_sigma'] = cal['sigma_forward_']
    if a.first_eight_end is not None:
        r = nearest_row(rows, c, a.first_eight_end)
        cols = ['misalignment_alpha_deg', 'misalignment_beta_deg', 'misalignment_gamma_deg', 'scale_factor']
        res['first_eight'] = {'t_s': r[c['t_s']] - MONO_ORIGIN_S - IMU_DELAY_S,
                              'fwd_cal_err': [r[c['fwd_' + k]] - a.cal[i] for i, k in enumerate(cols)],
                              'fwd_cal_sigma': [r[c['fwd_sigma_' + k]] for k in cols]}
    if a.survey:
        s0, s1 = (float(v) for v in a.survey.split(','))
        acc = {'n': 0, 'sm_e2': 0.0, 'fw_e2': 0.0, 'sm_s2': 0.0, 'fw_s2': 0.0, 'sm_z2': 0.0, 'fw_z2': 0.0,
               'sm_max': 0.0, 'fw_max': 0.0}
        for r in rows:
            t = r[c['t_s']] - MONO_ORIGIN_S - IMU_DELAY_S
            if not s0 <= t <= s1:
                continue
            x = tr.at(t)
            if x is None:
                continue
            e, fe = errors(r, c, x), errors(r, c, x, 'fwd_')
            acc['n'] += 1
            for tag, err, p in (('sm', e, ''), ('fw', fe, 'fwd_')):
                acc[tag + '_e2'] += err['n'] ** 2 + err['e'] ** 2
                acc[tag + '_s2'] += r[c[p + 'sigma_n_m']] ** 2 + r[c[p + 'sigma_e_m']] ** 2
                acc[tag + '_z2'] += (err['n'] / r[c[p + 'sigma_n_m']]) ** 2 + (err['e'] / r[c[p + 'sigma_e_m']]) ** 2
                acc[tag + '_max'] = max(acc[tag + '_max'], math.hypot(err['n'], err['e']))
        res['survey'] = acc
        # The forward calibration where the survey ends (before the second eight): what the hour
        # of survey lines added on its own.
        r = nearest_row(rows, c, s1)
        cols = ['misalignment_alpha_deg', 'misalignment_beta_deg', 'misalignment_gamma_deg', 'scale_factor']
        res['survey_end'] = {'t_s': r[c['t_s']] - MONO_ORIGIN_S - IMU_DELAY_S,
                             'fwd_cal_err': [r[c['fwd_' + k]] - a.cal[i] for i, k in enumerate(cols)],
                             'fwd_cal_sigma': [r[c['fwd_sigma_' + k]] for k in cols]}
    if a.live:
        c_live = json.load(open(a.live))['final']['calibration']
        held = c_live['stored']['misalignment_deg'] + [c_live['stored']['scale_factor']]
        held_sigma = c_live['stored_sigma']['misalignment_deg'] + [c_live['stored_sigma']['scale_factor']]
        res['live'] = {'accept_s': a.live_accept_s, 'cal_err': [held[i] - a.cal[i] for i in range(4)],
                       'cal_sigma': held_sigma}
    print(json.dumps(res))

def nearest_row(rows, c, t_truth):
    return min(rows, key=lambda r: abs(r[c['t_s']] - MONO_ORIGIN_S - IMU_DELAY_S - t_truth))

if __name__ == '__main__':
    main()
