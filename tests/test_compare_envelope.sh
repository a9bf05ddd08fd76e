#!/usr/bin/env bash
# msph-compare --envelope (issue 3): a frame of a ../shared/sphysics-ref
# run moved by half its envelope (our stand-in for a -march=native build:
# we have none here) passes; the same frame with one column changed by 1 %
# fails; --factor scales the envelope; a frame without an envelope row is
# compared without envelope tolerance.
set -u
. "$(dirname "$0")/tools/common.sh"
C=$BIN/msph-compare
if [ ! -x "$C" ]; then fail "compare_envelope: $C not built (make)"; exit 0; fi
if [ ! -d "$REF/V1_dambreak_wendland_mls" ]; then skip "compare_envelope: $REF not found"; exit 0; fi
w=$(tmpdir); trap 'rm -rf "$w"' EXIT

# perturb ENVELOPE FRAME IN OUT FRACTION [COL SCALE]: every third particle
# of IN gets, in x z u w rho p, +-FRACTION x the envelope value of FRAME,
# rounded into the 8-digit text (a value whose rounded change would leave
# (0, 0.75 x envelope] is left alone); with COL SCALE, column COL
# (0-based) of every particle is multiplied by SCALE instead.  Prints the
# number of values changed.
perturb() {
  python3 - "$@" <<'EOF'
import sys
env, frame, src, dst, frac = sys.argv[1:6]
frac = float(frac)
scale_col = int(sys.argv[6]) if len(sys.argv) > 6 else -1
scale = float(sys.argv[7]) if len(sys.argv) > 7 else 1
lim = None
for line in open(env).read().split('\n')[2:]:
    t = line.split()
    if t and t[0] == frame:
        lim = [float(x) for x in t[1:7]]
assert lim, frame
def e16(v):
    if v == 0: return '  0.00000000E+00'
    s = '%.7e' % abs(v); d = s[0] + s[2:9]; e = int(s[10:]) + 1
    return '%16s' % (('-' if v < 0 else '') + '0.' + d + 'E%+03d' % e)
out = []; n = 0
for k, line in enumerate(open(src).read().split('\n')[:-1]):
    f = [line[i*16:(i+1)*16] for i in range(7)]
    if scale_col >= 0:
        v = float(f[scale_col]); t = e16(v * scale)
        n += t != f[scale_col]; f[scale_col] = t
    elif k % 3 == 0:
        for c in range(6):
            v = float(f[c]); t = e16(v + frac * lim[c] * (1 if k % 2 else -1))
            if 0 < abs(float(t) - v) <= 0.75 * lim[c]:
                f[c] = t; n += 1
    out.append(''.join(f))
open(dst, 'w').write('\n'.join(out) + '\n')
print(n)
EOF
}

# FOLDER:FRAME:COLUMNS -- the columns changed by 1 % (those where 1 % is
# far outside the envelope: in V6 and late in Case1 the u envelope is of
# the order of u itself)
for case in V1_dambreak_wendland_mls:PART_0005:4,2 V2_dambreak_cubic_nofilter_double:EPART:4,2 \
            V5_monaghan_wendland_shepard:PART_0009:4,2 V6_periodic_symplectic_double:PART_0003:4,1 \
            Case1_full:PART_0149:4; do
  IFS=: read -r n fr cols <<< "$case"; d=$REF/$n
  [ -d "$d" ] || { skip "$n not found"; continue; }
  env=$d/envelope.txt
  mkdir -p "$w/$n"; cp "$d/deck.txt" "$w/$n/"
  per=""; [[ $n == V6_* ]] && per="--periodic-x 2"
  k=$(perturb "$env" "$fr" "$d/$fr" "$w/$n/$fr" 0.5)
  if [ "${k:-0}" -lt 1000 ]; then fail "$n $fr: only ${k:-0} values perturbed"; continue; fi
  expect 1 "$n $fr: half-envelope perturbation ($k values) differs exactly" "$C" "$d/$fr" "$w/$n/$fr"
  expect 0 "$n $fr: half-envelope perturbation passes --envelope" "$C" --envelope "$env" $per "$d/$fr" "$w/$n/$fr"
  expect 1 "$n $fr: half-envelope perturbation fails --envelope --factor 0.2" "$C" --envelope "$env" --factor 0.2 $per "$d/$fr" "$w/$n/$fr"
  # the archive of the reference against the perturbed frame
  "$C" --pack "$d" "$w/ref.h5" --only "$fr" --only deck.txt > /dev/null
  expect 0 "$n $fr: archive of the reference vs perturbed frame passes --envelope" \
    "$C" --envelope "$env" $per "$w/ref.h5" "$w/$n/$fr"
  names=(x z u w rho p m)
  for col in ${cols//,/ }; do
    perturb "$env" "$fr" "$d/$fr" "$w/$n/$fr" 0 "$col" 1.01 > /dev/null
    expect 1 "$n $fr: ${names[$col]} changed by 1 % fails --envelope" "$C" --envelope "$env" $per "$d/$fr" "$w/$n/$fr"
    has "$n $fr: the report names column ${names[$col]}" "column ${names[$col]}"
  done
done

# a frame the envelope does not name: no envelope tolerance, flagged
d=$REF/V1_dambreak_wendland_mls
perturb "$d/envelope.txt" PART_0005 "$d/PART_0005" "$w/IPART" 0.5 > /dev/null
expect 1 "a frame without an envelope row gets no envelope tolerance" "$C" --envelope "$d/envelope.txt" "$d/IPART" "$w/IPART"
has "it is flagged as not in the envelope" "not in the envelope"
expect 0 "an unchanged frame without an envelope row agrees" "$C" --envelope "$d/envelope.txt" "$d/IPART" "$d/IPART"
# a broken envelope file is an unusable input
printf 'title\nframe x z u w rho p\nPART_0001 1e-7 zz 1 1 1 1\n' > "$w/env_bad.txt"
expect 2 "unparsable envelope value: exit 2" "$C" --envelope "$w/env_bad.txt" "$d/PART_0001" "$d/PART_0001"
has "the message names the envelope line" "env_bad.txt line 3"
expect 2 "envelope file missing: exit 2" "$C" --envelope "$w/none.txt" "$d/PART_0001" "$d/PART_0001"
exit 0
