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

set -euo pipefail
top=$(cd "${0%/*}/.." && pwd)
build="$top/build"
foamSrc="$build/OpenFOAM-v1912"
debPackages=(openfoam libopenfoam liggghts libliggghts-dev openmpi-bin libopenmpi-dev
    dpkg-dev make g++ flex python3-venv)
pyPackages=(numpy matplotlib meshio pytest)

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

# The headers and wmake are not packaged: take the source of exactly the installed package.
fetchFoamSource() {
    [ -f "$foamSrc/etc/bashrc" ] && return
    local version list=/etc/apt/sources.list.d/ekijoka-src.sources
    version=$(dpkg-query -W -f='${source:Version}' openfoam)
    if ! grep -rqs '^\(Types: \)\?deb-src' /etc/apt/sources.list /etc/apt/sources.list.d; then
        say "adding a deb-src entry for bookworm main ($list)"
        printf 'Types: deb-src\nURIs: http://deb.debian.org/debian\nSuites: bookworm\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' |
            asRoot tee "$list" >/dev/null
        aptUpdated=false
    fi
    aptUpdate
    say "fetching the OpenFOAM source $version (apt-get source)"
    rm -rf "$build/src" && mkdir -p "$build/src"
    (cd "$build/src" && apt-get source -q "openfoam=$version" >/dev/null 2>&1) ||
        die "apt-get source openfoam=$version failed: is a deb-src line for bookworm main enabled?"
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
    local venv="$build/venv" stamp="$build/venv/.ekijoka-stamp" want
    want="${pyPackages[*]} $(cat "$top/scripts/pyproject.toml" | md5sum)"
    [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ] && return
    say "preparing the Python environment in build/venv"
    [ -x "$venv/bin/python" ] || python3 -m venv "$venv" ||
        die "python3 -m venv failed: install the Debian package python3-venv"
    "$venv/bin/pip" install -q --disable-pip-version-check "${pyPackages[@]}" ||
        die "pip install ${pyPackages[*]} failed: check that PyPI is reachable"
    "$venv/bin/pip" install -q --disable-pip-version-check -e "$top/scripts" ||
        die "pip install -e scripts failed: see the message above"
    echo "$want" >"$stamp"
}

mkdir -p "$build/platforms/lib" "$build/platforms/bin"
installPackages
fetchFoamSource
writeBashrc
buildFoamTools
setupPython
say "ready (environment: build/bashrc)"
