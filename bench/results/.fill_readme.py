import json, re, sys, subprocess
readme = 'bench/README.md'
s = open(readme).read()
lines = subprocess.run(['python3', 'bench/summarize_laws.py', 'bench/results/laws.json'], capture_output=True, text=True).stdout.splitlines()
rows = []
for l in lines:
    if not l.startswith('| law') and not l.startswith('| step'):
        continue
    c = [x.strip() for x in l.strip('|').split('|')]
    fam, tyre, regime = c[0], c[1], c[2]
    if tyre != 'car' and regime != 'wide_random':
        continue
    name = fam + ('' if tyre == 'car' else ' (tg2)')
    rows.append('| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |' % (name, regime, c[3], c[5], c[6], c[7], c[8], c[9], c[10], c[11], c[12], c[13]))
hdr = '| benchmark | regime | throughput ns/call | latency min | p50 | p99 | p99.9 | max | timer p50 | net p50 | cold p50 | cold p99 |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n'
s = re.sub(r'<!-- laws -->\n.*<!-- /laws -->\n', lambda m: '<!-- laws -->\n' + hdr + '\n'.join(rows) + '\n<!-- /laws -->\n', s, flags=re.S)
hil = []
for f, title in [('hil_idle.md', 'Other core idle (no extra load from this program; other sessions were running)'),
                 ('hil_busy.md', '`--load busy`: a cache-thrashing SCHED_OTHER thread on each core as well'),
                 ('hil_1e6.md', 'The 10^6-period run: 16 tyres at 10 kHz, two threads')]:
    try:
        t = open('bench/results/' + f).read()
    except FileNotFoundError:
        continue
    hil.append('**' + title + '** (`bench/results/' + f + '`):\n\n' + t.strip() + '\n')
block = '\n'.join(hil)
if 'HIL_TABLES' in s:
    s = s.replace('HIL_TABLES\n', '<!-- hil -->\n' + block + '<!-- /hil -->\n')
else:
    s = re.sub(r'<!-- hil -->\n.*<!-- /hil -->\n', lambda m: '<!-- hil -->\n' + block + '<!-- /hil -->\n', s, flags=re.S)
open(readme, 'w').write(s)
