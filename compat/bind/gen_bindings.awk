# compat/bind/gen_bindings.awk -- the Fortran bindings of hybrid builds,
# written from the table compat/bind/modules.txt (its header describes the
# columns; docs/porting.md "Bindings" the mechanism).  POSIX awk.
#
#   awk -v module=M -f compat/bind/gen_bindings.awk compat/bind/modules.txt
#       writes M's binding (C source) on stdout; make puts it in
#       build/compat/bind/gen/M.c
#   awk -v list=all|gen|manual -f compat/bind/gen_bindings.awk compat/bind/modules.txt
#       prints the table's modules (all of them, the generated ones, the
#       hand-written ones), one a line
#
# Every row is checked whatever is asked; a malformed row, a module listed
# twice or a module without a row is reported as FILE:LINE: message on
# stderr, and the exit status is 1 (with nothing on stdout).

function err(msg) {
    print FILENAME ":" FNR ": " msg | "cat 1>&2"
    bad = 1
}

function trim(x) {
    sub(/^[ \t]+/, "", x)
    sub(/[ \t]+$/, "", x)
    return x
}

# "T *p" or "T p" -> "T *p" / "T p", spacing as clang-format writes it
function decl(type, name) {
    return (type ~ /\*$/) ? type name : type " " name
}

# prints HEAD(ITEMS[1], ..., ITEMS[N])TAIL, breaking lines after commas
# to stay within 80 columns; continuation lines align with the parenthesis
# (or are indented 8 columns when that leaves too little room)
function wrap(head, items, n, tail,    line, ind, i, piece) {
    line = head "("
    ind = length(line) <= 40 ? length(line) : 8
    if (n == 0) {
        out = out line tail "\n"
        return
    }
    for (i = 1; i <= n; i++) {
        piece = items[i] (i < n ? "," : tail)
        if (i > 1 && length(line) + 1 + length(piece) > 80) {
            out = out line "\n"
            line = sprintf("%" ind "s", "") piece
        } else
            line = line (i > 1 ? " " : "") piece
    }
    out = out line "\n"
}

# appends TEXT to out as a C comment, its words wrapped within 79 columns
function comment(text,    w, n, i, line) {
    n = split(text, w, " ")
    line = "/*"
    for (i = 1; i <= n; i++) {
        if (length(line) + 1 + length(w[i]) > 79) {
            out = out line "\n"
            line = " *"
        }
        line = line " " w[i]
    }
    out = out line " */\n"
}

BEGIN {
    if ((module == "") == (list == "")) {
        print "gen_bindings.awk: give -v module=NAME or -v list=all|gen|manual" | "cat 1>&2"
        bad = 1
        exit 1
    }
    if (list != "" && list != "all" && list != "gen" && list != "manual") {
        print "gen_bindings.awk: list=" list ": not all, gen or manual" | "cat 1>&2"
        bad = 1
        exit 1
    }
    nrows = 0
}

/^[ \t]*(#|$)/ { next }

{
    name = $1
    if (name !~ /^[a-z_][a-z0-9_]*$/) {
        err("module name '" name "' is not a lower-case C name")
        next
    }
    if (name in seen) {
        err(name ": listed twice (first on line " seen[name] ")")
        next
    }
    seen[name] = FNR
    ret = $2
    if (ret == "manual") {
        if (NF != 2)
            err(name ": a manual row has no further columns")
        kind[name] = "manual"
        rows[++nrows] = name
        next
    }
    if (ret != "void" && ret != "status") {
        err(name ": return '" ret "' is not void, status or manual")
        next
    }
    st = $3
    if (st != "state" && st != "const") {
        err(name ": state '" st "' is not state or const")
        next
    }
    if (NF < 4) {
        err(name ": no parameters column (- for none)")
        next
    }
    # the parameters: the rest of the line after the third column
    rest = $0
    for (k = 1; k <= 3; k++) {
        sub(/^[ \t]*[^ \t]+/, "", rest)
    }
    rest = trim(rest)
    kind[name] = "gen"
    rows[++nrows] = name
    if (name != module)
        np = -1
    else
        np = 0
    if (rest != "-") {
        n = split(rest, parts, ",")
        for (k = 1; k <= n; k++) {
            p = trim(parts[k])
            # TYPE NAME: TYPE words and stars (a pointer has one), NAME a C identifier
            if (p !~ /^[A-Za-z_][A-Za-z0-9_ *]*[ *][A-Za-z_][A-Za-z0-9_]*$/) {
                err(name ": parameter '" p "' is not TYPE NAME (arrays and the like need a manual binding)")
                continue
            }
            match(p, /[A-Za-z_][A-Za-z0-9_]*$/)
            pn = substr(p, RSTART)
            pt = trim(substr(p, 1, RSTART - 1))
            if (pt ~ /^(const|struct|unsigned|signed)?$/ || pt ~ /struct sph_state/) {
                err(name ": parameter '" p "' has no type, or is the state (which is the state column)")
                continue
            }
            if (np >= 0) {
                np++
                ptype[np] = pt
                pname[np] = pn
            }
        }
    }
    if (name == module) {
        mret = ret
        mstate = st
        mnp = np
    }
}

END {
    if (bad)
        exit 1
    if (list != "") {
        for (k = 1; k <= nrows; k++)
            if (list == "all" || kind[rows[k]] == list)
                print rows[k]
        exit 0
    }
    if (!(module in kind)) {
        print FILENAME ": module " module " has no row (add one: see the table's header)" | "cat 1>&2"
        exit 1
    }
    if (kind[module] == "manual") {
        print FILENAME ": module " module " is manual: its binding is compat/bind/manual/" module ".c" | "cat 1>&2"
        exit 1
    }
    m = module
    cret = (mret == "status") ? "int" : "void"
    sdecl = (mstate == "const" ? "const " : "") "struct sph_state *s"
    for (k = 1; k <= mnp; k++) {
        ptr = (ptype[k] ~ /\*/)
        cdecl[k] = decl(ptype[k], pname[k])
        fdecl[k] = ptr ? cdecl[k] : decl(ptype[k] " *", pname[k])
        tocall[k] = ptr ? pname[k] : "*" pname[k]     # Fortran -> C
        fromcall[k] = ptr ? pname[k] : "&" pname[k]   # C -> Fortran
    }

    comment(m ".c -- generated by compat/bind/gen_bindings.awk from the row of " \
            m " in compat/bind/modules.txt (edit the row, not this file). " \
            "The two weak definitions of the module's binding: the Fortran " \
            "symbol " m "_ calling the C twin on msph_common_state(), and the " \
            "C function " m " calling the Fortran routine; a hybrid link " \
            "keeps the one it needs (docs/porting.md \"Bindings\").")
    out = out "#include \"" m ".h\"\n"
    out = out "#include \"common_state.h\"\n"
    out = out "#include \"fortran_names.h\"\n\n"

    # the Fortran routine's prototype
    if (mnp == 0) {
        out = out "void FORTRAN_NAME(" m ")(void);\n\n"
    } else {
        for (k = 1; k <= mnp; k++) a[k] = fdecl[k]
        wrap("void FORTRAN_NAME(" m ")", a, mnp, ");")
        out = out "\n"
    }

    # Fortran calling C
    if (mnp == 0) {
        out = out "__attribute__((weak)) void FORTRAN_NAME(" m ")(void)\n"
    } else {
        for (k = 1; k <= mnp; k++) a[k] = fdecl[k]
        wrap("__attribute__((weak)) void FORTRAN_NAME(" m ")", a, mnp, ")")
    }
    out = out "{\n"
    a[1] = "msph_common_state()"
    for (k = 1; k <= mnp; k++) a[k + 1] = tocall[k]
    if (mret == "status")
        wrap("    msph_common_check(" m, a, mnp + 1, "));")
    else
        wrap("    " m, a, mnp + 1, ");")
    out = out "}\n\n"

    # C calling Fortran
    a[1] = sdecl
    for (k = 1; k <= mnp; k++) a[k + 1] = cdecl[k]
    wrap("__attribute__((weak)) " cret " " m, a, mnp + 1, ")")
    out = out "{\n"
    out = out "    (void)s;\n"
    for (k = 1; k <= mnp; k++) a[k] = fromcall[k]
    wrap("    FORTRAN_NAME(" m ")", a, mnp, ");")
    if (mret == "status")
        out = out "    return MSPH_OK;\n"
    out = out "}\n"
    printf "%s", out
}
