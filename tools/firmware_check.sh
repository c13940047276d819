#!/usr/bin/env bash
# Compile every object of the firmware against a real ESP-IDF 5.x tree, with IDF's own CMake
# and flags, using Debian's Xtensa GCC in place of Espressif's toolchain (nothing is linked).
#
#   IDF_PATH=/path/to/esp-idf tools/firmware_check.sh [FIRMWARE_DIR] [NAME]
#
# FIRMWARE_DIR defaults to firmware/; NAME (default "firmware") names the build folder
# build/idf/NAME. The ESP-IDF tree is $IDF_PATH (make firmware-check IDF=...); the managed
# components the firmware declares (espressif__asio, espressif__mdns, espressif__led_strip,
# espressif__sock_utils) come from $IDF_COMPONENTS, by default managed_components/ beside the
# tree. Nothing of either is copied: what the check generates lives under build/idf/.
# Exit codes: 0 compiled, 1 a compile error or warning, 2 set-up failed, 3 no ESP-IDF (skipped).
set -euo pipefail

ROOT="$(cd "$(dirname "$0")/.." && pwd)"
FW="$(cd "${1:-$ROOT/firmware}" && pwd)"
NAME="${2:-firmware}"
IDF_TREE="${IDF_PATH:-}"
WORK="$ROOT/build/idf"
SYSROOT="$WORK/sysroot"
TOOLBIN="$WORK/toolchain/bin"
VENV="$WORK/venv"
OUT="$WORK/$NAME"
APT_PKGS=(gcc-xtensa-lx106 libnewlib-dev ninja-build cmake python3-venv)

say() { echo "firmware-check: $*"; }
die() { say "$*" >&2; exit 2; }

if [ -z "$IDF_TREE" ]; then
    say "skipped (no ESP-IDF: set IDF_PATH)"
    exit 3
fi
[ -f "$IDF_TREE/tools/cmake/idf.cmake" ] ||
    die "$IDF_TREE is not an ESP-IDF tree (no tools/cmake/idf.cmake): give IDF=<the esp-idf folder>"
IDF_TREE="$(cd "$IDF_TREE" && pwd)"
COMPONENTS="${IDF_COMPONENTS:-$(dirname "$IDF_TREE")/managed_components}"
[ -d "$COMPONENTS/espressif__asio" ] ||
    { say "no managed components at $COMPONENTS (set IDF_COMPONENTS; see firmware/README.md)" >&2; exit 2; }
IDF_VERSION="$(sed -n 's/^set(IDF_VERSION_\(MAJOR\|MINOR\|PATCH\) \([0-9]*\))/\2/p' \
    "$IDF_TREE/tools/cmake/version.cmake" | paste -sd.)"

install_packages() {
    local missing=()
    for p in "${APT_PKGS[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
    [ ${#missing[@]} -eq 0 ] && return 0
    say "installing ${missing[*]}"
    local sudo=""; [ "$(id -u)" = 0 ] || sudo=sudo
    $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" \
        >/dev/null || die "apt-get install ${missing[*]} failed"
}

# newlib 3.3 headers patched to the newlib 4.x API that IDF 5.5 expects, plus libstdc++ 12.2
# headers configured for newlib (headers only: the .deb is unpacked, not installed).
make_sysroot() {
    [ -f "$SYSROOT/.ready" ] && return 0
    rm -rf "$SYSROOT" && mkdir -p "$SYSROOT/dl"
    cp -r /usr/include/newlib "$SYSROOT/newlib"
    sed -i 's/extern struct _reent \*const _global_impure_ptr/extern struct _reent *_global_impure_ptr/' \
        "$SYSROOT/newlib/sys/reent.h"
    sed -i 's/^#ifdef __rtems__$/#if defined(__rtems__) || defined(__XTENSA__)/' "$SYSROOT/newlib/sys/features.h"
    sed -i 's/\bfds_bits\b/__fds_bits/g' "$SYSROOT/newlib/sys/select.h"
    (cd "$SYSROOT/dl" && apt-get download libstdc++-arm-none-eabi-dev >/dev/null 2>&1) \
        || { apt-get update -qq && (cd "$SYSROOT/dl" && apt-get download libstdc++-arm-none-eabi-dev >/dev/null); } \
        || die "apt-get download libstdc++-arm-none-eabi-dev failed"
    dpkg -x "$SYSROOT"/dl/*.deb "$SYSROOT/dl/x"
    mv "$SYSROOT/dl/x/usr/include/newlib/c++" "$SYSROOT/c++"
    rm -rf "$SYSROOT/dl"
    touch "$SYSROOT/.ready"
}

# Wrappers named as IDF's toolchain file expects. They add the include dirs above; a link
# (only CMake's compiler probe links) becomes a relocatable link without any library.
make_wrappers() {
    mkdir -p "$TOOLBIN"
    local gccinc fixed cxx="$SYSROOT/c++/12.2.1"
    gccinc="$(xtensa-lx106-elf-gcc -print-file-name=include)"
    fixed="$(xtensa-lx106-elf-gcc -print-file-name=include-fixed)"
    local cinc="-isystem $gccinc -isystem $SYSROOT/newlib -isystem $fixed"
    local cxxinc="-isystem $cxx -isystem $cxx/arm-none-eabi -isystem $cxx/backward $cinc"
    for tool in gcc g++; do
        local inc="$cinc"; [ "$tool" = g++ ] && inc="$cxxinc"
        cat > "$TOOLBIN/xtensa-esp32-elf-$tool" <<EOF
#!/bin/sh
for a in "\$@"; do case "\$a" in -c|-E|-S|-M|-MM) exec xtensa-lx106-elf-$tool -nostdinc $inc "\$@";; esac; done
exec xtensa-lx106-elf-$tool -nostdinc $inc "\$@" -nostdlib -Wl,-r
EOF
        chmod +x "$TOOLBIN/xtensa-esp32-elf-$tool"
    done
    for tool in ar ranlib nm objcopy objdump size strip readelf ld as gcc-ar gcc-nm gcc-ranlib; do
        printf '#!/bin/sh\nexec xtensa-lx106-elf-%s "$@"\n' "$tool" > "$TOOLBIN/xtensa-esp32-elf-$tool"
        chmod +x "$TOOLBIN/xtensa-esp32-elf-$tool"
    done
}

make_venv() {
    [ -f "$VENV/.ready" ] && return 0
    say "creating the Python venv for IDF's CMake"
    rm -rf "$VENV"
    python3 -m venv "$VENV" || die "python3 -m venv failed"
    "$VENV/bin/pip" install -q esp-idf-kconfig 'idf-component-manager~=2.2' pyparsing click packaging \
        || die "pip install of IDF's Python packages failed"
    touch "$VENV/.ready"
}

configure() {
    rm -rf "$OUT" && mkdir -p "$OUT"
    say "configuring $FW for esp32 with IDF's CMake"
    if ! cmake -G Ninja -S "$FW" -B "$OUT/build" -DIDF_TARGET=esp32 -DCOMPONENTS=main \
        -DSDKCONFIG="$OUT/sdkconfig" -DEXTRA_COMPONENT_DIRS="$COMPONENTS" -DPYTHON_DEPS_CHECKED=1 -DPYTHON="$VENV/bin/python" \
        > "$OUT/configure.log" 2>&1; then
        tail -n 40 "$OUT/configure.log"
        say "FAILED: IDF's CMake could not configure $FW (log: $OUT/configure.log)"
        exit 1
    fi
}

# The project's own sources (main, robot_*) and the managed components they use, each
# compiled with the exact command IDF's CMake wrote for it (compile_commands.json). Run one
# by one, so that nothing of IDF beyond its headers is built: Debian's newlib 3.3 cannot
# build all of IDF's own sources, but every header the project includes is IDF's real one.
compile() {
    say "compiling the project's objects with IDF's flags"
    if ! "$VENV/bin/python" - "$OUT/build/compile_commands.json" "$FW" "$COMPONENTS" "$OUT/compile.log" <<'PY'
import json, shlex, subprocess, sys
from collections import Counter
commands, fw, comps, log = sys.argv[1:5]
mine = [c for c in json.load(open(commands))
        if c["file"].startswith(fw + "/") or c["file"].startswith(comps + "/espressif__")]
failed, warned, per = [], [], Counter()
with open(log, "w") as out:
    for c in mine:
        p = subprocess.run(shlex.split(c["command"]), cwd=c["directory"], capture_output=True, text=True)
        out.write(f"$ {c['file']}\n{p.stdout}{p.stderr}")
        text = p.stdout + p.stderr
        if p.returncode:
            failed.append(c["file"])
        if "warning:" in text:
            warned.append(c["file"])
        for line in text.splitlines():
            if "error:" in line or "warning:" in line:
                print(line.replace(fw + "/", "firmware/"))
        parts = (c["file"][len(fw) + 1:] if c["file"].startswith(fw + "/") else c["file"][len(comps) + 1:]).split("/")
        per[parts[1] if parts[0] == "components" else parts[0]] += 1
if not mine:
    print("no objects of the project in compile_commands.json"); sys.exit(1)
for name, n in sorted(per.items()):
    print(f"  {name:24s} {n} objects")
print(f"{len(mine)} objects, {len(failed)} failed, {len(warned)} with warnings")
sys.exit(1 if failed or warned else 0)
PY
    then
        say "FAILED: compile errors or warnings (log: $OUT/compile.log)"
        exit 1
    fi
    say "OK: the project's objects compiled against ESP-IDF v$IDF_VERSION, no error, no warning"
}

install_packages
make_sysroot
make_wrappers
make_venv
export IDF_PATH="$IDF_TREE" IDF_COMPONENT_MANAGER=0
export PATH="$TOOLBIN:$PATH" IDF_PYTHON_ENV_PATH="$VENV"
configure
compile
