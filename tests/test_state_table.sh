#!/usr/bin/env bash
# One description of the state (issue 11 item 3): src_c/state/sph_fields.h
# is the table of the solver's shared state from which the C declarations
# and the COMMON mapping are made.  This test reads legacy_f/common.2D on
# its own (python3, below: fixed-form statements, PARAMETER, type
# declarations, COMMON) and checks the table against it:
#  1. the parameters (npar, nb_max, ...) with the same values;
#  2. the same COMMON blocks, in the same order;
#  3. per block: the same members in the same order, with the same types
#     (integer -> int, real -> float, real*8 / double precision -> double,
#     real(kind_p) -> xz_t) and the same index ranges;
#  4. per block and XZ kind: every member of the C struct made from the
#     table (sph_blocks.h, compat/bind/common_2d.h) lies at the offset and
#     has the size that common.2D gives it, and the struct has the size of
#     the block (no padding);
#  5. every field has a meaning and a unit ("-" for none).
# The table is read through build/tests/xz4/state_table and xz8/state_table
# (tests/unit/state_table.c, built by make unit-tests), which print the
# X-macro lists as the compiler expands them.
# STATE_TABLE_COMMON=file checks another common.2D (for trying the test).
set -u
. "$(dirname "$0")/tools/common.sh"
cd "$REPO"
command -v python3 > /dev/null || { skip "state table: python3 is not installed"; exit 0; }
U=$REPO/build/tests
for k in 4 8; do
  [ -x "$U/xz$k/state_table" ] || { fail "state table: xz$k/state_table not built (run make unit-tests)"; exit 1; }
done
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
for k in 4 8; do
  "$U/xz$k/state_table" > "$w/table$k.tsv" || { fail "state table: xz$k/state_table failed"; exit 1; }
done

python3 - "${STATE_TABLE_COMMON:-$REPO/legacy_f/common.2D}" "$w/table4.tsv" "$w/table8.tsv" <<'EOF'
import re, sys

failed = False
def report(ok, label, why=""):
    global failed
    if ok:
        print("PASS " + label)
    else:
        print("FAIL %s: %s" % (label, why))
        failed = True

# ---- legacy_f/common.2D, read as gfortran reads fixed form -------------
def statements(path):
    out = []
    for raw in open(path):
        line = raw.rstrip("\n").expandtabs()[:72]
        if not line.strip() or line[0] in "cC*!":
            continue
        if "!" in line[6:]:
            line = line[:6] + line[6:].split("!", 1)[0]
        if len(line) > 5 and line[:5].strip() == "" and line[5] not in " 0":
            out[-1] += " " + line[6:].strip()       # continuation line
        else:
            out.append(line[6:].strip())
    return [s for s in out if s]

def split_top(text):                            # split at depth-0 commas
    parts, depth, cur = [], 0, ""
    for ch in text:
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        if ch == "," and depth == 0:
            parts.append(cur.strip()); cur = ""
        else:
            cur += ch
    if cur.strip():
        parts.append(cur.strip())
    return parts

def entity(text):                               # "a(0:npar)" -> ("a", "0:npar")
    m = re.match(r"^(\w+)\s*(?:\((.*)\))?$", text.strip())
    if not m:
        raise ValueError("cannot read '%s'" % text)
    return m.group(1), re.sub(r"\s+", "", (m.group(2) or "")).lower()

TYPES = [(r"integer(\*4)?", "int"), (r"real\*8|double\s+precision", "double"),
         (r"real\s*\(\s*kind_p\s*\)", "xz_t"), (r"real(\*4)?", "float")]
params, decl, blocks = {}, {}, []
for st in statements(sys.argv[1]):
    low = st.lower()
    if low.startswith("implicit") or low.startswith("include"):
        continue
    m = re.match(r"^parameter\s*\((.*)\)$", st, re.I)
    if m:
        for a in split_top(m.group(1)):
            k, v = a.split("=")
            params[k.strip().lower()] = v.strip()
        continue
    if re.match(r"^common\s*/", st, re.I):
        for name, lst in re.findall(r"/\s*(\w+)\s*/([^/]*)", st):
            blocks.append((name.lower(), [entity(e) for e in split_top(lst)]))
        continue
    for pat, ctype in TYPES:
        m = re.match(r"^(%s)\s+(\w.*)$" % pat, st, re.I)
        if m:
            for e in split_top(m.group(m.lastindex)):
                n, dims = entity(e)
                decl[n.lower()] = (ctype, dims)
            break
    else:
        report(False, "common.2D", "statement not understood: " + st)

def value(expr):
    try:
        return int(eval(re.sub(r"[A-Za-z_]\w*",
                                lambda m: "(%s)" % value(params[m.group(0).lower()]),
                                expr), {"__builtins__": {}}))
    except Exception:
        raise ValueError("cannot evaluate '%s'" % expr)

def count(dims):                                # elements of "6,0:npar"
    n = 1
    for d in split_top(dims) if dims else []:
        lo, hi = d.split(":") if ":" in d else ("1", d)
        n *= value(hi) - value(lo) + 1
    return n

# the Fortran members: name, type, dims (from the declaration or COMMON)
fort = []
for b, ents in blocks:
    mem = []
    for n, dims in ents:
        t, ddims = decl.get(n.lower(), (None, ""))
        if t is None:
            report(False, "common.2D /%s/" % b, "%s has no type declaration" % n)
        mem.append((n, t, dims or ddims))
    fort.append((b, mem))

# ---- the table, as state_table prints it ---------------------------------
def table(path):
    prm, blk = {}, []
    for line in open(path):
        f = line.rstrip("\n").split("\t")
        if f[0] == "param":
            prm[f[1]] = int(f[2])
        elif f[0] == "block":
            blk.append((f[1], f[2], int(f[3]), []))
        elif f[0] == "field":
            blk[-1][3].append(dict(name=f[1], type=f[2], range=f[3].replace(" ", "").lower(),
                                   offset=int(f[4]), size=int(f[5]), elem=int(f[6]),
                                   meaning=f[7], unit=f[8]))
    return prm, blk
tabs = {k: table(p) for k, p in ((4, sys.argv[2]), (8, sys.argv[3]))}
tprm, tblk = tabs[4]

# 1. parameters
bad = ["%s: table %s, common.2D %s" % (k, v, params.get(k, "missing"))
       for k, v in tprm.items() if k not in params or value(params[k]) != v]
bad += ["%s: not in the table" % k for k in params if k not in tprm]
report(not bad, "state table: parameters %s as in common.2D" % " ".join(sorted(tprm)), "; ".join(bad))

# 2. blocks
tnames, fnames = [b[0] for b in tblk], [b[0] for b in fort]
report(tnames == fnames, "state table: the %d COMMON blocks of common.2D, in its order" % len(fnames),
       "table %s, common.2D %s" % (" ".join(tnames), " ".join(fnames)))

# 3. members, order, types, ranges
fdict = dict(fort)
for b, kind, size, fields in tblk:
    if b not in fdict:
        report(False, "state table /%s/" % b, "no such block in common.2D")
        continue
    fm, why = fdict[b], ""
    for i in range(max(len(fm), len(fields))):
        t = fields[i] if i < len(fields) else None
        f = fm[i] if i < len(fm) else None
        if t is None or f is None:
            why = "member %d: table %s, common.2D %s" % (i + 1, t["name"] if t else "(none)",
                                                         f[0] if f else "(none)")
        elif t["name"] != f[0]:
            why = "member %d: table %s, common.2D %s" % (i + 1, t["name"], f[0])
        elif t["type"] != f[1]:
            why = "%s: table type %s, common.2D %s" % (f[0], t["type"], f[1])
        elif t["range"] != f[2]:
            why = "%s: table range (%s), common.2D (%s)" % (f[0], t["range"], f[2])
        if why:
            break
    report(not why, "state table /%s/: %d members as in common.2D (names, order, types, ranges)"
           % (b, len(fm)), why)

# 4. layout per XZ kind
for k in (4, 8):
    esize = {"int": 4, "float": 4, "double": 8, "xz_t": k}
    for b, kind, size, fields in tabs[k][1]:
        fm, why, off = fdict.get(b, []), "", 0
        fsize = sum(count(f[2]) * esize.get(f[1] or "", 0) for f in fm)
        if [t["name"] for t in fields] != [f[0] for f in fm]:
            why = "the members differ from common.2D"
        for t, f in zip(fields, fm):
            if why:
                break
            want = count(f[2]) * esize.get(f[1] or "", 0)
            if t["elem"] != esize.get(t["type"]):
                why = "%s: element of %d bytes, %s has %d" % (t["name"], t["elem"], t["type"], esize.get(t["type"], 0))
            elif t["offset"] != off or t["size"] != want:
                why = "%s: C offset %d size %d, common.2D offset %d size %d" % (
                    t["name"], t["offset"], t["size"], off, want)
            off += want
        if not why and size != off:
            why = "struct of %d bytes, block of %d" % (size, off)
        report(not why, "state table layout xz%d /%s/: every member at common.2D's offset and size (%d bytes)"
               % (k, b, fsize), why)

# 5. meaning and unit
allf = [(b, t) for b, _, _, fields in tblk for t in fields]
bad = ["/%s/ %s" % (b, t["name"]) for b, t in allf if not t["meaning"].strip() or not t["unit"].strip()]
report(not bad, "state table: every one of the %d fields has a meaning and a unit" % len(allf),
       "none for " + ", ".join(bad))
sys.exit(1 if failed else 0)
EOF
[ $? -eq 0 ] || FAILED=1
exit $FAILED
