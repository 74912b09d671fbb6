#!/usr/bin/env python3
"""The hand sweeps of the flat-joint calibration (README.md here): a material made of the
trial material's keys (bench/results/flatjoint/trial_material.toml) with key=value
overrides (TOML values: quote units, e.g. 'fj_modulus="35 GPa"'), run as a UCS of WxH
(default 54x108) and a Brazilian disc of D (default 54) mm on each seed (default 1,2),
two runs at a time, one thread each, on fresh genesis. One line per call is appended to
$SWEEP_DIR/log.txt (default /tmp/cal); the runs are under $SWEEP_DIR/NAME.
    BPM2D=build/bin/bpm2d python3 sweep.py NAME key=value ... [--seeds 1,2] [--ucs WxH] [--bts D]
"""
import sys, json, subprocess, os, statistics as st
args = sys.argv[1:]
name = args.pop(0)
base = dict(density='"3000 kg/m3"', friction='0.5', contact_model='"linear"', contact_modulus='"30 GPa"', kn_over_ks='2.0',
            bond_model='"flatjoint"', fj_elements='2', fj_radius_multiplier='1.0', fj_modulus='"30 GPa"', fj_kn_over_ks='2.0',
            fj_tensile_mean='"5 MPa"', fj_tensile_std='"0.5 MPa"', fj_cohesion_mean='"25 MPa"', fj_cohesion_std='"2.5 MPa"',
            fj_friction_angle='30', fj_friction='0.5')
seeds = [1, 2]; ucs = (54, 108); bts = 54; do_ucs = do_bts = True; threads = 1; extra = []
i = 0
while i < len(args):
    a = args[i]
    if a == '--seeds': seeds = [int(s) for s in args[i+1].split(',')]; i += 2; continue
    if a == '--ucs': ucs = tuple(float(x) for x in args[i+1].split('x')); i += 2; continue
    if a == '--bts': bts = float(args[i+1]); i += 2; continue
    if a == '--no-bts': do_bts = False; i += 1; continue
    if a == '--no-ucs': do_ucs = False; i += 1; continue
    if a == '--threads': threads = int(args[i+1]); i += 2; continue
    k, v = a.split('=', 1); base[k] = v; i += 1
root = os.environ.get('SWEEP_DIR', '/tmp/cal')
d = f'{root}/{name}'; os.makedirs(d, exist_ok=True)
mat = f'{d}/material.toml'
with open(mat, 'w') as f:
    f.write('[material]\nname = "%s"\n' % name + ''.join(f'{k} = {v}\n' for k, v in base.items()))
jobs = []
for s in seeds:
    if do_ucs: jobs.append(('ucs', s, ['ucs', '--width', str(ucs[0]), '--height', str(ucs[1])]))
    if do_bts: jobs.append(('bts', s, ['brazilian', '--diameter', str(bts)]))
procs = []
running = []
maxpar = max(1, 2 // threads)
res = {}
def start(j):
    t, s, a = j
    out = f'{d}/{t}_s{s}'
    p = subprocess.Popen([os.environ.get('BPM2D', 'build/bin/bpm2d')] + a + ['--material', mat, '--seed', str(s), '--out', out, '--overwrite', '--threads', str(threads), '--no-pictures', '--quiet'], stdout=subprocess.DEVNULL, stderr=open(out + '.err', 'w'))
    return (p, j, out)
queue = list(jobs)
while queue or running:
    while queue and len(running) < maxpar: running.append(start(queue.pop(0)))
    import time
    done = None
    while done is None:
        for r in running:
            if r[0].poll() is not None: done = r; break
        else: time.sleep(0.5)
    running.remove(done); p, j, out = done
    try: res[(j[0], j[1])] = json.load(open(out + '/summary.json'))
    except Exception as e: print('fail', j, e)
def col(t, k, scale=1):
    return [res[(t, s)][k] * scale for s in seeds if (t, s) in res and res[(t, s)].get(k) is not None]
def show(lbl, v):
    if not v: return ''
    m = st.mean(v); sd = st.stdev(v) if len(v) > 1 else 0
    return f'{lbl} {m:.4g} ±{sd:.2g} {["%.4g" % x for x in v]}'
line = [name, show('UCS', col('ucs', 'peak_stress_pa', 1e-6)), show('E', col('ucs', 'youngs_modulus_pa', 1e-9)), show('nu', col('ucs', 'poisson_ratio')),
        show('BTS', col('bts', 'peak_stress_pa', 1e-6))]
u = col('ucs', 'peak_stress_pa'); b = col('bts', 'peak_stress_pa')
if u and b: line.append(f'ratio {st.mean(u)/st.mean(b):.3g}')
line.append('wall ' + ' '.join('%s%d:%.0f' % (t, s, r['wall_time_s']) for (t, s), r in res.items()))
line.append('warn ' + str(sum(len(r.get('warnings', [])) for r in res.values())))
print(' | '.join(x for x in line if x)); open(f'{root}/log.txt', 'a').write(' | '.join(x for x in line if x) + ' | ' + ' '.join(args) + '\n')
