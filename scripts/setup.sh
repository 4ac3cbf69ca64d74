#!/bin/bash
# Ekijoka set-up: install what is missing, prepare the OpenFOAM v1912 build tree and the
# Python environment. Idempotent: every step checks before it acts, so a second run only
# checks (a few seconds).
#
# Everything it makes goes into build/ (git-ignored):
#   build/OpenFOAM-v1912/   matching source of the Debian package: headers, wmake, etc/
#   build/platforms/        our libraries and solvers (FOAM_USER_LIBBIN / FOAM_USER_APPBIN)
#   build/venv/             Python packages and our scripts/ package
#   build/bashrc            the environment; source it to use our solver by hand
#
# The Python packages are pinned in scripts/requirements.txt. The OpenFOAM source comes by
# apt-get source, through a deb-src entry derived from the machine's own deb entries;
# ./scripts/setup.sh --print-deb-src shows the entry it would add (empty: none needed).

set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$top/build"
foamSrc="$build/OpenFOAM-v1912"
debPackages=(openfoam libopenfoam liggghts libliggghts-dev openmpi-bin libopenmpi-dev
    dpkg-dev make g++ flex python3-venv)
# The Python packages, each at an exact version, for every pip install below.
pyPins="$top/scripts/requirements.txt"

say() { echo "ekijoka setup: $*"; }
die() { echo "ekijoka setup: error: $*" >&2; exit 1; }

# Run as root, through sudo, or explain what is needed.
asRoot() {
    if [ "$(id -u)" = 0 ]; then "$@"
    elif command -v sudo >/dev/null && sudo -n true 2>/dev/null; then sudo "$@"
    else die "needs root for '$*': run it as root or with sudo, then run ./Allrun again"
    fi
}

isInstalled() {
    dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"
}

aptUpdated=false
aptUpdate() {
    $aptUpdated || { say "apt-get update"; asRoot apt-get update -q >/dev/null; aptUpdated=true; }
}

installPackages() {
    local missing=() p
    for p in "${debPackages[@]}"; do isInstalled "$p" || missing+=("$p"); done
    [ ${#missing[@]} = 0 ] && return
    say "installing Debian packages: ${missing[*]}"
    aptUpdate
    asRoot env DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}" >/dev/null ||
        die "apt-get install ${missing[*]} failed: check the Debian mirror in /etc/apt/sources.list.d"
}

# The machine's apt entries in the files given, one line per entry and suite, tab-separated:
#   type  URI  suite  components  signed-by  trusted      ('-' where the entry has none)
# from the one-line format (sources.list, *.list) and deb822 (*.sources); commented-out and
# 'Enabled: no' entries are left out. A Signed-By holding a key block keeps its line breaks
# as \037.
aptEntries() {
    local f
    for f in "$@"; do
        [ -r "$f" ] || continue
        case $f in
        *.sources) awk -v OFS='\t' '
            function flush(  nt, t, nu, u, ns, s, i, j, k) {
                if (f["types"] != "" && tolower(f["enabled"]) != "no") {
                    nt = split(f["types"], t, /[ \t\037]+/)
                    nu = split(f["uris"], u, /[ \t\037]+/)
                    ns = split(f["suites"], s, /[ \t\037]+/)
                    gsub(/[ \t\037]+/, " ", f["components"])
                    for (i = 1; i <= nt; i++) for (j = 1; j <= nu; j++) for (k = 1; k <= ns; k++)
                        print t[i], u[j], s[k], f["components"],
                            f["signed-by"] == "" ? "-" : f["signed-by"],
                            f["trusted"] == "" ? "-" : f["trusted"]
                }
                split("", f); key = ""
            }
            /^#/ { next }
            /^[ \t]*$/ { flush(); next }
            /^[ \t]/ { if (key != "") f[key] = f[key] "\037" $0; next }
            {
                i = index($0, ":"); key = tolower(substr($0, 1, i - 1)); v = substr($0, i + 1)
                gsub(/^[ \t]+|[ \t]+$/, "", v); f[key] = v
            }
            END { flush() }' "$f" ;;
        *) awk -v OFS='\t' '
            { sub(/#.*/, "") }
            $1 != "deb" && $1 != "deb-src" { next }
            {
                type = $1; rest = $0; sub(/^[ \t]*deb(-src)?[ \t]+/, "", rest)
                signed = "-"; trusted = "-"
                if (rest ~ /^\[/) {
                    i = index(rest, "]"); no = split(substr(rest, 2, i - 2), o, /[ \t]+/)
                    rest = substr(rest, i + 1)
                    for (k = 1; k <= no; k++) {
                        if (o[k] ~ /^signed-by=/) signed = substr(o[k], 11)
                        if (o[k] ~ /^trusted=/) trusted = substr(o[k], 9)
                    }
                }
                nw = split(rest, w, /[ \t]+/); n = 0
                for (k = 1; k <= nw; k++) if (w[k] != "") x[++n] = w[k]
                comps = ""
                for (k = 3; k <= n; k++) comps = comps (k > 3 ? " " : "") x[k]
                if (n >= 2) print type, x[1], x[2], comps, signed, trusted
            }' "$f" ;;
        esac
    done
}

# The deb-src entry (deb822) that mirrors the enabled deb entries carrying the installed
# openfoam (by apt's own index: the suite and component it comes from, e.g. bookworm main,
# not -security or -updates unless it comes from there): same URIs, Suites, Components and
# Signed-By, Types: deb-src. Parts that an enabled deb-src entry in the files already serves
# are left out, so the output is empty when the machine needs nothing added. Fails when no
# enabled deb entry in the files carries openfoam.
debSrcEntry() {
    local version
    version=$(dpkg-query -W -f='${Version}' openfoam 2>/dev/null) || version=
    awk -F'\t' '
        function add(list, word) {
            return index(" " list " ", " " word " ") ? list : list (list == "" ? "" : " ") word
        }
        FNR == NR { want[$1 "\t" $2 "\t" $3] = 1; next }
        {
            uri = $2; sub(/\/+$/, "", uri); nc = split($4, c, " ")
            for (i = 1; i <= nc; i++) {
                k = uri "\t" $3 "\t" c[i]
                if (!(k in want)) continue
                if ($1 == "deb-src") { served[k] = 1; continue }
                if (k in group) continue
                group[k] = $2 "\t" $5 "\t" $6; key[++nk] = k; suite[k] = $3; comp[k] = c[i]
            }
        }
        END {
            if (nk == 0) exit 1
            for (i = 1; i <= nk; i++) {
                k = key[i]; g = group[k]
                if (k in served) continue
                if (!(g in suites)) order[++ng] = g
                suites[g] = add(suites[g], suite[k]); comps[g] = add(comps[g], comp[k])
            }
            for (i = 1; i <= ng; i++) {
                g = order[i]; split(g, p, "\t"); signed = p[2]; gsub(/\037/, "\n", signed)
                printf "%sTypes: deb-src\nURIs: %s\nSuites: %s\nComponents: %s\n", sep, p[1], suites[g], comps[g]
                if (p[2] != "-") printf "Signed-By:%s%s\n", (signed ~ /^\n/ ? "" : " "), signed
                if (p[3] != "-") printf "Trusted: %s\n", p[3]
                sep = "\n"
            }
        }' <(apt-cache madison openfoam 2>/dev/null |
            awk -F' *[|] *' -v v="$version" '(v == "" || $2 == v) && $3 ~ / Packages$/ {
                split($3, w, " "); uri = w[1]; sub(/\/+$/, "", uri)
                n = split(w[2], s, "/"); suite = s[1]
                for (i = 2; i < n; i++) suite = suite "/" s[i]
                print uri "\t" suite "\t" s[n] }') <(aptEntries "$@")
}

# The machine's apt source files, less ours.
srcList=/etc/apt/sources.list.d/ekijoka-src.sources
machineSources() {
    local f
    for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources; do
        [ "$f" = "$srcList" ] || [ ! -e "$f" ] || echo "$f"
    done
}

# Make apt able to fetch openfoam's source: write our deb-src entry, derived from the
# machine's own deb entries, unless the machine's deb-src entries already serve it.
ensureDebSrc() {
    local entry sources
    mapfile -t sources < <(machineSources)
    entry=$(debSrcEntry "${sources[@]}") || {
        aptUpdate  # the package lists may be missing
        entry=$(debSrcEntry "${sources[@]}") ||
            die "no enabled deb entry in /etc/apt/sources.list* carries openfoam: add a deb-src line for the mirror you install openfoam from, then rerun ./Allrun"
    }
    if [ -z "$entry" ]; then
        [ -f "$srcList" ] || return 0
        say "the machine's own deb-src entries serve openfoam: removing $srcList"
        asRoot rm -f "$srcList"
    else
        [ "$(cat "$srcList" 2>/dev/null)" != "$entry" ] || return 0
        say "adding a deb-src entry like the deb entry openfoam comes from ($srcList)"
        printf '%s\n' "$entry" | asRoot tee "$srcList" >/dev/null
    fi
    aptUpdated=false
}

# The headers and wmake are not packaged: take the source of exactly the installed package.
fetchFoamSource() {
    [ -f "$foamSrc/etc/bashrc" ] && return
    local version
    version=$(dpkg-query -W -f='${source:Version}' openfoam)
    ensureDebSrc
    aptUpdate
    say "fetching the OpenFOAM source $version (apt-get source)"
    rm -rf "$build/src" && mkdir -p "$build/src"
    (cd "$build/src" && apt-get source -q "openfoam=$version" >/dev/null 2>&1) ||
        die "apt-get source openfoam=$version failed: check the deb-src entry for the mirror openfoam comes from (./scripts/setup.sh --print-deb-src shows it)"
    mv "$build"/src/openfoam-*/ "$foamSrc"
    rm -rf "$build/src"
}

# lnInclude folders of the libraries our code includes (wmakeLnInclude -u is incremental).
foamLibs=(OpenFOAM OSspecific/POSIX finiteVolume meshTools sampling dynamicFvMesh dynamicMesh
    fvOptions fileFormats surfMesh transportModels/incompressible
    transportModels/interfaceProperties transportModels/twoPhaseMixture
    transportModels/immiscibleIncompressibleTwoPhaseMixture
    TurbulenceModels/turbulenceModels TurbulenceModels/incompressible)

writeBashrc() {
    cat >"$build/bashrc.new" <<EOF
# Ekijoka environment (written by scripts/setup.sh). Source it from bash.
_ekijoka_opts=\$-; set +eu
. "$foamSrc/etc/bashrc" WM_MPLIB=SYSTEMOPENMPI WM_LABEL_SIZE=32 WM_PRECISION_OPTION=DP WM_COMPILE_OPTION=Opt
# Link against, and run with, the Debian build of the libraries and tools.
export FOAM_LIBBIN=/usr/lib FOAM_APPBIN=/usr/bin
export FOAM_USER_LIBBIN="$build/platforms/lib" FOAM_USER_APPBIN="$build/platforms/bin"
export EKIJOKA_DIR="$top"
export PATH="\$FOAM_USER_APPBIN:$build/venv/bin:\$PATH"
export LD_LIBRARY_PATH="\$FOAM_USER_LIBBIN:/usr/lib/openmpi-system:/usr/lib:\$LD_LIBRARY_PATH"
# Open MPI refuses root without these; 2-core machines need oversubscription for -np 2
# plus LIGGGHTS helpers.
[ "\$(id -u)" = 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
case \$_ekijoka_opts in *e*) set -e;; esac; case \$_ekijoka_opts in *u*) set -u;; esac
unset _ekijoka_opts
EOF
    mv "$build/bashrc.new" "$build/bashrc"
}

buildFoamTools() {
    # shellcheck disable=SC1091
    . "$build/bashrc"
    if [ ! -x "$foamSrc/platforms/tools/linux64Gcc/wmkdepend" ]; then
        say "building wmake tools"
        make -s -C "$foamSrc/wmake/src" >/dev/null
    fi
    local lib
    for lib in "${foamLibs[@]}"; do
        [ -d "$foamSrc/src/$lib/lnInclude" ] || wmakeLnInclude -u "$foamSrc/src/$lib" >/dev/null 2>&1 ||
            die "wmakeLnInclude failed for src/$lib: is build/OpenFOAM-v1912 complete? (delete it and rerun)"
    done
}

setupPython() {
    local venv="$build/venv" stamp="$build/venv/.ekijoka-stamp" want pip
    want=$(cat "$pyPins" "$top/scripts/pyproject.toml" | md5sum)
    [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ] && return
    say "preparing the Python environment in build/venv (scripts/requirements.txt)"
    [ -x "$venv/bin/python" ] || python3 -m venv "$venv" ||
        die "python3 -m venv failed: install the Debian package python3-venv"
    pip=("$venv/bin/pip" --disable-pip-version-check)
    "${pip[@]}" install -q -r "$pyPins" ||
        die "pip install -r scripts/requirements.txt failed: check that PyPI is reachable"
    # Our package with the pinned setuptools and nothing else: its dependencies are pinned above.
    "${pip[@]}" install -q --no-deps --no-build-isolation -e "$top/scripts" ||
        die "pip install -e scripts failed: see the message above"
    "${pip[@]}" check >/dev/null ||
        die "scripts/requirements.txt does not meet scripts/pyproject.toml: $("${pip[@]}" check | head -1)"
    echo "$want" >"$stamp"
}

main() {
    case ${1-} in
    "") ;;
    --print-deb-src)
        # What fetchFoamSource would write to $srcList (empty: nothing needed), root not needed.
        local sources
        mapfile -t sources < <(machineSources)
        debSrcEntry "${sources[@]}" || die "no enabled deb entry in /etc/apt/sources.list* carries openfoam"
        return ;;
    *) die "unknown option '$1' (./scripts/setup.sh [--print-deb-src])" ;;
    esac
    mkdir -p "$build/platforms/lib" "$build/platforms/bin"
    installPackages
    fetchFoamSource
    writeBashrc
    buildFoamTools
    setupPython
    say "ready (environment: build/bashrc)"
}

# Sourced, it only defines the functions (to try one: . scripts/setup.sh; aptEntries FILE...).
[ "${BASH_SOURCE[0]}" != "$0" ] || main "$@"
